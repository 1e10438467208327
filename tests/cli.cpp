// End-to-end tests of build/hexnode: output and exit codes.
#include <catch2/catch.hpp>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <nlohmann/json.hpp>

#include "face_list.h"
#include "hex_mesh.h"
#include "mesh_format.h"
#include "fixtures.h"
#include "planar_code.h"
#include "tree_order.h"
#include "vtk_mesh.h"

// Built with AddressSanitizer (GCC defines __SANITIZE_ADDRESS__, Clang has
// the feature).
#if defined(__SANITIZE_ADDRESS__)
#define HEXNODE_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define HEXNODE_TEST_ASAN 1
#endif
#endif

namespace {
const std::string bin = HEXNODE_BINARY;
/// One unit cube, legacy VTK.
const char* const kUnitCubeVtk =
    "# vtk DataFile Version 3.0\ncube\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 8 double\n"
    "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\nCELLS 1 9\n8 0 1 2 3 4 5 6 7\nCELL_TYPES 1\n12\n";

std::string write(const std::string& dir, const std::string& name, const std::string& data) {
    std::string p = dir + "/" + name;
    std::ofstream(p, std::ios::binary) << data;
    return p;
}
}  // namespace

TEST_CASE("cli: info describes each triangulation", "[cli]") {
    auto dir = fixtures::temp_dir();
    std::string text;
    for (auto& f : fixtures::degree5_family()) text += hexnode::to_planar_ascii(f.t) + "\n";
    auto p = write(dir, "family.txt", text);
    std::string out;
    REQUIRE(fixtures::run(bin + " info " + p, out) == 0);
    CHECK(out.find("#1  n=4  signature=(4,0,0)  class=node  key=C~  aut=24  chiral=no  degrees=3,3,3,3\n") != std::string::npos);
    CHECK(out.find("#2  n=5  signature=(2,3,0)  class=curve(3)") != std::string::npos);
    CHECK(out.find("#3  n=6  signature=(0,6,0)  class=regular") != std::string::npos);
    CHECK(out.find("#11  n=12  signature=(0,0,12)  class=node") != std::string::npos);
    CHECK(out.find("aut=120") != std::string::npos);
    REQUIRE(fixtures::run(bin + " info --json " + p, out) == 0);
    CHECK(out.find("\"signature\": \"(0,2,8)\"") != std::string::npos);
    // Standard input, binary planar_code.
    std::string pc = hexnode::planar_code_header();
    hexnode::append_planar_code(fixtures::from(fixtures::tetrahedron()), pc);
    auto q = write(dir, "tet.pc", pc);
    REQUIRE(fixtures::run(bin + " info - < " + q, out) == 0);
    CHECK(out.find("signature=(4,0,0)") != std::string::npos);
    // A hex mesh is named as one, not misread as graph6.
    const auto cube = write(dir, "cube.vtk", kUnitCubeVtk);
    CHECK(fixtures::run(bin + " info " + cube + " 2>&1", out) == 2);
    CHECK(out == "hexnode: error: " + cube + ": this is a hex mesh (legacy VTK), not a triangulation: use hexnode scan\n");
    const auto medit = write(dir, "m.mesh", "MeshVersionFormatted 2\nDimension 3\nVertices\n0\nEnd\n");
    CHECK(fixtures::run(bin + " info " + medit + " 2>&1", out) == 2);
    CHECK(out.find("this is a hex mesh (MEDIT .mesh), not a triangulation: use hexnode scan") != std::string::npos);
    std::filesystem::remove_all(dir);
}

TEST_CASE("cli: --version and prove's report name the commit the binary was built from", "[cli]") {
    // The stamp is written at build time (CMakeLists.txt): the checkout's
    // HEAD, or any commit with "-dirty" when the sources differed (they may
    // have been committed since). A clean stamp of another commit is the
    // stale configure-time stamp this guards against.
    std::string out, head;
    REQUIRE(fixtures::run(bin + " --version", out) == 0);
    const std::string stamp = out.substr(out.find('(') + 1, out.find(')') - out.find('(') - 1);
    const bool git = fixtures::run("git -C '" + std::string(HEXNODE_SOURCE_DIR) + "' rev-parse --short=12 HEAD 2>/dev/null", head) == 0;
    if (!git) {
        CHECK(stamp == "unknown");
    } else {
        head = head.substr(0, 12);
        const bool dirty = stamp.size() > 6 && stamp.substr(stamp.size() - 6) == "-dirty";
        INFO("stamp " << stamp << ", HEAD " << head);
        CHECK((stamp == head || dirty));
    }
    REQUIRE(fixtures::run(bin + " prove -N 6 --db '" + std::string(HEXNODE_SOURCE_DIR) + "/results/certificates-n12.sqlite' --json", out) == 0);
    CHECK(nlohmann::json::parse(out)["commit"] == stamp);
}

TEST_CASE("cli: bad input exits with code 2 and names the problem", "[cli][errors]") {
    auto dir = fixtures::temp_dir();
    std::string out;
    auto p = write(dir, "bad.txt", "0 1 2\n0 2 3\n0 3 1\n1 2 3\n");
    CHECK(fixtures::run(bin + " info " + p + " 2>&1", out) == 2);
    CHECK(out.find("line 4: the oriented edge 1->2 is also used by line 1") != std::string::npos);
    CHECK(fixtures::run(bin + " info " + dir + "/missing 2>&1", out) == 2);
    CHECK(out.find("cannot open") != std::string::npos);
    auto g = write(dir, "k5.g6", "D~{\n");
    CHECK(fixtures::run(bin + " info " + g + " 2>&1", out) == 2);
    CHECK(out.find("line 1: graph6 \"D~{\": the graph has 10 edges") != std::string::npos);
    CHECK(fixtures::run(bin + " info --format nonsense " + g + " 2>&1", out) == 2);
    CHECK(out.find("unknown format \"nonsense\"") != std::string::npos);
    auto o = write(dir, "oct.txt", hexnode::to_planar_ascii(fixtures::from(fixtures::bipyramid(4))) + "\n");
    CHECK(fixtures::run(bin + " split " + o + " --cycle 2,4,0 2>&1", out) == 2);
    CHECK(out.find("cycle vertices 2 and 4 (positions 1, 2) are not adjacent") != std::string::npos);
    CHECK(fixtures::run(bin + " split " + o + " --cycle 2,x 2>&1", out) == 2);
    CHECK(out.find("--cycle: \"x\" is not a non-negative integer (in the list \"2,x\")") != std::string::npos);
    CHECK(fixtures::run(bin + " nosuchcommand 2>&1", out) == 2);
    std::filesystem::remove_all(dir);
}

TEST_CASE("cli: input that fits no format is named as such, never guessed to be graph6 (issue 20)", "[cli][errors]") {
    auto dir = fixtures::temp_dir();
    std::string out;
    const auto png = write(dir, "a.png", std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16));
    CHECK(fixtures::run(bin + " info " + png + " 2>&1", out) == 2);
    CHECK(out == "hexnode: error: " + png +
                     ": the input is binary but not planar_code (no \">>planar_code<<\" header, and it does not start with a vertex count): "
                     "its first bytes are 89 50 4e 47 0d (a PNG image); use --format if it is planar_code\n");
    const auto text = write(dir, "b.txt", "# a comment\nhello world\n");
    CHECK(fixtures::run(bin + " info " + text + " 2>&1", out) == 2);
    CHECK(out.find(text + ": line 2 (\"hello world\") fits no triangulation format: not plantri ascii") != std::string::npos);
    CHECK(out.find("not graph6 (character ' ' at column 6 is outside graph6's '?'..'~')") != std::string::npos);
    CHECK(out.find("character code") == std::string::npos);
    // A number too large to read is named as that, with the file.
    const auto big = write(dir, "c.txt", "0 1 99999999999999999999\n");
    CHECK(fixtures::run(bin + " info " + big + " 2>&1", out) == 2);
    CHECK(out == "hexnode: error: " + big + ": line 1: vertex index 99999999999999999999 out of range (0..1000000)\n");
    const auto two = write(dir, "d.txt", "0 1\n0 1 2\n");
    CHECK(fixtures::run(bin + " info --format faces " + two + " 2>&1", out) == 2);
    CHECK(out.find("line 1: expected three vertex indices, got 2 in \"0 1\"") != std::string::npos);
    CHECK(fixtures::run(bin + " info " + dir + " 2>&1", out) == 2);
    CHECK(out == "hexnode: error: " + dir + " is a directory, not a file\n");
    CHECK(fixtures::run(bin + " scan " + dir + "/ 2>&1", out) == 2);
    // The join valence of a recipe is range-checked before it is read.
    CHECK(fixtures::run(bin + " check-recipe '(0,3,6)=(0,4,4)+4294967296(0,4,4)' 2>&1", out) == 2);
    CHECK(out == "hexnode: error: recipe \"(0,3,6)=(0,4,4)+4294967296(0,4,4)\": join valence 4294967296 outside 3..1000\n");
    // A refused certify leaves no file to block the next run.
    CHECK(fixtures::run(bin + " certify -N 30 --db " + dir + "/x.sqlite 2>&1", out) == 2);
    CHECK(out.rfind("--max-vertices: Value 30 not in range 4 to 16\n", 0) == 0);
    CHECK(!std::filesystem::exists(dir + "/x.sqlite"));
    CHECK(fixtures::run(bin + " certify -N 5 --slack 9 --db " + dir + "/x.sqlite 2>&1", out) == 2);
    CHECK(!std::filesystem::exists(dir + "/x.sqlite"));
    std::filesystem::remove_all(dir);
}

TEST_CASE("cli: split prints both children", "[cli]") {
    auto dir = fixtures::temp_dir();
    auto o = write(dir, "oct.txt", hexnode::to_planar_ascii(fixtures::from(fixtures::bipyramid(4))) + "\n");
    std::string out;
    REQUIRE(fixtures::run(bin + " split " + o + " --cycle 0,2,1,4", out) == 0);
    CHECK(out.rfind("(0,6,0) = (0,6,0) +4 (0,6,0)\n", 0) == 0);
    REQUIRE(fixtures::run(bin + " split " + o + " --cycle 2,3,4", out) == 2);
    std::filesystem::remove_all(dir);
}

TEST_CASE("cli: enumerate keys equal nauty-labelg's", "[cli][generator][nauty]") {
    std::string out;
    if (fixtures::run("command -v nauty-labelg", out) != 0) {
        fixtures::skip("nauty-labelg is not installed (Debian package nauty)");
        return;
    }
    auto dir = fixtures::temp_dir();
    REQUIRE(fixtures::run(bin + " enumerate -N 9 --format graph6 -o " + dir + "/t.g6", out) == 0);
    REQUIRE(fixtures::run(bin + " info " + dir + "/t.g6 | sed 's/.*  key=\\([^ ]*\\)  aut=.*/\\1/'", out) == 0);
    const std::string ours = out;
    CHECK(std::count(ours.begin(), ours.end(), '\n') == 1 + 1 + 2 + 5 + 14 + 50);
    REQUIRE(fixtures::run("nauty-labelg -q " + dir + "/t.g6", out) == 0);
    CHECK(out == ours);
    std::filesystem::remove_all(dir);
}

TEST_CASE("cli: enumerate output round-trips through info", "[cli][generator]") {
    auto dir = fixtures::temp_dir();
    std::string out;
    REQUIRE(fixtures::run(bin + " enumerate -N 9 -o " + dir + "/t.pc", out) == 0);
    REQUIRE(fixtures::run(bin + " info " + dir + "/t.pc > " + dir + "/info.txt", out) == 0);
    REQUIRE(fixtures::run(bin + " enumerate -N 9 --format graph6 -o " + dir + "/t.g6", out) == 0);
    // Our keys, in output order.
    REQUIRE(fixtures::run("sed 's/.*  key=\\([^ ]*\\)  aut=.*/\\1/' " + dir + "/info.txt", out) == 0);
    std::string ours = out;
    CHECK(std::count(ours.begin(), ours.end(), '\n') == 1 + 1 + 2 + 5 + 14 + 50);
    REQUIRE(fixtures::run(bin + " enumerate -N 10 -M 10 --format count --json", out) == 0);
    CHECK(out.find("\"count\": 233") != std::string::npos);
    CHECK(fixtures::run(bin + " enumerate -N 99 --format count 2>&1", out) == 2);
    CHECK(out.find("--max-vertices: Value 99 not in range 4 to 64") != std::string::npos);
    CHECK(fixtures::run(bin + " enumerate -N 9 --part 4/3 2>&1", out) == 2);
    CHECK(out.find("expected 1 <= i <= m") != std::string::npos);
    std::filesystem::remove_all(dir);
}

TEST_CASE("cli: the paper's recipes are confirmed by check-recipe", "[cli][certifier]") {
    std::string out;
    for (std::string r : {"(4,0,0)=(2,3,0)+4(2,3,0)", "(0,3,6)=(0,4,4)+5(0,4,4)", "(0,2,8)=(0,3,6)+5(0,4,4)",
                          "(2,0,6)=(1,3,3)+4(1,3,3)", "(0,0,12)=(0,2,8,1)+6(0,4,4,1)", "(0,2,8,1)=(0,3,6)+5(0,3,6)",
                          "(0,4,4,1)=(0,4,4)+5(0,4,4)", "(2,3,0,2)=(0,6,0,2)+4(2,3,0)"}) {
        INFO(r);
        CHECK(fixtures::run(bin + " check-recipe '" + r + "'", out) == 0);
        CHECK(out.find(": yes, split type ") != std::string::npos);
    }
    // The split the paper could not find does not exist.
    CHECK(fixtures::run(bin + " check-recipe '(0,0,12)=(0,4,4)+n(0,2,8)'", out) == 1);
    CHECK(out == "no such split: (0,0,12) = (0,4,4) +4 (0,2,8) (exhaustive: all 30 simple 4-cycles of the 1 types with signature (0,0,12))\n");
    CHECK(fixtures::run(bin + " check-recipe '(0,0,12)=(0,4,4)+5(0,2,8)'", out) == 1);
    CHECK(out.find("needs k = |T1| + |T2| - |T| - 2 = 4") != std::string::npos);
    CHECK(fixtures::run(bin + " check-recipe '(1,1,1)=(0,4,4)+5(0,2,8)' 2>&1", out) == 2);
    CHECK(out.find("has no triangulation") != std::string::npos);
}

TEST_CASE("cli: the committed database is found from any folder, or HEXNODE_DB names another", "[cli]") {
    // Issue 44: from outside the repository, query said the database did not
    // exist and advised hexnode run (which makes the n <= 10 one).
    const auto dir = fixtures::temp_dir();
    std::string out;
    REQUIRE(fixtures::run("cd " + dir + " && " + bin + " query '(0,0,12)' 2>&1", out) == 0);
    CHECK(out.find("(0,0,12) = (0,2,8,1) +6 (0,4,4,1)") != std::string::npos);
    CHECK(fixtures::run("cd " + dir + " && HEXNODE_DB=" + dir + "/none.sqlite " + bin + " query '(0,0,12)' 2>&1", out) == 2);
    CHECK(out == "hexnode: error: database " + dir + "/none.sqlite does not exist: HEXNODE_DB names " + dir + "/none.sqlite, which is not there: fix it or pass --db PATH\n");
    REQUIRE(fixtures::run("cd " + dir + " && HEXNODE_DB=" + std::string(HEXNODE_SOURCE_DIR) + "/results/certificates-n10.sqlite " + bin + " query '(0,4,4)' 2>&1", out) == 0);
    CHECK(out.find("(0,4,4) = (0,5,2) +4 (0,5,2)") != std::string::npos);
    // decompose and scan find it too: the recipes come from the database, not on the fly.
    REQUIRE(fixtures::run("cd " + dir + " && " + bin + " local-mesh '(2,2,2)' -o star.vtk > /dev/null && " + bin + " scan star.vtk 2>&1", out) == 0);
    CHECK(out.find("(database)") != std::string::npos);
    CHECK(out.find("warning") == std::string::npos);
    std::filesystem::remove_all(dir);
}

TEST_CASE("cli: decompose shows progress off a terminal, and --partial keeps what a signal interrupted", "[cli]") {
    // Issue 44: under a batch system's time limit the run ended silent, with
    // no mesh and no log.
    const auto dir = fixtures::temp_dir();
    std::string out;
    REQUIRE(fixtures::run("cd " + dir + " && " + bin + " local-mesh '(0,0,12)' -o ico.vtk", out) == 0);
    REQUIRE(fixtures::run("cd " + dir + " && " + bin + " decompose ico.vtk -o out.vtk 2> err.txt > /dev/null", out) == 0);
    const std::string err = fixtures::slurp(dir + "/err.txt");
    CHECK(err.rfind("decompose: 1 inflations, ", 0) == 0);  // the first line at once, the next ones 10 s apart
    CHECK(err.find(" s)\n") != std::string::npos);
    REQUIRE(fixtures::run("cd " + dir + " && " + bin + " decompose ico.vtk -o out.vtk --quiet 2> err.txt > /dev/null", out) == 0);
    CHECK(fixtures::slurp(dir + "/err.txt").empty());
    // SIGTERM half way (once the first inflation is reported; the rest takes
    // tenths of a second): exit 3, the mesh and the log as far as they got.
    auto stopped_after_first = [&](const std::string& options) {
        return "cd " + dir + " && (" + bin + " decompose ico.vtk " + options +
               " > report.txt 2> err.txt & p=$!; for i in $(seq 2000); do grep -q inflations err.txt 2> /dev/null && break; sleep 0.005; done;"
               " kill -TERM $p; wait $p) 2> /dev/null";
    };
    const int rc = fixtures::run(stopped_after_first("-o part.vtk --partial --json-log log.json"), out);
    CHECK(rc == 3);
    CHECK(std::filesystem::exists(dir + "/part.vtk"));
    const auto log = nlohmann::json::parse(fixtures::slurp(dir + "/log.json"));
    CHECK(log["interrupted"] == true);
    CHECK(log["complete"] == false);
    CHECK(log["inflations"].size() < 8);
    CHECK(fixtures::slurp(dir + "/err.txt").find("interrupted after ") != std::string::npos);
    // Without --partial a signal ends the run as before: nothing written, no temporaries left.
    CHECK(fixtures::run(stopped_after_first("-o none.vtk --json-log none.json"), out) == 128 + 15);
    CHECK(!std::filesystem::exists(dir + "/none.vtk"));
    CHECK(!std::filesystem::exists(dir + "/none.json"));
    for (const auto& f : std::filesystem::directory_iterator(dir)) CHECK(f.path().string().find(".tmp-") == std::string::npos);
    std::filesystem::remove_all(dir);
}

TEST_CASE("cli: decompose --checkpoint and --resume go on where a run stopped, to the same mesh and log", "[cli]") {
    // Issue 44: a kill lost everything a long decomposition had done.
    const auto dir = fixtures::temp_dir();
    std::string out;
    const std::string in = "cd " + dir + " && " + bin;
    REQUIRE(fixtures::run(in + " local-mesh '(0,2,8)' -o a.vtk", out) == 0);
    REQUIRE(fixtures::run(in + " decompose a.vtk -o full.vtk --quiet --json-log full.json", out) == 0);
    // Stopped after 2 of its 5 inflations: the checkpoint stays.
    CHECK(fixtures::run(in + " decompose a.vtk -o p.vtk --quiet --checkpoint ck.json --max-inflations 2 2>&1", out) == 3);
    REQUIRE(std::filesystem::exists(dir + "/ck.json"));
    CHECK(nlohmann::json::parse(fixtures::slurp(dir + "/ck.json"))["inflations"].size() == 2);
    // A checkpoint of another input, and a damaged one, are refused by name.
    REQUIRE(fixtures::run(in + " local-mesh '(0,3,6)' -o b.vtk", out) == 0);
    CHECK(fixtures::run(in + " decompose b.vtk -o x.vtk --quiet --checkpoint ck.json --resume 2>&1", out) == 2);
    CHECK(out.find("checkpoint ck.json: written for another input (a.vtk, fingerprint ") != std::string::npos);
    CHECK(fixtures::run(in + " decompose a.vtk -o x.vtk --quiet --checkpoint ck.json --resume --free-boundary 2>&1", out) == 2);
    CHECK(out.find("checkpoint ck.json: written with the shape kept: resume it the same way") != std::string::npos);
    REQUIRE(fixtures::run("cd " + dir + " && head -c 100 ck.json > bad.json", out) == 0);
    CHECK(fixtures::run(in + " decompose a.vtk -o x.vtk --quiet --checkpoint bad.json --resume 2>&1", out) == 2);
    CHECK(out.find("checkpoint bad.json: malformed (") != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(dir + "/x.vtk"));
    CHECK(fixtures::run(in + " decompose a.vtk -o x.vtk --resume 2>&1", out) == 2);  // --resume needs --checkpoint
    // Resumed: inflations 3 to 5, the same mesh and the same log as the run
    // that was not stopped; the checkpoint is removed once complete.
    REQUIRE(fixtures::run(in + " decompose a.vtk -o r.vtk --quiet --checkpoint ck.json --resume --json-log r.json", out) == 0);
    CHECK(out.find("resumed from ck.json after 2 inflations\n  3. node ") != std::string::npos);
    const auto full = nlohmann::json::parse(fixtures::slurp(dir + "/full.json"));
    const auto resumed = nlohmann::json::parse(fixtures::slurp(dir + "/r.json"));
    CHECK(resumed["inflations"] == full["inflations"]);
    CHECK(resumed["resumed_from"]["inflations"] == 2);
    const hexnode::HexMesh a = hexnode::read_hex_mesh(dir + "/full.vtk"), b = hexnode::read_hex_mesh(dir + "/r.vtk");
    CHECK(a.hexes == b.hexes);
    CHECK(a.points == b.points);
    CHECK_FALSE(std::filesystem::exists(dir + "/ck.json"));
    // Without a checkpoint file, --resume starts afresh.
    REQUIRE(fixtures::run(in + " decompose a.vtk -o s.vtk --quiet --checkpoint ck.json --resume", out) == 0);
    CHECK(out.find("resumed") == std::string::npos);
    std::filesystem::remove_all(dir);
}

TEST_CASE("cli: the other long commands show progress off a terminal too, and --quiet silences it", "[cli]") {
    // Issue 44: only decompose and optimize printed progress elsewhere than
    // on a terminal. enumerate reports once a second, certify per level.
    const auto dir = fixtures::temp_dir();
    std::string out;
    REQUIRE(fixtures::run(bin + " enumerate -N 16 --format count --threads 1 2> " + dir + "/err.txt", out) == 0);
    const std::string err = fixtures::slurp(dir + "/err.txt");
    CHECK(err.rfind("enumerate: ", 0) == 0);
    CHECK(err.find(" classes (1 s)\n") != std::string::npos);
    REQUIRE(fixtures::run(bin + " enumerate -N 16 --format count --threads 1 --quiet 2> " + dir + "/err.txt", out) == 0);
    CHECK(fixtures::slurp(dir + "/err.txt").empty());
    REQUIRE(fixtures::run(bin + " certify -N 8 --db " + dir + "/c.sqlite 2> " + dir + "/err.txt", out) == 0);
    CHECK(fixtures::slurp(dir + "/err.txt").rfind("certify: ", 0) == 0);
    REQUIRE(fixtures::run(bin + " certify -N 8 --db " + dir + "/q.sqlite --quiet 2> " + dir + "/err.txt", out) == 0);
    CHECK(fixtures::slurp(dir + "/err.txt").empty());
    std::filesystem::remove_all(dir);
}

TEST_CASE("cli: volume cells that are not hexahedra are refused, by name, unless --drop-cells", "[cli]") {
    // Issue 44: a mixed mesh came back from decompose without its tetrahedra, exit 0.
    const auto dir = fixtures::temp_dir();
    std::ofstream(dir + "/mixed.vtk") << "# vtk DataFile Version 3.0\nmixed\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 9 double\n"
                                         "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n0.5 0.5 2\n"
                                         "CELLS 3 19\n8 0 1 2 3 4 5 6 7\n5 4 5 6 7 8\n4 0 1 2 3\nCELL_TYPES 3\n12\n14\n9\n";
    std::string out;
    for (const std::string& cmd : std::vector<std::string>{"scan", "quality", "convert", "decompose"}) {
        INFO(cmd);
        const std::string output = cmd == "convert" ? " -o " + dir + "/x.vtu" : cmd == "decompose" ? " -o " + dir + "/y.vtk" : "";
        CHECK(fixtures::run(bin + " " + cmd + " " + dir + "/mixed.vtk" + output + " 2>&1", out) == 2);
        CHECK(out == "hexnode: error: " + dir + "/mixed.vtk: 1 volume cells are not hexahedra (ignored 1 volume cells that are not hexahedra (cell 1 of type 14)): "
                     "hexnode reads hex meshes, and dropping them changes the part; --drop-cells reads the hexahedra alone\n");
    }
    CHECK(!std::filesystem::exists(dir + "/x.vtu"));
    // Asked for: the pyramid is dropped with a warning; the boundary quad (type 9) silently.
    REQUIRE(fixtures::run(bin + " quality " + dir + "/mixed.vtk --drop-cells 2>&1", out) == 0);
    CHECK(out.find("hexnode: warning: " + dir + "/mixed.vtk: ignored 1 volume cells that are not hexahedra (cell 1 of type 14)\n") != std::string::npos);
    CHECK(out.find("1 hexes, scaled Jacobian") != std::string::npos);
    std::filesystem::remove_all(dir);
}

TEST_CASE("cli: the main job writes into its own folder and reproduces the committed results", "[cli]") {
    // Issue 18: run used to rewrite committed files. It writes into --out,
    // in the repository's layout, and compares every file with the committed
    // one. Without the meshes, Table 1 is not measured and the atlas lacks
    // its mesh tags: exactly those files are named.
    const auto dir = fixtures::temp_dir();
    const std::string src = HEXNODE_SOURCE_DIR;
    const auto committed = std::filesystem::last_write_time(src + "/results/certificates-n10.sqlite");
    std::string out;
    // A quote and a space in --out: the verifier once ran through a shell
    // string that such a path broke (and a $(...) in it would have run).
    const std::string first = dir + "/o'u t";
    REQUIRE(fixtures::run("cd '" + src + "' && " + bin + " run --out \"" + first + "\" --meshes " + dir + "/none --json", out) == 0);
    auto j = nlohmann::json::parse(out);
    CHECK(j["stages"]["verify"]["verified"] == true);
    CHECK(j["stages"]["verify"]["output"].get<std::string>().rfind("VERIFIED: 306 types", 0) == 0);
    CHECK(std::filesystem::last_write_time(src + "/results/certificates-n10.sqlite") == committed);
    CHECK(std::filesystem::exists(first + "/results/certificates-n10.sqlite"));
    CHECK(std::filesystem::exists(first + "/paper_tables/table2_valence6.md"));
    const auto& c = j["stages"]["compare"];
    CHECK(c["identical"] == 330);  // 252 files, and the 78 local meshes' pictures
    CHECK(c["not_regenerated"] == nlohmann::json{"paper_tables/table1_scaled_jacobian.csv", "paper_tables/table1_scaled_jacobian.md",
                                                 "paper_tables/table1_scaled_jacobian.tex"});
    CHECK(c["differ"] == nlohmann::json{"results/atlas/atlas.json", "results/atlas/index.html", "results/atlas/types/n04-4.0.0-1.html",
                                        "results/atlas/types/n06-2.2.2-1.html", "results/atlas/types/n07-1.3.3-1.html",
                                        "results/atlas/types/n08-0.4.4-1.html"});
    // A reference tree with one split row less and one table edited: both named.
    std::filesystem::create_directories(dir + "/ref/results");
    std::filesystem::copy(src + "/paper_tables", dir + "/ref/paper_tables");
    std::filesystem::copy(src + "/results/enumeration-n10.json", dir + "/ref/results/enumeration-n10.json");
    std::filesystem::copy(src + "/results/certificates-n10.sqlite", dir + "/ref/results/certificates-n10.sqlite");
    REQUIRE(fixtures::run("sqlite3 " + dir + "/ref/results/certificates-n10.sqlite 'DELETE FROM splits WHERE rowid = (SELECT max(rowid) FROM splits)'", out) == 0);
    std::ofstream(dir + "/ref/paper_tables/table2_valence6.md", std::ios::app) << "edited\n";
    REQUIRE(fixtures::run("cd '" + src + "' && " + bin + " run --out " + dir + "/out2 --compare " + dir + "/ref --meshes " + dir +
                              "/none --json",
                          out) == 0);
    j = nlohmann::json::parse(out);
    const auto& d = j["stages"]["compare"]["differ"];
    CHECK(std::count(d.begin(), d.end(), "results/certificates-n10.sqlite (table splits: 1 rows only in the new database, 0 only in the committed one)") == 1);
    CHECK(std::count(d.begin(), d.end(), "paper_tables/table2_valence6.md") == 1);
    CHECK(std::count(d.begin(), d.end(), "results/atlas/index.html (not committed)") == 1);
    CHECK(std::count(d.begin(), d.end(), "results/enumeration-n10.json") == 0);
    std::filesystem::remove_all(dir);
}

TEST_CASE("cli: exit codes follow one rule", "[cli][errors]") {
    auto dir = fixtures::temp_dir();
    std::string out;
    // 3: the search ended with open types. Without slack (2,2,2) has no
    // split into types of at most 6 vertices that decompose.
    CHECK(fixtures::run(bin + " certify -N 6 --slack 0 --db " + dir + "/o.sqlite 2>&1", out) == 3);
    CHECK(out.find("  (2,2,2)  key=ER~w  stays open\n") != std::string::npos);
    CHECK(out.find("hexnode: 1 type stays open (not decomposable within the universe); see the report") != std::string::npos);
    CHECK(fixtures::run(bin + " minimal '(0,3,6)' --max-splits 1", out) == 3);
    CHECK(out == "(0,3,6)  key=HEutZhj  no decomposition with <= 1 splits within n <= 11\n");
    // Huge runs are estimated and refused before any work (exit 2).
    CHECK(fixtures::run(bin + " enumerate -N 30 --format count 2>&1", out) == 2);
    CHECK(out.find("enumerate -N 30: about 5.16e+19 types (A000109 extrapolated beyond n = 20), about ") != std::string::npos);
    CHECK(out.find("That is more than a day: pass --yes to run it anyway, or split it with --part i/m") != std::string::npos);
    CHECK(fixtures::run(bin + " run -N 30 2>&1", out) == 2);
    CHECK(out.find("run --max-vertices 30 outside 4..16") != std::string::npos);
    // A limit ends the search with the bound proven and the best tree at hand (exit 3).
    CHECK(fixtures::run(bin + " minimal '(0,0,12)' --universe 14 --time-limit 0.001", out) == 3);
    CHECK(out.find("stopped by the time limit") != std::string::npos);
    CHECK(out.find("splits proven (universe n <= 14") != std::string::npos);
    CHECK(out.find("best tree found (quick, not proven minimal): ") != std::string::npos);
    // 1: a check answered no; 0: yes.
    CHECK(fixtures::run(bin + " check-recipe '(0,0,12)=(0,4,4)+n(0,2,8)'", out) == 1);
    CHECK(fixtures::run(bin + " check-recipe '(0,3,6)=(0,4,4)+5(0,4,4)'", out) == 0);
    // 2: bad input or usage.
    CHECK(fixtures::run(bin + " certify -N 99 --db " + dir + "/x.sqlite 2>&1", out) == 2);
    CHECK(fixtures::run(bin + " no-such-command 2>&1", out) == 2);
    std::filesystem::remove_all(dir);
}

TEST_CASE("cli: decompose a local mesh, and an incomplete one", "[cli][decomposition]") {
    auto dir = fixtures::temp_dir();
    std::string out;
    const std::string src = HEXNODE_SOURCE_DIR;
    REQUIRE(fixtures::run(bin + " local-mesh '(1,3,3)' -o " + dir + "/n.vtk", out) == 0);
    // The search's report, with the boundary free (the stages and the shape
    // kept: "decompose reports its stages" below).
    REQUIRE(fixtures::run("cd '" + src + "' && " + bin + " decompose " + dir + "/n.vtk -o " + dir + "/d.mesh --free-boundary --json-log " + dir + "/log.json",
                          out) == 0);
    {
        // The text report on stdout, the same run's JSON log in the file.
        std::ifstream log(dir + "/log.json");
        const auto jl = nlohmann::json::parse(log);
        CHECK(jl["complete"] == true);
        CHECK(jl["inflations"].size() == 2);
        CHECK(jl["inflations"][0]["split"] == "(1,3,3) = (0,4,4) +4 (2,3,0)");
        CHECK(jl["inflations"][0]["backtracks"] == 0);
    }
    CHECK(out.find("decompose " + dir + "/n.vtk: 1 nodes (potential 2 splits)\n"
                   "  1. node 0 (1,3,3): (1,3,3) = (0,4,4) +4 (2,3,0) [recipe (database)]; sheet of 4 faces; through 1 node: 0 (1,3,3) -> (0,4,4) + curve(3); 1 nodes left\n") == 0);
    CHECK(out.find("result: 18 hexes, 0 nodes, 3 curves (0 closed); curves per valence:  3: 1  5: 2\n") != std::string::npos);
    // Crossing sheets are tried only at a dead end: none here, the same run
    // (but for the stages' seconds).
    const auto untimed = [](const std::string& report) { return std::regex_replace(report, std::regex(", [0-9.]+ s\n"), ", _ s\n"); };
    const std::string first = untimed(out);
    REQUIRE(fixtures::run("cd '" + src + "' && " + bin + " decompose " + dir + "/n.vtk -o " + dir + "/d.mesh --free-boundary --no-crossing", out) == 0);
    CHECK(untimed(out) == first);
    REQUIRE(fixtures::run(bin + " scan " + dir + "/d.mesh --json", out) == 0);
    auto j = nlohmann::json::parse(out);
    CHECK(j["nodes"].empty());
    CHECK(j["inverted_hexes"] == 0);
    // (0,2,8)'s local mesh stopped after one of its five inflations: two
    // nodes left, nothing written unless --partial.
    REQUIRE(fixtures::run(bin + " local-mesh '(0,2,8)' -o " + dir + "/b.vtk", out) == 0);
    const std::string once = " decompose " + dir + "/b.vtk -o " + dir + "/x.vtk --max-inflations 1";
    CHECK(fixtures::run("cd '" + src + "' && " + bin + once + " 2>&1", out) == 3);
    CHECK(out.find("hexnode: 2 nodes left (vertices 0 51): --max-inflations 1 reached") != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(dir + "/x.vtk"));
    CHECK(fixtures::run("cd '" + src + "' && " + bin + once + " --partial 2>&1", out) == 3);
    CHECK(std::filesystem::exists(dir + "/x.vtk"));
    CHECK(fixtures::run(bin + " decompose " + dir + "/n.vtk -o " + dir + "/x.stl 2>&1", out) == 2);
    CHECK(out.find("x.stl: unknown mesh format (expected .vtk, .vtu, .mesh, .msh or .ovm)") != std::string::npos);
    // A --json-log path that cannot be created fails before the run, and
    // the mesh is not written either.
    CHECK(fixtures::run(bin + " decompose " + dir + "/n.vtk -o " + dir + "/y.vtk --json-log " + dir + "/no/such/dir/log.json 2>&1", out) == 2);
    CHECK(out.find(dir + "/no/such/dir/log.json") != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(dir + "/y.vtk"));
    std::filesystem::remove_all(dir);
}

TEST_CASE("cli: decompose --escapes and --relax mark the escapes and the relaxations in the report and the log", "[cli][decomposition]") {
    auto dir = fixtures::temp_dir();
    std::string out;
    const std::string src = HEXNODE_SOURCE_DIR;
    REQUIRE(fixtures::run(bin + " local-mesh '(0,0,12)' -o " + dir + "/i.vtk", out) == 0);
    const std::string cmd = "cd '" + src + "' && " + bin + " decompose " + dir + "/i.vtk -o " + dir + "/d.vtk --restarts 0 --relax-placements 0 --free-boundary --first-fit";
    CHECK(fixtures::run(cmd + " --escapes 0 2>&1", out) == 3);  // two nodes left
    REQUIRE(fixtures::run(cmd + " --escapes 4 --json-log " + dir + "/log.json", out) == 0);
    CHECK(out.find("  8. node 111 (0,4,4): (0,4,4) = (0,4,4,1) +4 (2,3,0) [other split]; sheet of 4 faces [an escape from a dead end: the potential is now 3]") !=
          std::string::npos);
    std::ifstream log(dir + "/log.json");
    const auto j = nlohmann::json::parse(log);
    CHECK(j["complete"] == true);
    std::vector<int> escapes;
    for (size_t i = 0; i < j["inflations"].size(); ++i)
        if (j["inflations"][i].value("escape", false)) escapes.push_back(static_cast<int>(i) + 1);
    CHECK(escapes == std::vector<int>{8, 10});
    CHECK_FALSE(j.contains("relaxations"));  // only with --relax
    CHECK(fixtures::run(cmd + " --escapes 1001 2>&1", out) == 2);
    CHECK(out.find("--escapes: Value 1001 not in range 0 to 1000") != std::string::npos);
    CHECK(fixtures::run(cmd + " --rings 17 2>&1", out) == 2);
    CHECK(out.find("--rings: Value 17 not in range 1 to 16") != std::string::npos);
    // --relax: each of the two dead ends is relaxed first (the report says
    // by how much, and how far the boundary moved), then left by an escape.
    REQUIRE(fixtures::run(cmd + " --escapes 4 --relax --json-log " + dir + "/relaxed.json", out) == 0);
    size_t lines = 0;
    for (size_t at = 0; (at = out.find("  (the mesh relaxed at a dead end: minimum scaled Jacobian ", at)) != std::string::npos; ++at) ++lines;
    CHECK(lines == 2);
    CHECK(out.find("of the diagonal)") != std::string::npos);
    std::ifstream relaxed_log(dir + "/relaxed.json");
    const auto k = nlohmann::json::parse(relaxed_log);
    CHECK(k["complete"] == true);
    CHECK(k["relaxations"] == 2);
    std::vector<int> relaxed;
    for (size_t i = 0; i < k["inflations"].size(); ++i)
        if (k["inflations"][i].contains("relaxed_before")) {
            relaxed.push_back(static_cast<int>(i) + 1);
            const auto& r = k["inflations"][i]["relaxed_before"];
            CHECK(r["min_scaled_jacobian_after"].get<double>() > r["min_scaled_jacobian_before"].get<double>());
            CHECK(r["boundary_drift"].get<double>() > 0);
        }
    CHECK(relaxed == std::vector<int>{8, 10});
    std::filesystem::remove_all(dir);
}

TEST_CASE("cli: decompose --relax-placements says which sheet was placed by relaxing and by how much", "[cli][decomposition]") {
    // The mesh of the library's test: the (2,2,2) local mesh refined once,
    // vertex 86 pushed so that no sheet's copies can be placed (it inverts 4
    // hexes: refused unless --keep-inverted).
    auto dir = fixtures::temp_dir();
    std::string out;
    const std::string src = HEXNODE_SOURCE_DIR;
    REQUIRE(fixtures::run(bin + " local-mesh '(2,2,2)' --placed -o " + dir + "/l.vtk", out) == 0);
    REQUIRE(fixtures::run(bin + " refine " + dir + "/l.vtk -o " + dir + "/r.vtk", out) == 0);
    hexnode::HexMesh m = hexnode::read_hex_mesh(dir + "/r.vtk");
    REQUIRE(m.hexes.size() == 64);
    m.points[86][0] -= 0.17, m.points[86][1] -= 0.03, m.points[86][2] += 0.61;
    {
        std::ofstream f(dir + "/p.vtk");
        hexnode::write_hex_mesh(m, dir + "/p.vtk", f, "pushed");
    }
    const std::string cmd = "cd '" + src + "' && " + bin + " decompose " + dir + "/p.vtk -o " + dir + "/d.vtk --restarts 0 --free-boundary --keep-inverted";
    CHECK(fixtures::run("cd '" + src + "' && " + bin + " decompose " + dir + "/p.vtk -o " + dir + "/d.vtk 2>&1", out) == 2);
    CHECK(out.find("the input has 4 inverted or flat hexes (hex 2, 3, 52, 53): untangle it first") != std::string::npos);
    CHECK(fixtures::run(cmd + " --untangle 2>&1", out) == 2);  // the two exclude each other
    CHECK(fixtures::run(cmd + " --relax-placements 0 --escapes 0 2>&1", out) == 3);
    CHECK(out.find("the copies cannot be placed without inverting a hex") != std::string::npos);
    CHECK(fixtures::run(cmd + " --relax-placements 1 --escapes 0 2>&1", out) == 3);  // the placement leaves the boundary 10.76% off the surface: over 10%
    REQUIRE(fixtures::run(cmd + " --relax-placements 1 --max-boundary-distance 0.2 --json-log " + dir + "/log.json", out) == 0);
    CHECK(out.find("  1. node 0 (2,2,2): (2,2,2) = (2,3,0) +4 (0,5,2) [recipe (database)]; sheet of ") != std::string::npos);
    CHECK(out.find(" [placed by relaxing the mesh: minimum scaled Jacobian -0.0883 -> 0.8660, the boundary moved up to 25.59% of the diagonal, 10.76% off the input's surface]") != std::string::npos);
    CHECK(out.find("0 nodes, 2 curves") != std::string::npos);
    std::ifstream log(dir + "/log.json");
    const auto j = nlohmann::json::parse(log);
    CHECK(j["complete"] == true);
    CHECK(j["placement_relaxations"] == 1);
    const auto& p = j["inflations"][0]["placed_by_relaxation"];
    CHECK(p["min_scaled_jacobian_before"].get<double>() < 0);
    CHECK(p["min_scaled_jacobian_after"].get<double>() > 0.8);
    CHECK(p["boundary_drift"].get<double>() > 0);
    CHECK(fixtures::run(cmd + " --relax-placements 101 2>&1", out) == 2);
    CHECK(out.find("--relax-placements: Value 101 not in range 0 to 100") != std::string::npos);
    std::filesystem::remove_all(dir);
}

TEST_CASE("cli: optimize says how far a free boundary moved", "[cli][mesh_optimizer]") {
    auto dir = fixtures::temp_dir();
    std::string out;
    REQUIRE(fixtures::run(bin + " local-mesh '(1,3,3)' --placed -o " + dir + "/t.vtk", out) == 0);
    REQUIRE(fixtures::run(bin + " optimize " + dir + "/t.vtk -o " + dir + "/o.vtk", out) == 0);
    CHECK(out.find("10 hexes, minimum scaled Jacobian 0.5231 -> 0.8371 (") != std::string::npos);
    // Issue 44: the boundary measured both ways from the input (here the
    // mesh given), with its feature edges.
    CHECK(out.find("; the boundary moved up to 18.48% of the diagonal; boundary 7.162% / 15.884% off (to / from " + dir + "/t.vtk), features 0 of 40 kept) -> " +
                   dir + "/o.vtk") != std::string::npos);
    REQUIRE(fixtures::run(bin + " optimize " + dir + "/t.vtk -o " + dir + "/f.vtk --fixed-boundary", out) == 0);
    CHECK(out.find("minimum scaled Jacobian 0.5231 -> 0.5314 (") != std::string::npos);
    CHECK(out.find("boundary moved") == std::string::npos);
    REQUIRE(fixtures::run(bin + " optimize " + dir + "/t.vtk -o " + dir + "/j.vtk --json", out) == 0);
    const auto j = nlohmann::json::parse(out);
    CHECK(j["boundary_drift"].get<double>() == Approx(0.1848).margin(1e-4));
    CHECK(j["fixed_boundary"] == false);
    CHECK_FALSE(j.contains("surface_distance"));  // only with --sliding-boundary
    // Sliding: between the two, and the line says how far the boundary slid
    // and how far off its surface it went.
    REQUIRE(fixtures::run(bin + " optimize " + dir + "/t.vtk -o " + dir + "/s.vtk --sliding-boundary", out) == 0);
    CHECK(out.find("minimum scaled Jacobian 0.5231 -> 0.6790 (") != std::string::npos);
    CHECK(out.find("; the boundary slid up to 7.32% of the diagonal, 2.975% off this mesh's surface (25 corner and edge vertices fixed); boundary 2.975% / "
                   "2.586% off (to / from " + dir + "/t.vtk), features 31 of 40 kept) -> ") != std::string::npos);
    REQUIRE(fixtures::run(bin + " optimize " + dir + "/t.vtk -o " + dir + "/s.vtk --sliding-boundary --json", out) == 0);
    const auto k = nlohmann::json::parse(out);
    CHECK(k["sliding_boundary"] == true);
    CHECK(k["surface_distance"].get<double>() == Approx(0.02975).margin(1e-5));
    CHECK(k["fixed_features"] == 25);
    CHECK(fixtures::run(bin + " optimize " + dir + "/t.vtk -o " + dir + "/x.vtk --sliding-boundary --fixed-boundary 2>&1", out) == 2);
    CHECK(out.find("--fixed-boundary excludes --sliding-boundary") != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(dir + "/x.vtk"));
    std::filesystem::remove_all(dir);
}

TEST_CASE("cli: optimize --onto pulls a moved boundary back onto the input's surface", "[cli][boundary_pullback]") {
    auto dir = fixtures::temp_dir();
    std::string out;
    REQUIRE(fixtures::run(bin + " local-mesh '(0,4,4)' --placed -o " + dir + "/t.vtk", out) == 0);
    REQUIRE(fixtures::run(bin + " optimize " + dir + "/t.vtk -o " + dir + "/o.vtk", out) == 0);  // the boundary moves (18.80%)
    REQUIRE(fixtures::run(bin + " optimize " + dir + "/o.vtk --onto " + dir + "/t.vtk -o " + dir + "/p.vtk", out) == 0);
    CHECK(out.find("12 hexes, the boundary pulled onto " + dir + "/t.vtk's surface in 10 stages: farthest boundary vertex 7.755% -> 0.000% of the "
                   "diagonal, minimum scaled Jacobian 0.9079 -> 0.5934 (") != std::string::npos);
    // Every vertex is back on the surface, but not the edges and faces
    // between them: the two-sided figures from the --onto mesh say so.
    CHECK(out.find(" s; boundary 5.223% / 13.120% off (to / from " + dir + "/t.vtk), features 4 of 42 kept) -> " + dir + "/p.vtk") != std::string::npos);
    REQUIRE(fixtures::run(bin + " optimize " + dir + "/o.vtk --onto " + dir + "/t.vtk -o " + dir + "/p.vtk --json", out) == 0);
    const auto j = nlohmann::json::parse(out);
    CHECK(j["complete"] == true);
    CHECK(j["stages_done"] == 10);
    CHECK(j["distance_after"].get<double>() < 1e-12);
    CHECK(j["reference"] == dir + "/t.vtk");
    CHECK(j["boundary_to_input"].get<double>() == Approx(0.05223).margin(1e-5));
    CHECK(j["input_to_boundary"].get<double>() == Approx(0.13120).margin(1e-5));
    CHECK_FALSE(j.contains("stopped"));
    // --reference measures from another mesh: the free optimisation's
    // result slid, measured from the part before it moved.
    REQUIRE(fixtures::run(bin + " optimize " + dir + "/o.vtk --sliding-boundary --reference " + dir + "/t.vtk -o " + dir + "/r.vtk --json", out) == 0);
    const auto k = nlohmann::json::parse(out);
    CHECK(k["reference"] == dir + "/t.vtk");
    CHECK(k["boundary_to_input"].get<double>() == Approx(0.07755).margin(1e-5));  // not the 0.02% it slid off its own surface
    CHECK(k["surface_distance"].get<double>() < 0.001);
    CHECK(k["input_features_kept"] == 0);
    CHECK(fixtures::run(bin + " optimize " + dir + "/o.vtk --reference " + dir + "/absent.vtk -o " + dir + "/x.vtk 2>&1", out) == 2);
    REQUIRE(fixtures::run(bin + " quality " + dir + "/p.vtk", out) == 0);
    CHECK(out.find("min 0.5934") != std::string::npos);
    CHECK(out.find(", 0 inverted") != std::string::npos);
    // A surface it cannot reach, (4,0,0)'s: exit 3, written as far as it got.
    REQUIRE(fixtures::run(bin + " local-mesh '(4,0,0)' -o " + dir + "/s.vtk", out) == 0);
    CHECK(fixtures::run(bin + " optimize " + dir + "/o.vtk --onto " + dir + "/s.vtk -o " + dir + "/q.vtk --stages 2 2>&1", out) == 3);
    CHECK(out.find("the boundary pulled toward " + dir + "/s.vtk's surface, 2 of 2 stages done (stopped: the last stage's full move inverted a hex; "
                   "half of it did not): farthest boundary vertex 17.640% -> 5.201% of the diagonal") != std::string::npos);
    CHECK(out.find("hexnode: optimize --onto stopped: the last stage's full move inverted a hex") != std::string::npos);
    REQUIRE(fixtures::run(bin + " quality " + dir + "/q.vtk", out) == 0);
    CHECK(out.find(", 0 inverted") != std::string::npos);
    CHECK(fixtures::run(bin + " optimize " + dir + "/o.vtk --onto " + dir + "/t.vtk -o " + dir + "/x.vtk --stages 0 2>&1", out) == 2);
    CHECK(out.find("--stages: Value 0 not in range 1 to 100") != std::string::npos);
    CHECK(fixtures::run(bin + " optimize " + dir + "/o.vtk --onto " + dir + "/t.vtk -o " + dir + "/x.vtk --fixed-boundary 2>&1", out) == 2);
    CHECK(fixtures::run(bin + " optimize " + dir + "/o.vtk --onto " + dir + "/absent.vtk -o " + dir + "/x.vtk 2>&1", out) == 2);
    CHECK_FALSE(std::filesystem::exists(dir + "/x.vtk"));
    std::filesystem::remove_all(dir);
}

TEST_CASE("cli: quality of a mesh", "[cli][mesh_quality]") {
    auto dir = fixtures::temp_dir();
    std::string out;
    std::ofstream(dir + "/cube.vtk") << kUnitCubeVtk;
    REQUIRE(fixtures::run(bin + " quality " + dir + "/cube.vtk --per-hex " + dir + "/q.vtk", out) == 0);
    CHECK(out == dir + "/cube.vtk: 1 hexes, scaled Jacobian (corners) min 1.0000, mean 1.0000, 0 inverted\n"
                       "histogram (hexes per tenth of (0, 1]): 0 0 0 0 0 0 0 0 0 1\n"
                       "  worst hexes: hex  scaled Jacobian  centroid\n"
                       "           0           1.0000  (0.500, 0.500, 0.500)\n");
    REQUIRE(fixtures::run("tail -3 " + dir + "/q.vtk", out) == 0);
    CHECK(out == "SCALARS scaled_jacobian double 1\nLOOKUP_TABLE default\n1\n");
    REQUIRE(fixtures::run(bin + " quality " + dir + "/cube.vtk --metric verdict --json", out) == 0);
    CHECK(nlohmann::json::parse(out)["min"] == 1.0);
    CHECK(fixtures::run(bin + " quality " + dir + "/cube.vtk --metric best 2>&1", out) == 2);
    std::filesystem::remove_all(dir);
}

TEST_CASE("cli: refine a mesh", "[cli][hex_refinement]") {
    auto dir = fixtures::temp_dir();
    std::string out;
    std::ofstream(dir + "/cube.vtk") << kUnitCubeVtk;
    REQUIRE(fixtures::run(bin + " refine " + dir + "/cube.vtk --levels 2 -o " + dir + "/r.mesh", out) == 0);
    CHECK(out == dir + "/cube.vtk: 1 hexes -> 64 hexes, 125 points -> " + dir + "/r.mesh\n");
    REQUIRE(fixtures::run(bin + " quality " + dir + "/r.mesh --json", out) == 0);
    CHECK(nlohmann::json::parse(out)["min"] == 1.0);
    CHECK(fixtures::run(bin + " refine " + dir + "/cube.vtk --levels 5 -o " + dir + "/x.vtk 2>&1", out) == 2);
    CHECK(out.find("levels must be 0..4, not 5") != std::string::npos);
    CHECK(!std::filesystem::exists(dir + "/x.vtk"));
    // A result that will not fit is refused before the work, with the sizes:
    // 1,000 hexes 4 times is 4,096,000 hexes, about 1.15 GB at its peak,
    // under a 300 MB address space (it once died of bad_alloc, exit 4).
    // AddressSanitizer cannot start under ulimit -v (it reserves terabytes
    // of shadow address space), so a sanitizer build skips this part.
#ifndef HEXNODE_TEST_ASAN
    {
        std::ofstream f(dir + "/g.mesh");
        hexnode::write_hex_mesh(fixtures::grid(10, 10, 10), dir + "/g.mesh", f, "10 x 10 x 10");
    }
    CHECK(fixtures::run("ulimit -v 300000; " + bin + " refine " + dir + "/g.mesh --levels 4 -o " + dir + "/x.vtk 2>&1", out) == 2);
    CHECK(out.rfind("hexnode: error: refine --levels 4 of " + dir + "/g.mesh: 1000 hexes become 4096000 hexes and 4173281 points, about 1.15 GB of "
                    "memory, and this process may allocate ", 0) == 0);
    CHECK(out.find("(the machine's available memory, ulimit -v and -d): refine fewer levels") != std::string::npos);
    CHECK(!std::filesystem::exists(dir + "/x.vtk"));
    REQUIRE(fixtures::run("ulimit -v 300000; " + bin + " refine " + dir + "/g.mesh --levels 1 -o " + dir + "/x.vtk", out) == 0);
    CHECK(out == dir + "/g.mesh: 1000 hexes -> 8000 hexes, 9261 points -> " + dir + "/x.vtk\n");
#endif
    std::filesystem::remove_all(dir);
}

TEST_CASE("cli: certify and query", "[cli][certifier]") {
    auto dir = fixtures::temp_dir();
    std::string out;
    REQUIRE(fixtures::run(bin + " certify -N 9 --order first --db " + dir + "/f.sqlite", out) == 0);
    CHECK(out.find("   9       50      1     48          1         0     0   (0, 0)\n") != std::string::npos);
    CHECK(out.find("exceptions (no shrinking split with decomposable children): 4\n") != std::string::npos);
    REQUIRE(fixtures::run(bin + " certify -N 9 --db " + dir + "/c.sqlite", out) == 0);
    CHECK(out.find("   9       50      1      0         40         9     0   (0, 0)\n") != std::string::npos);
    CHECK(out.find("nodes of the class whose stored tree is the optimum at its quality bound: 68 of 68\n") != std::string::npos);
    CHECK(out.find("  quality bound:  0.866: 64  0.951: 4\n") != std::string::npos);
    CHECK(out.find("types whose stored split has a child not smaller than the type: 20\n") != std::string::npos);
    CHECK(fixtures::run(bin + " certify -N 9 --db " + dir + "/c.sqlite 2>&1", out) == 2);
    CHECK(out.find("exists: pass --resume") != std::string::npos);
    REQUIRE(fixtures::run(bin + " query '(1,3,3)' --db " + dir + "/c.sqlite", out) == 0);
    CHECK(out ==
          "(1,3,3)  key=FJz\\w  n=7  aut=6  class=node  splits=2  depth=2  rule=fixpoint\n"
          "  quality bound 0.866 (leaves: 3 5 5); best by quality bound, then splits, then largest valence among trees whose "
          "types have at most 9 vertices (11 for types with no tree there); exact: no tree with this quality bound has fewer "
          "splits\n"
          "  (1,3,3) = (0,4,4) +4 (2,3,0)\n"
          "    (0,4,4) = (0,5,2) +4 (0,5,2)\n"
          "      (0,5,2) curve, valence 5\n"
          "      (0,5,2) curve, valence 5\n"
          "    (2,3,0) curve, valence 3\n");
    REQUIRE(fixtures::run(bin + " query '(1,3,3)' --db " + dir + "/f.sqlite", out) == 0);
    CHECK(out.find("the first decomposition found (database class n<=9 slack=2 order=first), not optimised\n") !=
          std::string::npos);
    REQUIRE(fixtures::run(bin + " query '(2,0,6)' --all --json --db " + dir + "/c.sqlite", out) == 0);
    auto j = nlohmann::json::parse(out);
    CHECK(j.at(0).at("quality_bound") == Approx(hexnode::leaf_quality(3)));
    CHECK(j.at(0).at("exact") == true);
    CHECK(j.at(0).at("gap") == 0);
    REQUIRE(j.at(0).at("pareto").size() == 1);
    CHECK(j.at(0).at("pareto").at(0).at("splits") == 4);
    REQUIRE(fixtures::run(bin + " query '(0,4,4)' --json --db " + dir + "/c.sqlite", out) == 0);
    CHECK(out.find("\"leaf\": \"(0,5,2) curve, valence 5\"") != std::string::npos);
    CHECK(fixtures::run(bin + " query '(0,0,12)' --db " + dir + "/c.sqlite 2>&1", out) == 2);
    CHECK(out.find("signature (0,0,12) has n = 12, outside " + dir + "/c.sqlite (class n<=9 slack=2 order=best); decompose it "
                   "on the fly: hexnode minimal \"(0,0,12)\" --order best") != std::string::npos);
    CHECK(fixtures::run(bin + " query '(1,0,0)' --db " + dir + "/c.sqlite 2>&1", out) == 2);
    CHECK(out.find("no triangulation has signature (1,0,0): the sum over the degrees d of (6 - d) x count must be 12 (Euler's "
                   "formula), and here it is 3") != std::string::npos);
    CHECK(fixtures::run(bin + " query '(0,1,10,1)' --db " + dir + "/c.sqlite 2>&1", out) == 2);
    CHECK(out.find("outside") != std::string::npos);
    REQUIRE(fixtures::run(bin + " query 0,4,4 --db " + dir + "/c.sqlite", out) == 0);  // no parentheses
    CHECK(out.rfind("(0,4,4)  key=G`zTzw", 0) == 0);
    std::ofstream(dir + "/junk.sqlite") << "not a database at all, but long enough to look like a file";
    CHECK(fixtures::run(bin + " query '(0,4,4)' --db " + dir + "/junk.sqlite 2>&1", out) == 2);
    CHECK(out.find("file is not a database") != std::string::npos);
    std::filesystem::remove_all(dir);
}

TEST_CASE("cli: scan and local-mesh", "[cli][scan]") {
    auto dir = fixtures::temp_dir();
    std::string out;
    const std::string src = HEXNODE_SOURCE_DIR;
    REQUIRE(fixtures::run(bin + " local-mesh '(0,4,4)' -o " + dir + "/n.vtk", out) == 0);
    CHECK(out.find("local mesh of (0,4,4): 12 hexes") != std::string::npos);
    REQUIRE(fixtures::run("cd '" + src + "' && " + bin + " scan " + dir + "/n.vtk --json", out) == 0);
    auto j = nlohmann::json::parse(out);
    REQUIRE(j["nodes"].size() == 1);
    CHECK(j["nodes"][0]["vertex"] == 0);
    CHECK(j["nodes"][0]["signature"] == "(0,4,4)");
    CHECK(j["nodes"][0]["key"] == "G`zTzw");
    CHECK(j["nodes"][0]["recipe"] == "(0,4,4) = (0,5,2) +4 (0,5,2)");
    CHECK(j["nodes"][0]["recipe_source"] == "database");
    CHECK(j["inverted_hexes"] == 0);
    CHECK(fixtures::run(bin + " local-mesh '(2,2,2,2)' -o " + dir + "/x.vtk 2>&1", out) == 2);
    CHECK(out.find("2 types have signature (2,2,2,2); choose one with --key:") != std::string::npos);
    CHECK(fixtures::run(bin + " scan " + dir + "/missing.vtk 2>&1", out) == 2);
    CHECK(out.find("cannot open") != std::string::npos);
    std::filesystem::remove_all(dir);
}

TEST_CASE("cli: scan of the shared meshes takes every recipe from the database", "[cli][scan][meshes]") {
    const std::string meshes = fixtures::shared_meshes_or_skip();
    if (meshes.empty()) return;
    auto dir = fixtures::temp_dir();
    std::string out;
    const std::string src = HEXNODE_SOURCE_DIR;
    // Every node type met in the shared meshes has a recipe from the database.
    for (std::string f : {"lever_arm.mesh", "knob.mesh", "cube_minus_sphere.mesh", "Cpadded.vtk"}) {
        INFO(f);
        REQUIRE(fixtures::run("cd '" + src + "' && " + bin + " scan " + meshes + "/" + f + " --json --vtk " + dir + "/g.vtk", out) == 0);
        auto s = nlohmann::json::parse(out);
        CHECK(!s["nodes"].empty());
        for (auto& n : s["nodes"]) {
            CHECK(n["recipe_source"] == "database");
            CHECK(n["recipe"].get<std::string>().find(" = ") != std::string::npos);
            CHECK(n["splits"].get<long>() >= 1);
        }
        CHECK(std::filesystem::file_size(dir + "/g.vtk") > 100);
    }
    std::filesystem::remove_all(dir);
}

TEST_CASE("cli: draw-recipe and atlas", "[cli][atlas]") {
    auto dir = fixtures::temp_dir();
    std::string out;
    const std::string src = HEXNODE_SOURCE_DIR;
    const std::string db = src + "/results/certificates-n12.sqlite";
    REQUIRE(fixtures::run(bin + " draw-recipe '(0,3,6)' --db " + db + " -o " + dir + "/t.svg", out) == 0);
    CHECK(out == "decomposition of (0,3,6): 3 splits, depth 2 (database " + db + ") -> " + dir + "/t.svg\n");
    CHECK(std::filesystem::file_size(dir + "/t.svg") > 1000);
    REQUIRE(fixtures::run(bin + " draw-recipe '(0,3,6)' --db " + dir + "/none.sqlite -o " + dir + "/u.svg 2>&1", out) == 0);
    CHECK(out.find("not found: the tree is found on the fly") != std::string::npos);
    CHECK(out.find("3 splits, depth 2 (on the fly)") != std::string::npos);
    CHECK(fixtures::run(bin + " draw-recipe '(0,3,5)' -o " + dir + "/v.svg 2>&1", out) == 2);
    CHECK(out.find("(0,3,5)") != std::string::npos);
    CHECK(!std::filesystem::exists(dir + "/v.svg"));

    REQUIRE(fixtures::run(bin + " atlas --db " + db + " --max-n 7 --no-paper -o " + dir + "/atlas --json", out) == 0);
    auto j = nlohmann::json::parse(out);
    CHECK(j["types"] == 11);  // 1 + 1 + 2 + 5, and the two types with n = 8 their best trees pass through
    CHECK(std::filesystem::exists(dir + "/atlas/index.html"));
    CHECK(fixtures::run(bin + " atlas --db " + db + " --max-n 40 -o " + dir + "/b 2>&1", out) == 2);
    CHECK(out.find("--max-n: Value 40 not in range 4 to 12") != std::string::npos);
    CHECK(fixtures::run(bin + " atlas --db " + dir + "/none.sqlite -o " + dir + "/b 2>&1", out) == 2);
    CHECK(out.find("does not exist") != std::string::npos);
    CHECK(fixtures::run(bin + " atlas --db " + db + " --meshes " + dir + "/t.svg -o " + dir + "/b 2>&1", out) == 2);
    CHECK(!std::filesystem::exists(dir + "/b"));
    std::filesystem::remove_all(dir);
}


TEST_CASE("cli: decompose reports its stages, --free-boundary and --no-optimize change them", "[cli][decomposition][shape]") {
    auto dir = fixtures::temp_dir();
    std::string out;
    const std::string src = HEXNODE_SOURCE_DIR;
    REQUIRE(fixtures::run(bin + " local-mesh '(1,3,3)' -o " + dir + "/n.vtk", out) == 0);
    const std::string cmd = "cd '" + src + "' && " + bin + " decompose " + dir + "/n.vtk -o " + dir + "/d.vtk --json";
    auto stages = [&](const std::string& extra) {
        REQUIRE(fixtures::run(cmd + extra, out) == 0);
        return nlohmann::json::parse(out);
    };
    const auto kept = stages("");
    CHECK(kept["keep_shape"] == true);
    REQUIRE(kept["stages"].size() == 3);
    CHECK(kept["stages"][0]["stage"] == "input");
    CHECK(kept["stages"][0]["nodes"] == 1);
    CHECK(kept["stages"][0]["hexes"] == 10);
    CHECK(kept["stages"][0]["boundary_to_input"].get<double>() < 1e-15);
    CHECK(kept["stages"][0]["input_features"] == 30);
    CHECK(kept["stages"][1]["stage"] == "inflations");
    CHECK(kept["stages"][1]["nodes"] == 0);
    CHECK(kept["stages"][1]["hexes"] == 18);
    CHECK(kept["stages"][2]["stage"] == "shape optimisation");
    CHECK(kept["stages"][2]["input_features_kept"] == 30);
    CHECK(kept["stages"][2]["min_scaled_jacobian"].get<double>() >= kept["stages"][1]["min_scaled_jacobian"].get<double>());
    const auto free = stages(" --free-boundary");
    CHECK(free["keep_shape"] == false);
    REQUIRE(free["stages"].size() == 2);  // no shape optimisation
    CHECK(free["stages"][1]["hexes"] == 18);
    CHECK(free["stages"][1]["boundary_to_input"].get<double>() > 0.01);  // the copies moved off the surface
    const auto plain = stages(" --no-optimize");
    REQUIRE(plain["stages"].size() == 2);
    CHECK(plain["stages"][1]["boundary_to_input"] == kept["stages"][1]["boundary_to_input"]);
    // The text report has a line per stage.
    REQUIRE(fixtures::run("cd '" + src + "' && " + bin + " decompose " + dir + "/n.vtk -o " + dir + "/d.vtk", out) == 0);
    CHECK(out.find("  stage input:             1 nodes, 10 hexes, 0 inverted, min SJ 0.8371, boundary 0.000% / 0.000% off (to / from the input), "
                   "features 30 of 30 kept, ") != std::string::npos);
    CHECK(out.find("  stage shape optimisation: 0 nodes, 18 hexes, 0 inverted, ") != std::string::npos);
    CHECK(fixtures::run(cmd + " --feature-angle 0 2>&1", out) == 2);
    CHECK(out.find("--feature-angle") != std::string::npos);
}

TEST_CASE("cli: compare two meshes both ways, and optimize --keep-shape", "[cli][shape]") {
    auto dir = fixtures::temp_dir();
    std::string out;
    auto save = [&](const hexnode::HexMesh& m, const std::string& name) {
        std::ofstream f(dir + "/" + name);
        hexnode::write_vtk(m, f, name);
    };
    save(fixtures::grid(2, 2, 2), "big.vtk");
    save(fixtures::grid(1, 1, 1), "small.vtk");
    REQUIRE(fixtures::run(bin + " compare " + dir + "/big.vtk " + dir + "/small.vtk", out) == 0);
    CHECK(out.find("/big.vtk: 8 hexes, 0 nodes, 0 inverted, minimum scaled Jacobian 1.0000\n") != std::string::npos);
    CHECK(out.find("boundary distance (over the reference's diagonal 3.464): mesh to reference 28.868%, reference to mesh 50.000% (two-sided 50.000%)\n"
                   "feature edges (30 degrees): 3 of the reference's 24 kept within 0.50%; 3 of the mesh's 12 on a reference feature\n") !=
          std::string::npos);
    REQUIRE(fixtures::run(bin + " compare " + dir + "/big.vtk " + dir + "/small.vtk --json", out) == 0);
    const auto j = nlohmann::json::parse(out);
    CHECK(j["hausdorff"].get<double>() == Approx(0.5));
    CHECK(j["reference_features"] == 24);
    CHECK(j["mesh_features_matched"] == 3);
    CHECK(fixtures::run(bin + " compare " + dir + "/big.vtk " + dir + "/none.vtk 2>&1", out) == 2);
    CHECK(fixtures::run(bin + " compare " + dir + "/big.vtk " + dir + "/small.vtk --tolerance 2 2>&1", out) == 2);
    // Paths of any length are printed whole (compare's and optimize's lines
    // were cut at 600 to 1,200 bytes).
    const std::string deep = dir + "/" + std::string(250, 'a') + "/" + std::string(250, 'b') + "/" + std::string(250, 'c');
    std::filesystem::create_directories(deep);
    std::filesystem::copy_file(dir + "/big.vtk", deep + "/big.vtk");
    REQUIRE(fixtures::run(bin + " compare " + deep + "/big.vtk " + deep + "/big.vtk", out) == 0);
    CHECK(out.rfind(deep + "/big.vtk: 8 hexes, 0 nodes, 0 inverted, minimum scaled Jacobian 1.0000\n" + deep + "/big.vtk: 8 hexes", 0) == 0);
    REQUIRE(fixtures::run(bin + " optimize " + deep + "/big.vtk -o " + deep + "/o.vtk", out) == 0);
    CHECK(out.rfind(deep + "/big.vtk: 8 hexes, minimum scaled Jacobian 1.0000 -> 1.0000", 0) == 0);
    CHECK(out.find(") -> " + deep + "/o.vtk\n") != std::string::npos);
    REQUIRE(fixtures::run(bin + " optimize " + deep + "/big.vtk --keep-shape -o " + deep + "/k.vtk", out) == 0);
    CHECK(out.find(") -> " + deep + "/k.vtk\n") != std::string::npos);
    // A shaken grid, optimised with its own shape kept: back to the grid's quality.
    hexnode::HexMesh g = fixtures::grid(3, 3, 3);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> shake(-0.3, 0.3);
    for (auto& p : g.points)  // each vertex along the coordinates it may move in
        for (int j = 0; j < 3; ++j)
            if (p[j] != 0 && p[j] != 3) p[j] += shake(rng);
    save(g, "shaken.vtk");
    REQUIRE(fixtures::run(bin + " optimize " + dir + "/shaken.vtk --keep-shape -o " + dir + "/o.vtk --json", out) == 0);
    const auto o = nlohmann::json::parse(out);
    CHECK(o["keep_shape"] == true);
    CHECK(o["corners"] == 8);
    CHECK(o["min_sj_after"].get<double>() > o["min_sj_before"].get<double>());
    CHECK(o["boundary_to_input"].get<double>() < 1e-12);
    CHECK(o["input_features_kept"] == o["input_features"]);
    CHECK(fixtures::run(bin + " optimize " + dir + "/shaken.vtk --keep-shape --fixed-boundary -o " + dir + "/o.vtk 2>&1", out) == 2);
}

TEST_CASE("cli: untangle a folded grid, decompose refuses it unless --untangle", "[cli][untangler]") {
    auto dir = fixtures::temp_dir();
    std::string out;
    // The 4 x 4 x 4 grid with its interior mirrored in x: 32 inverted hexes.
    hexnode::HexMesh g = fixtures::grid(4, 4, 4);
    for (auto& p : g.points)
        if (p[0] > 0 && p[0] < 4 && p[1] > 0 && p[1] < 4 && p[2] > 0 && p[2] < 4) p[0] = 4 - p[0];
    {
        std::ofstream f(dir + "/folded.vtk");
        hexnode::write_vtk(g, f, "folded");
    }
    REQUIRE(fixtures::run(bin + " untangle " + dir + "/folded.vtk -o " + dir + "/u.vtk --json", out) == 0);
    const auto j = nlohmann::json::parse(out);
    CHECK(j["inverted_before"] == 32);
    CHECK(j["inverted_after"] == 0);
    CHECK(j["untangled"] == true);
    CHECK(j["min_sj_after"].get<double>() > 0.97);
    CHECK(j["boundary_to_input"].get<double>() < 1e-12);
    CHECK(j["input_features_kept"] == j["input_features"]);
    CHECK(hexnode::inverted_hexes(hexnode::read_vtk(dir + "/u.vtk")).empty());
    REQUIRE(fixtures::run(bin + " untangle " + dir + "/folded.vtk --fixed-boundary -o " + dir + "/f.vtk", out) == 0);
    CHECK(out.find(": 64 hexes, 32 -> 0 inverted, minimum scaled Jacobian -1.0000 -> 0.9") != std::string::npos);
    CHECK(out.find("boundary fixed; boundary 0.000% / 0.000% off") != std::string::npos);
    // decompose: refused by name (exit 2, nothing written), or untangled first.
    CHECK(fixtures::run(bin + " decompose " + dir + "/folded.vtk -o " + dir + "/d.vtk 2>&1", out) == 2);
    CHECK(out.find("the input has 32 inverted or flat hexes (hex 1, 2, 5, 6, 9, ...): untangle it first (decompose --untangle, or hexnode untangle; "
                   "--keep-inverted decomposes it as it is)") !=
          std::string::npos);
    CHECK_FALSE(std::filesystem::exists(dir + "/d.vtk"));
    REQUIRE(fixtures::run(bin + " decompose " + dir + "/folded.vtk --untangle -o " + dir + "/d.vtk", out) == 0);
    CHECK(out.find("  stage untangling:        0 nodes, 64 hexes, 0 inverted, min SJ 0.9") != std::string::npos);
    CHECK(hexnode::inverted_hexes(hexnode::read_vtk(dir + "/d.vtk")).empty());
    std::filesystem::remove_all(dir);
}

TEST_CASE("cli: prove --certificates onto a directory is refused up front, onto a FIFO the stream flows through", "[cli][certificate_stream][errors]") {
    // Issue 40: onto a directory it exited 2 but left 64 .chunk-* files
    // beside it; onto a FIFO it wrote the stream, then exited 4 ("cannot get
    // file size") and wrote no report.
    auto dir = fixtures::temp_dir();
    std::string out;
    const std::string db = std::string(HEXNODE_SOURCE_DIR) + "/results/certificates-n12.sqlite";
    std::filesystem::create_directory(dir + "/d");
    CHECK(fixtures::run(bin + " prove -N 7 --db " + db + " --certificates " + dir + "/d -o " + dir + "/r.json 2>&1", out) == 2);
    CHECK(out.find("the certificate stream " + dir + "/d is a directory: give a file name") != std::string::npos);
    long left = 0;
    for (auto& e : std::filesystem::directory_iterator(dir)) left += e.path().filename().string().find(".chunk-") != std::string::npos;
    CHECK(left == 0);
    CHECK_FALSE(std::filesystem::exists(dir + "/r.json"));
    REQUIRE(fixtures::run("mkfifo '" + dir + "/f'", out) == 0);
    REQUIRE(fixtures::run("cd '" + dir + "' && { cat f > s.zst & } && " + bin + " prove -N 7 --db " + db + " --certificates f -o r.json && wait", out) == 0);
    CHECK(out.find(" records, written into a file that is not a regular one (no size); check them with hexnode-verify") != std::string::npos);
    const auto j = nlohmann::json::parse(std::ifstream(dir + "/r.json"));
    CHECK(j["certificates"]["bytes"].is_null());
    CHECK(j["certificates"]["records"] == 1 + 1 + 2 + 5);  // A000109 for n = 4..7
    CHECK(fixtures::run(std::string(HEXNODE_VERIFY) + " --theorem " + dir + "/s.zst --db " + db + " 2>&1", out) == 0);
    CHECK(out.rfind("VERIFIED: theorem for n <= 7", 0) == 0);
    std::filesystem::remove_all(dir);
}

TEST_CASE("cli: an output that cannot be written is refused before the work", "[cli][errors]") {
    // Issue 40 item 9: -o onto a directory was refused only after the whole
    // computation.
    auto dir = fixtures::temp_dir();
    std::string out;
    REQUIRE(fixtures::run(bin + " local-mesh '(0,3,6)' -o " + dir + "/n.vtk", out) == 0);
    std::filesystem::create_directory(dir + "/d.vtk");
    for (const std::string cmd : {"decompose", "optimize", "refine", "untangle"}) {
        INFO(cmd);
        CHECK(fixtures::run(bin + " " + cmd + " " + dir + "/n.vtk -o " + dir + "/d.vtk 2>&1", out) == 2);
        CHECK(out.find(dir + "/d.vtk is a directory: give a file name") != std::string::npos);
        CHECK(fixtures::run(bin + " " + cmd + " " + dir + "/n.vtk -o " + dir + "/none/x.vtk 2>&1", out) == 2);
        CHECK(out.find("cannot write " + dir + "/none/x.vtk: the folder " + dir + "/none does not exist") != std::string::npos);
    }
    std::filesystem::remove_all(dir);
}
