// The shell examples of README.md and docs/*.md, run as written (issue 18).
//
// Every command line of every ```sh block of the documents (kDocuments)
// except the README's Quick start's
// (which is .ci/run itself) must appear in kExamples below with its exit
// code and one line of its output, and every entry there must still be in
// the README: a new, changed or removed example fails the first test until
// this table says what it prints. The commands run in a sandbox that looks
// like a clone: build/ (a link to this build), a copy of results/ and
// paper_tables/, ../shared (a link, where present) and a private folder in
// place of /tmp/. After the run every committed file in the copy must be as
// it was: no example may write over a committed result.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "fixtures.h"

namespace {

namespace fs = std::filesystem;

enum class Cost { fast, slow };

struct Example {
    const char* command;  ///< the README line, its trailing "  # comment" removed
    int exit_code;
    const char* line;  ///< a line (or part of one) of its standard output or error
    Cost cost = Cost::fast;
};

// In reading order (README.md, then kDocuments). "slow" ones (minutes) run
// in the [.slow] test only.
const Example kExamples[] = {
    // README.md, "A short tour".
    {R"~(build/hexnode enumerate -N 10 --format count)~", 0, "total         306"},
    {R"~(build/hexnode query "(0,4,4)")~", 0, "  (0,4,4) = (0,5,2) +4 (0,5,2)\n    (0,5,2) curve, valence 5\n    (0,5,2) curve, valence 5"},
    {R"~(build/hexnode-verify results/certificates-n10.sqlite)~", 0, "VERIFIED: 306 types, 300 splits, n <= 10 complete"},
    {R"~(build/hexnode local-mesh "(2,0,6)" -o /tmp/tour.vtk)~", 0, "local mesh of (2,0,6): 12 hexes, 39 points -> "},
    {R"~(build/hexnode decompose /tmp/tour.vtk -o /tmp/tour-out.vtk)~", 0,
     "result: 28 hexes, 0 nodes, 5 curves (0 closed); curves per valence:  3: 2  5: 2  6: 1"},
    {R"~(build/hexnode scan ../shared/meshes/cactus.mesh)~", 0,
     "cactus.mesh: 4128 hexes, 5307 vertices, 600 singular edges, 24 nodes, 60 curves (0 closed)"},
    // docs/cli.md
    {R"~(echo "4 bcd,adc,abd,acb" | build/hexnode info)~", 0,
     "#1  n=4  signature=(4,0,0)  class=node  key=C~  aut=24  chiral=no  degrees=3,3,3,3"},
    {R"~(build/hexnode enumerate -N 7 -M 7 --format graph6 -o /tmp/n7.g6)~", 0, "enumerate: 5 classes in "},
    {R"~(build/hexnode info --json /tmp/n7.g6)~", 0, R"~("signature": "(2,2,2,1)")~"},
    {R"~(echo "6 bcde,aefc,abfd,acfe,adfb,edcb" > /tmp/oct.txt)~", 0, ""},
    {R"~(build/hexnode split /tmp/oct.txt --cycle 0,2,1,4)~", 0, "(0,6,0) = (2,3,0) +4 (0,5,2)"},
    {R"~(build/hexnode split /tmp/oct.txt --cycle 0,2,1,4 --json)~", 0, R"~("signature": "(0,5,2)")~"},
    {R"~(build/hexnode enumerate -N 12 --format count)~", 0, "  12         7595"},
    {R"~(build/hexnode enumerate -N 12 -M 12 --max-valence 6 --format graph6 -o /tmp/n12-d6.g6)~", 0, "enumerate: 77 classes in "},
    {R"~(build/hexnode enumerate -N 16 --format count --json)~", 0, R"~("total": 20295520)~"},
    {R"~(build/hexnode enumerate -N 14 --part 3/7 -o /tmp/part3.pc)~", 0, "enumerate: 50202 classes in "},
    {R"~(build/hexnode enumerate -N 14 --threads 2 -o /tmp/n14.pc)~", 0, "enumerate: 398438 classes in "},
    {R"~(build/hexnode certify -N 12 --db /tmp/n12.sqlite)~", 0, "stored: 9150 types (0 outside the class), 9142 splits; open: 0", Cost::slow},
    {R"~(build/hexnode certify -N 12 --order first --db /tmp/first.sqlite --resume)~", 0, "stored: 9150 types (0 outside the class), 9142 splits; open: 0"},
    {R"~(build/hexnode certify -N 9 --order splits --explore-slack 2 --db /tmp/min.sqlite)~", 0,
     "certify n<=9 slack=2 order=splits explore_slack=2 -> "},
    {R"~(build/hexnode certify -N 10 --max-leaf-valence 5 --db /tmp/v35.sqlite)~", 0, "certify n<=10 slack=2 order=best leaves<=5 -> "},
    {R"~(build/hexnode minimal "(0,0,12)" --universe 11 --all)~", 0,
     "  quality >= 0.951: fewest splits: 9 (exact: every tree with fewer was refuted), quality bound 0.951"},
    {R"~(build/hexnode minimal "(0,2,8)" --order best --json)~", 0, R"~("quality_bound": 0.9510565162951535)~"},
    {R"~(build/hexnode query "(0,0,12)")~", 0, "(0,0,12)  key=K}iWBDRIol@r  n=12  aut=120  class=node  splits=9  depth=4  rule=shrinking"},
    {R"~(build/hexnode query "(2,0,6)" --all)~", 0, "(2,0,6)  key=GTlrY{  n=8  aut=12  class=node  splits=4  depth=3  rule=fixpoint"},
    {R"~(build/hexnode query /tmp/n7.g6 --json)~", 0, R"~("class": "n<=12 slack=2 order=best")~"},
    {R"~(build/hexnode splits "(0,4,4)")~", 0, "(0,4,4)  key=G`zTzw  57 splits up to automorphism"},
    {R"~(build/hexnode check-recipe "(0,3,6)=(0,4,4)+5(0,4,4)")~", 0,
     "(0,3,6) = (0,4,4) +5 (0,4,4): yes, split type HEutZhj along the 5-cycle 0,3,7,8,6"},
    {R"~(build/hexnode check-recipe "(0,0,12)=(0,4,4)+n(0,2,8)")~", 1,
     "no such split: (0,0,12) = (0,4,4) +4 (0,2,8) (exhaustive: all 30 simple 4-cycles of the 1 types with signature (0,0,12))"},
    {R"~(build/hexnode prove -N 14)~", 0, "  14       339722        1      0      339721           0"},
    {R"~(build/hexnode prove -N 16 --checkpoint /tmp/p16.ck -o /tmp/prove-n16.json)~", 0, "  (3,0,3,1)  key=FEl~w  resolved with 3 splits",
     Cost::slow},
    {R"~(for i in 1 2 3 4; do build/hexnode prove -N 14 --part $i/4 -o /tmp/part$i.json; done)~", 0, "exceptions (no leaf, base or shrinking split)"},
    {R"~(build/hexnode prove --merge /tmp/part1.json /tmp/part2.json /tmp/part3.json /tmp/part4.json)~", 0,
     "  14       339722        1      0      339721           0"},
    {R"~(build/hexnode prove -N 12 --certificates /tmp/theorem-n12.zst)~", 0, "theorem-n12.zst, 9150 records, "},
    {R"~(for i in 1 2; do build/hexnode prove -N 12 --part $i/2 --certificates /tmp/theorem-n12-$i.zst -o /tmp/theorem-part$i.json; done)~", 0,
     "theorem-n12-2.zst, 4271 records, "},
    {R"~(build/hexnode prove -N 12 --buckets 4 --certificates /tmp/theorem-b.zst)~", 0, "theorem-b.zst, 9150 records in 4 buckets (run "},
    {R"~(for b in 0 1 2 3; do build/hexnode-verify --theorem /tmp/theorem-b.zst.bucket-$b --bucket $b/4 --db results/certificates-n12.sqlite --json > /tmp/bucket-$b.json; done)~",
     0, ""},
    {R"~(build/hexnode-verify --join /tmp/bucket-0.json /tmp/bucket-1.json /tmp/bucket-2.json /tmp/bucket-3.json)~", 0,
     "VERIFIED: theorem for n <= 12: 9150 distinct types, each decomposable (4 buckets of run "},
    {R"~(build/hexnode prove -N 12 --certificates - --quiet | build/hexnode-verify --theorem - --db results/certificates-n12.sqlite)~", 0,
     "VERIFIED: theorem for n <= 12: 9150 distinct types, each decomposable"},
    {R"~(build/hexnode prove -N 12 --bucket 0/2 --run-id 0123456789abcdef --certificates - --quiet | build/hexnode-verify --theorem - --bucket 0/2 --db results/certificates-n12.sqlite)~",
     0, "VERIFIED: bucket 0 of 2 (run 0123456789abcdef, n <= 12): "},
    {R"~(build/hexnode prove --estimate -N 20 --buckets 256 --parts 64)~", 0, "estimate for n <= 20: 66499743932 types, 64 prove parts, 256 buckets"},
    {R"~(build/hexnode scan ../shared/meshes/lever_arm.mesh)~", 0, "818 hexes, 1231 vertices, 170 singular edges, 24 nodes, 64 curves (0 closed)"},
    {R"~(build/hexnode local-mesh "(0,4,4)" -o /tmp/node044.vtk)~", 0, "local mesh of (0,4,4): 12 hexes, 39 points -> "},
    {R"~(build/hexnode local-mesh "(2,2,2,2)" --key "G@lv]{" -o /tmp/node2222.vtk)~", 0, "local mesh of (2,2,2,2): 12 hexes, 39 points -> "},
    {R"~(build/hexnode local-mesh "(0,0,12)" -o /tmp/ico-star.vtk --picture /tmp/ico-star.svg)~", 0, "local mesh of (0,0,12): 20 hexes, 63 points -> "},
    {R"~(build/hexnode scan /tmp/node044.vtk --json --vtk /tmp/singular044.vtk)~", 0, R"~("signature": "(0,4,4)")~"},
    {R"~(build/hexnode convert /tmp/node044.vtk -o /tmp/node044.msh)~", 0, "node044.vtk (VTK): 39 points, 12 hexes -> "},
    {R"~(build/hexnode scan /tmp/node044.msh)~", 0, "12 hexes, 39 vertices, 4 singular edges, 1 nodes, 4 curves (0 closed)"},
    {R"~(build/hexnode convert ../shared/meshes/cactus.mesh -o /tmp/cactus.vtu)~", 0, "cactus.mesh (MEDIT): 5307 points, 4128 hexes -> "},
    {R"~(build/hexnode scan ../shared/meshes/cactus.mesh --annotate /tmp/cactus-annotated.vtu)~", 0, "(node_type 0 none, 1 (2,2,2), 2 (4,0,0))"},
    {R"~(build/hexnode quality ../shared/meshes/tetpadded.vtk --plot /tmp/tetpadded-quality.svg --per-hex /tmp/tetpadded-sj.vtu)~", 0,
     "tetpadded.vtk: 16 hexes, scaled Jacobian (corners) min 0.5833, mean 0.6342, 0 inverted"},
    {R"~(build/hexnode draw "(0,0,12)" -o /tmp/ico.svg)~", 0, "drawing of (0,0,12) -> "},
    {R"~(build/hexnode draw "(0,4,4)" --cycle 0,1,5 -o /tmp/split.svg)~", 0, "drawing of (0,4,4) -> "},
    {R"~(build/hexnode draw-recipe "(0,3,6)" -o /tmp/tree.svg)~", 0,
     "decomposition of (0,3,6): 3 splits, depth 2 (database results/certificates-n12.sqlite) -> "},
    {R"~(build/hexnode atlas --db results/certificates-n12.sqlite --meshes ../shared/meshes -o /tmp/atlas)~", 0,
     "atlas: 78 types (73 with n <= 9, 13 from the paper, 4 from 14 meshes, 20 in their decompositions), 78 local meshes -> "},
    {R"~(build/hexnode tables --out /tmp/tables --json)~", 0, "table1_scaled_jacobian.md", Cost::slow},
    {R"~(build/hexnode tables --out /tmp/tables --no-table1)~", 0, "tables: 18 files in "},
    {R"~(build/hexnode run)~", 0, "  verify     VERIFIED: 306 types, 300 splits, n <= 10 complete", Cost::slow},
    {R"~(build/hexnode-verify results/certificates-n12.sqlite)~", 0, "VERIFIED: 9150 types, 9142 splits, n <= 12 complete"},
    {R"~(build/hexnode-verify --reference results/certificates-n12.sqlite)~", 0, "VERIFIED: 9150 types, 9142 splits, n <= 12 complete"},
    {R"~(build/hexnode-verify results/certificates-n12.sqlite --json --stats)~", 0, R"~({"verified": true, "types": 9150, "splits": 9142)~"},
    {R"~(build/hexnode-verify --theorem /tmp/theorem-n12.zst --db results/certificates-n12.sqlite)~", 0,
     "VERIFIED: theorem for n <= 12: 9150 distinct types, each decomposable (8 leaves, 9133 split into smaller types, 9 certified in the database; "},
    {R"~(build/hexnode-verify --theorem /tmp/theorem-n12-1.zst --theorem /tmp/theorem-n12-2.zst --db results/certificates-n12.sqlite --json)~", 0,
     R"~({"verified": true, "theorem_up_to": 12, "types": 9150, "leaves": 8, "splits": 9133, "database": 9, "chunks": 64, )~"},
    // docs/decomposition.md
    {R"~(build/hexnode local-mesh "(0,3,6)" -o /tmp/node.vtk)~", 0, "local mesh of (0,3,6): 14 hexes, 45 points -> "},
    {R"~(build/hexnode decompose /tmp/node.vtk -o /tmp/decomposed.vtk)~", 0,
     "  3. node 45 (0,4,4): (0,4,4) = (0,5,2) +4 (0,5,2) [recipe (database)]; sheet of 10 faces"},
    {R"~(build/hexnode decompose ../shared/meshes/tetpadded.vtk -o /tmp/tet.mesh --json)~", 0, R"~("complete": true)~"},
    {R"~(build/hexnode scan /tmp/decomposed.vtk --vtk /tmp/singular.vtk)~", 0, "36 hexes, 88 vertices, 9 singular edges, 0 nodes, 3 curves (0 closed)"},
    {R"~(build/hexnode quality /tmp/decomposed.vtk --per-hex /tmp/sj.vtk)~", 0, "36 hexes, scaled Jacobian (corners) min 0.9304, mean 0.9327, 0 inverted"},
    {R"~(build/hexnode optimize /tmp/decomposed.vtk -o /tmp/optimized.vtk)~", 0, "36 hexes, minimum scaled Jacobian 0.9304 -> 0.9490"},
    {R"~(build/hexnode optimize /tmp/decomposed.vtk --sliding-boundary -o /tmp/slid.vtk)~", 0,
     "36 hexes, minimum scaled Jacobian 0.9304 -> 0.9375 ("},
    {R"~(build/hexnode optimize /tmp/slid.vtk --onto /tmp/node.vtk -o /tmp/back.vtk)~", 0,
     "'s surface in 10 stages: farthest boundary vertex 0.090% -> 0.000% of the diagonal, minimum scaled Jacobian 0.9375 -> 0.9368"},
    {R"~(build/hexnode refine /tmp/decomposed.vtk -o /tmp/fine.vtk --levels 1)~", 0, "36 hexes -> 288 hexes, 469 points -> "},
    {R"~(build/hexnode untangle /tmp/decomposed.vtk -o /tmp/untangled.vtk)~", 0,
     "/tmp/decomposed.vtk: 36 hexes, 0 -> 0 inverted, minimum scaled Jacobian 0.9304 -> 0.9304 (0 steps, 0 evaluations; its shape kept; boundary 0.000% / 0.000% off (to / from "},
    {R"~(build/hexnode decompose ../shared/meshes/Lpadded.vtk -o /tmp/L.vtk)~", 0,
     "  stage shape optimisation: 0 nodes, 232 hexes, 0 inverted, min SJ 0.7128, boundary 0.341% / 0.371% off (to / from the input), features 56 of 60 kept, "},
    {R"~(build/hexnode compare ../shared/meshes/Lpadded.vtk /tmp/L.vtk)~", 0,
     "boundary distance (over the reference's diagonal 2.744): mesh to reference 0.341%, reference to mesh 0.371% (two-sided 0.371%)\n"
     "feature edges (30 degrees): 56 of the reference's 60 kept within 0.50%; 61 of the mesh's 64 on a reference feature"},
    {R"~(build/hexnode optimize ../shared/meshes/Lpadded.vtk --keep-shape -o /tmp/L-opt.vtk)~", 0,
     "136 hexes, minimum scaled Jacobian 0.4943 -> 0.7447 with its shape kept (3 rounds, "},
};

/// The documents whose examples run, in reading order: the README, then
/// docs/ as the README's table lists them.
const char* const kDocuments[] = {"README.md",       "docs/cli.md",           "docs/verifier.md",     "docs/results.md",
                                  "docs/changelog.md", "docs/cluster.md", "docs/decomposition.md", "docs/architecture.md",
                                  "docs/python.md"};

/// The command lines of the documents' ```sh blocks, README's Quick start
/// excepted, with a trailing " # comment" removed and blanks trimmed.
std::vector<std::string> readme_commands() {
    std::vector<std::string> v;
    for (const char* doc : kDocuments) {
        std::ifstream in(std::string(HEXNODE_SOURCE_DIR) + "/" + doc);
        INFO(doc);
        REQUIRE(in);
        std::string line, heading;
        bool in_block = false;
        while (std::getline(in, line)) {
            if (line.rfind("## ", 0) == 0) heading = line;
            if (line.rfind("```", 0) == 0) {
                in_block = !in_block && line == "```sh";
                continue;
            }
            if (!in_block || heading == "## Quick start") continue;
            const auto first = line.find_first_not_of(' ');
            if (first == std::string::npos || line[first] == '#') continue;
            if (auto c = line.find(" # "); c != std::string::npos) line.erase(c);
            line.erase(0, first);
            line.erase(line.find_last_not_of(' ') + 1);
            v.push_back(line);
        }
    }
    return v;
}

bool needs_meshes(const Example& e) { return std::string(e.command).find("../shared/meshes") != std::string::npos; }

/// A folder that looks like a clone, for the examples to run in.
struct Sandbox {
    std::string root = fixtures::temp_dir();
    std::string repo = root + "/main", tmp = root + "/tmp";
    fs::path source = HEXNODE_SOURCE_DIR;
    Sandbox() {
        fs::create_directories(repo);
        fs::create_directories(tmp);
        fs::create_symlink(fs::path(HEXNODE_BINARY).parent_path(), repo + "/build");
        for (const char* d : {"results", "paper_tables"}) fs::copy(source / d, repo + "/" + d, fs::copy_options::recursive);
        if (fs::is_directory(source / "../shared")) fs::create_symlink(fs::canonical(source / "../shared"), root + "/shared");
    }
    ~Sandbox() { fs::remove_all(root); }

    /// Run one example as written, /tmp/ standing for the private folder,
    /// and check its exit code and line.
    void run(const Example& e) const {
        std::string cmd;
        for (const char* s = e.command; *s;)
            if (std::string_view(s).rfind("/tmp/", 0) == 0) cmd += tmp + "/", s += 5;
            else cmd += *s++;
        std::string out;
        INFO("README: " << e.command);
        const int rc = fixtures::run("cd '" + repo + "' && { " + cmd + "; } 2>&1", out);
        INFO("output:\n" << out.substr(0, 4000));
        CHECK(rc == e.exit_code);
        CHECK(out.find(e.line) != std::string::npos);
    }

    /// Every committed file of the copy is still byte for byte the source's.
    void check_committed_untouched() const {
        for (const char* d : {"results", "paper_tables"})
            for (auto& f : fs::recursive_directory_iterator(source / d)) {
                if (!f.is_regular_file()) continue;
                const auto rel = fs::relative(f.path(), source);
                std::ifstream a(f.path(), std::ios::binary), b(repo + "/" + rel.string(), std::ios::binary);
                const std::string x{std::istreambuf_iterator<char>(a), {}}, y{std::istreambuf_iterator<char>(b), {}};
                INFO("a README example changed the committed file " << rel.string());
                CHECK(x == y);
            }
    }
};

}  // namespace

TEST_CASE("readme: every example command has its expected result here, and each one listed is in the README", "[readme]") {
    const auto readme = readme_commands();
    std::vector<std::string> listed;
    for (auto& e : kExamples) listed.push_back(e.command);
    for (auto& c : readme) {
        INFO("README.md or docs/ has a command this test does not know: add it to kExamples in tests/readme.cpp\n  " << c);
        CHECK(std::count(listed.begin(), listed.end(), c) == 1);
    }
    for (auto& c : listed) {
        INFO("kExamples lists a command that is no longer in README.md or docs/:\n  " << c);
        CHECK(std::count(readme.begin(), readme.end(), c) == 1);
    }
    CHECK(readme == listed);  // and in the same order, since later ones use earlier ones' files
    // Every document's examples run: none in docs/ is left out of kDocuments.
    for (auto& f : fs::directory_iterator(fs::path(HEXNODE_SOURCE_DIR) / "docs")) {
        const std::string name = "docs/" + f.path().filename().string();
        INFO(name << " is not in kDocuments (tests/readme.cpp)");
        if (f.path().extension() == ".md") CHECK(std::count(std::begin(kDocuments), std::end(kDocuments), std::string_view(name)) == 1);
    }
}

TEST_CASE("readme: the quick examples run as written, with their exit code and output", "[readme]") {
    Sandbox box;
    for (auto& e : kExamples)
        if (e.cost == Cost::fast && !needs_meshes(e)) box.run(e);
    box.check_committed_untouched();
}

TEST_CASE("readme: the examples on ../shared/meshes run as written", "[readme]") {
    if (fixtures::shared_meshes_or_skip().empty()) return;
    Sandbox box;
    for (auto& e : kExamples)
        if (e.cost == Cost::fast && needs_meshes(e)) box.run(e);
    box.check_committed_untouched();
}

TEST_CASE("readme: the long examples run as written (certify -N 12, prove -N 16, tables, run)", "[readme][.slow]") {
    Sandbox box;
    for (auto& e : kExamples)
        if (e.cost == Cost::slow) box.run(e);
    box.check_committed_untouched();
}
