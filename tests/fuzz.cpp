// Mutation fuzzing of every reader (issue 20, item 7).
//
// Each target takes valid inputs built here (the seeds), mutates them with
// a fixed-seed generator (bit flips, random bytes, inserted, deleted and
// repeated ranges, truncation, and numbers replaced by extreme ones: -1,
// 2^32 + 5, LONG_MIN, 20 nines ...) and hands each mutant to the reader.
// A reader may accept a mutant or refuse it with InputError (the CLI's exit
// 2 with a message); any other exception is what main() calls an "internal
// error", and fails the test with the input that caused it. A crash or a
// sanitizer report (cmake -DHEXNODE_SANITIZE=ON) fails it too.
//
// [fuzz] runs 2,000 mutants per text reader and a few hundred per database,
// checkpoint and part (seconds in all), plus a sample through the programs
// themselves, whose exit codes must be 0..3 and never "internal error".
// [.fuzz-long] runs 25 times as many, for developers (about 2 minutes).
#include <catch2/catch.hpp>

#include <array>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <zstd.h>

#include "certificate_db.h"
#include "certification.h"
#include "error.h"
#include "face_list.h"
#include "fixtures.h"
#include "graph6.h"
#include "hex_mesh.h"
#include "local_mesh.h"
#include "mesh_format.h"
#include "vtk_mesh.h"
#include "mesh_scan.h"
#include "planar_code.h"
#include "prover.h"
#include "reader.h"
#include "recipe.h"
#include "recipe_tree.h"
#include "signature.h"

using namespace hexnode;

namespace {

namespace fs = std::filesystem;

const std::string bin = HEXNODE_BINARY, verifier = HEXNODE_VERIFY;

/// Mutants of seed inputs, reproducible from the generator's seed.
class Mutator {
public:
    explicit Mutator(std::uint64_t seed) : rng_(seed) {}

    /// One to four mutations of `s`. `structural` = false keeps the length
    /// (byte and bit changes only: for databases, whose pages must stay put).
    std::string operator()(std::string s, bool structural = true) {
        const int rounds = 1 + static_cast<int>(below(4));
        for (int r = 0; r < rounds; ++r) {
            if (s.empty()) s = "0";
            const size_t at = below(s.size());
            switch (structural ? below(10) : below(2)) {
                case 0: s[at] = static_cast<char>(s[at] ^ (1 << below(8))); break;
                case 1: s[at] = static_cast<char>(below(256)); break;
                case 2: s.insert(at, std::string(1 + below(3), static_cast<char>(below(256)))); break;
                case 3: s.erase(at, 1 + below(std::min<size_t>(16, s.size() - at))); break;
                case 4: s.insert(at, s.substr(at, 1 + below(32))); break;
                case 5: s.resize(at); break;
                case 6:
                case 7: reorder_sections(s); break;
                default: replace_number(s, at); break;
            }
        }
        return s;
    }

private:
    std::mt19937_64 rng_;
    size_t below(size_t n) { return n ? std::uniform_int_distribution<size_t>(0, n - 1)(rng_) : 0; }

    /// The number at or after `at` (else before it; its digits, sign, point
    /// and exponent) becomes an extreme value: integer limits, and the
    /// non-finite and out-of-range spellings a coordinate may take.
    void replace_number(std::string& s, size_t at) {
        static const char* const extreme[] = {"0",          "1",          "-1",         "3",
                                              "2147483647", "2147483648", "4294967301", "-2147483649",
                                              "9223372036854775807",      "-9223372036854775808",
                                              "99999999999999999999",     "1e308",      "nan",
                                              "4611686018427387904",      "inf",        "-inf",
                                              "NaN",        "Infinity",   "1e400",      "-1e400",
                                              "1e-320",     "-0",         "-nan",       "0x1p+1024"};
        auto digit = [&](size_t i) { return i < s.size() && std::isdigit(static_cast<unsigned char>(s[i])); };
        auto numeric = [&](size_t i) { return digit(i) || (i < s.size() && std::strchr(".+-eE", s[i]) && s[i] != '\0'); };
        size_t b = at;
        while (b < s.size() && !digit(b)) ++b;
        if (b == s.size()) {
            b = at;
            while (b > 0 && !digit(b)) --b;
            if (!digit(b)) return;
        }
        while (b > 0 && numeric(b - 1)) --b;
        size_t e = b;
        while (numeric(e)) ++e;
        s.replace(b, e - b, extreme[below(std::size(extreme))]);
    }

    /// Sections (a line starting with a letter and the lines up to the
    /// next such line: MEDIT's keywords, VTK's POINTS, CELLS, CELL_TYPES,
    /// CELL_DATA ...) repeated, dropped or swapped.
    void reorder_sections(std::string& s) {
        std::vector<std::string> parts;  // parts[0]: what comes before the first section
        parts.emplace_back();
        for (size_t i = 0; i < s.size();) {
            const size_t end = std::min(s.find('\n', i), s.size() - 1) + 1;
            const std::string line = s.substr(i, end - i);
            if (std::isalpha(static_cast<unsigned char>(line[0])) && i > 0) parts.emplace_back();
            parts.back() += line;
            i = end;
        }
        if (parts.size() < 3) return;
        const size_t a = 1 + below(parts.size() - 1), b = 1 + below(parts.size() - 1);
        switch (below(3)) {
            case 0: parts.insert(parts.begin() + static_cast<long>(b), parts[a]); break;  // repeated, anywhere
            case 1: parts.erase(parts.begin() + static_cast<long>(a)); break;              // missing
            default: std::swap(parts[a], parts[b]); break;                                  // reordered
        }
        s.clear();
        for (auto& p : parts) s += p;
    }
};

std::string printable(const std::string& s) {
    std::ostringstream o;
    for (unsigned char c : s.substr(0, 400))
        if (c == '\n') o << "\\n";
        else if (c < 32 || c >= 127) o << "\\x" << std::hex << int(c) << std::dec;
        else o << c;
    return o.str();
}

std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

void spit(const std::string& path, const std::string& data) { std::ofstream(path, std::ios::binary | std::ios::trunc) << data; }

/// Run `read` on `runs` mutants of the seeds; every exception but
/// InputError fails, naming the target and the input. Returns how many
/// mutants were accepted (to show the target is not refusing everything).
long fuzz(const std::string& target, const std::vector<std::string>& seeds, long runs, std::uint64_t seed,
          const std::function<void(const std::string&)>& read, bool structural = true) {
    Mutator mutate(seed);
    long accepted = 0, internal = 0;
    for (long i = 0; i < runs && internal < 3; ++i) {
        const std::string input = mutate(seeds[i % seeds.size()], structural);
        try {
            read(input);
            ++accepted;
        } catch (const InputError&) {
        } catch (const std::exception& e) {
            ++internal;
            FAIL_CHECK(target << ": mutant " << i << " gives an internal error: " << e.what() << "\n  input: " << printable(input));
        }
    }
    return accepted;
}

/// The text readers' seeds: the degree <= 5 family in every format.
std::vector<std::string> triangulation_seeds() {
    std::vector<std::string> seeds;
    std::string pc = planar_code_header(), ascii, g6;
    for (auto& f : fixtures::degree5_family()) {
        append_planar_code(f.t, pc);
        ascii += to_planar_ascii(f.t) + "\n";
        g6 += to_graph6(f.t) + "\n";
        seeds.push_back(to_face_list(f.t));
    }
    seeds.insert(seeds.end(), {pc, ascii, g6, ">>graph6<<" + g6});
    return seeds;
}

void read_all(const std::string& input, Format f) {
    std::istringstream in(input);
    TriangulationReader r(in, f);
    for (int k = 0; k < 1000 && r.next(); ++k) {
    }
}

/// Seeds for the mesh readers: a grid and two local meshes, in `ext`.
std::vector<std::string> mesh_seeds(const std::string& dir, const std::string& ext, MeshEncoding encoding = MeshEncoding::automatic) {
    std::vector<std::string> seeds;
    int i = 0;
    for (const HexMesh& m : {fixtures::grid(2, 2, 1), local_mesh(fixtures::from(fixtures::triaugmented_prism())),
                             local_mesh(fixtures::from(fixtures::gyroelongated_bipyramid(5)))}) {
        const std::string p = dir + "/seed" + std::to_string(i++) + ext;
        {
            std::ofstream out(p);
            write_hex_mesh(m, p, out, MeshWriteOptions{"fuzz seed", encoding, nullptr});
        }
        seeds.push_back(slurp(p));
    }
    return seeds;
}

void run_all_targets(long runs) {
    const auto dir = fixtures::temp_dir();
    const auto tri = triangulation_seeds();
    long ok = 0;
    for (Format f : {Format::automatic, Format::planar_code, Format::ascii, Format::graph6, Format::faces})
        ok += fuzz(std::string("TriangulationReader ") + format_name(f), tri, runs, 1 + static_cast<int>(f),
                   [&](const std::string& s) { read_all(s, f); });
    CHECK(ok > runs / 20);
    // Hex meshes: read, then scanned (with the committed database, so that
    // node types need no search).
    CertificateDb db(std::string(HEXNODE_SOURCE_DIR) + "/results/certificates-n12.sqlite", DbAccess::read_only);
    for (const std::string ext : {".vtk", ".mesh", ".msh", ".ovm"}) {
        const std::string p = dir + "/mutant" + ext;
        CHECK(fuzz("mesh reader " + ext, mesh_seeds(dir, ext), runs / 2, 7, [&](const std::string& s) {
                  spit(p, s);
                  scan_hex_mesh(read_hex_mesh(p, false), p, &db);
              }) > 0);
    }
    // The binary encodings: legacy binary VTK, .vtu in each encoding.
    for (const auto& [ext, e] : {std::pair{".vtk", MeshEncoding::binary}, std::pair{".vtu", MeshEncoding::ascii}, std::pair{".vtu", MeshEncoding::binary},
                                 std::pair{".vtu", MeshEncoding::compressed}}) {
        const std::string p = dir + "/mutant" + ext;
        CHECK(fuzz(std::string("mesh reader ") + ext + " encoding " + std::to_string(static_cast<int>(e)), mesh_seeds(dir, ext, e), runs / 4, 13,
                   [&](const std::string& s) {
                       spit(p, s);
                       scan_hex_mesh(read_hex_mesh(p, false), p, &db);
                   }) > 0);
    }
    CHECK(fuzz("parse_signature", {"(0,0,12)", "(2,3,0)", "(0,2,8,1)", " ( 4 , 0 , 0 ) "}, runs, 11,
               [](const std::string& s) { parse_signature(s); }) > 0);
    CHECK(fuzz("parse_recipe", {"(0,3,6)=(0,4,4)+5(0,4,4)", "(0,0,12)=(0,4,4)+n(0,2,8)", "(4,0,0) = (2,3,0) +3 (2,3,0)"}, runs, 12,
               [](const std::string& s) { parse_recipe(s); }) > 0);
    // Certificate databases: bytes changed in place, then everything read.
    const std::string good = dir + "/good.sqlite", mutant = dir + "/mutant.sqlite";
    {
        CertificateDb w(good, DbAccess::create);
        CertifyOptions c;
        c.max_n = 7;
        certify_database(w, c, false, "fuzz seed");
    }
    fuzz("certificate database", {slurp(good)}, runs / 8, 13,
         [&](const std::string& s) {
             spit(mutant, s);
             fs::remove(mutant + "-journal");
             CertificateDb m(mutant, DbAccess::read_only);
             for (auto& row : m.all_types()) {
                 m.annotation(row.key);
                 recipe_tree(&m, CertificateDb::decode(row));
             }
             m.claims();
         },
         false);
    // Prove checkpoints and part reports.
    ProveOptions po;
    po.max_n = 8;
    po.chunks = 4;
    po.checkpoint = dir + "/p.ck";
    prove(po);
    const std::string ck = slurp(po.checkpoint);
    fuzz("prove checkpoint", {ck}, runs / 8, 14, [&](const std::string& s) {
        spit(po.checkpoint, s);
        prove(po);
    });
    ProveOptions half = po;
    half.checkpoint.clear();
    half.parts = 2;
    half.part = 0;
    const auto a = prove(half);
    half.part = 1;
    const auto b = prove(half);
    fuzz("prove --merge part", {a.dump(1), b.dump(1)}, runs / 4, 15, [&](const std::string& s) {
        nlohmann::json j;
        try {
            j = nlohmann::json::parse(s);
        } catch (const nlohmann::json::exception&) {
            return;  // the CLI names it "is not valid JSON" (tested in prover)
        }
        merge_prove_reports({j, s == a.dump(1) ? b : a});
    });
    fs::remove_all(dir);
}

/// The programs on a few mutants per input kind: exit code 0..3, a message
/// on exit 2, never "internal error".
void run_programs(long runs) {
    const auto dir = fixtures::temp_dir();
    struct Target {
        std::string what;
        std::vector<std::string> seeds;
        std::string command;     ///< FILE stands for the mutant's path, OUT for the output's
        std::string ext = "";    ///< the mutant's file name extension
        bool structural = true;
        long share = 1;          ///< runs / share mutants (the slow commands take fewer)
    };
    const std::string db = " --db " + std::string(HEXNODE_SOURCE_DIR) + "/results/certificates-n12.sqlite";
    std::vector<Target> targets = {
        {"info", triangulation_seeds(), bin + " info FILE"},
        {"scan vtk", mesh_seeds(dir, ".vtk"), bin + " scan FILE", ".vtk"},
        {"scan mesh", mesh_seeds(dir, ".mesh"), bin + " scan FILE", ".mesh"},
        {"scan msh", mesh_seeds(dir, ".msh"), bin + " scan FILE", ".msh"},
        {"convert msh", mesh_seeds(dir, ".msh"), bin + " convert FILE -o OUT.vtk", ".msh"},
        {"scan vtu", mesh_seeds(dir, ".vtu"), bin + " scan FILE --annotate OUT.vtu", ".vtu"},
        {"convert ovm", mesh_seeds(dir, ".ovm"), bin + " convert FILE -o OUT.vtk", ".ovm"},
        {"convert binary vtk", mesh_seeds(dir, ".vtk", MeshEncoding::binary), bin + " convert FILE -o OUT.vtu --encoding binary", ".vtk"},
        {"query", {"(0,0,12)", "(0,4,4)", "(2,0,6)"}, bin + " query \"$(cat FILE)\""},
        {"check-recipe", {"(0,3,6)=(0,4,4)+5(0,4,4)"}, bin + " check-recipe \"$(cat FILE)\""},
        {"verify", {slurp(std::string(HEXNODE_SOURCE_DIR) + "/results/certificates-n10.sqlite")}, verifier + " FILE", "", false},
    };
    // The mesh commands, on both formats, each writing the other.
    for (const std::string ext : {".vtk", ".mesh"}) {
        const std::string other = ext == ".vtk" ? ".mesh" : ".vtk";
        const auto seeds = mesh_seeds(dir, ext);
        targets.push_back({"quality " + ext, seeds, bin + " quality FILE", ext});
        targets.push_back({"refine " + ext, seeds, bin + " refine FILE -o OUT" + other, ext});
        targets.push_back({"optimize " + ext, seeds, bin + " optimize FILE --max-iterations 200 -o OUT" + other, ext, true, 2});
        targets.push_back({"decompose " + ext, seeds, bin + " decompose FILE --max-candidates 8" + db + " -o OUT" + other, ext, true, 3});
    }
    Mutator mutate(99);
    for (auto& t : targets)
        for (long i = 0; i < std::max(1L, runs / t.share); ++i) {
            const std::string input = mutate(t.seeds[i % t.seeds.size()], t.structural);
            const std::string file = dir + "/m" + t.ext;
            spit(file, input);
            std::string cmd = t.command, written;
            cmd.replace(cmd.find("FILE"), 4, file);
            if (const size_t at = cmd.find("OUT"); at != std::string::npos) {
                written = dir + "/out" + cmd.substr(at + 3, cmd.find(' ', at) - at - 3);
                cmd.replace(at, cmd.find(' ', at) == std::string::npos ? std::string::npos : cmd.find(' ', at) - at, written);
            }
            std::string out;
            const int rc = fixtures::run("cd " + dir + " && timeout 60 " + cmd + " 2>&1", out);
            INFO(t.what << " mutant " << i << ": exit " << rc << "\n" << out.substr(0, 600) << "\n  input: " << printable(input));
            CHECK(rc >= 0);
            CHECK(rc <= 3);
            CHECK(out.find("internal error") == std::string::npos);
            if (rc == 2) CHECK(out.find("error") != std::string::npos);
            // What a command writes reads back, every coordinate finite (the
            // readers refuse inf and nan); what it refused, it did not write.
            if (!written.empty()) {
                if (rc == 0) {
                    CHECK_NOTHROW(read_hex_mesh(written, false));
                } else if (rc == 2) {
                    CHECK(!fs::exists(written));
                }
                fs::remove(written);
            }
            fs::remove(file + "-journal");
        }
    fs::remove_all(dir);
}

/// A one-chunk theorem stream with each header field (chunk k, chunks K,
/// N, M, and the end record's type count) set to the extremes of its
/// width: the verifier refuses every changed value with a verdict (exit 1)
/// and never crashes, allocates without bound or reports an internal error.
void stream_header_extremes() {
    const auto dir = fixtures::temp_dir();
    ProveOptions o;
    o.max_n = 8;
    o.chunks = 1;
    o.threads = 1;
    o.certificates = dir + "/one.zst";
    prove(o);
    std::string raw;
    {
        const std::string z = slurp(o.certificates);
        raw.resize(ZSTD_getFrameContentSize(z.data(), z.size()));
        REQUIRE(!ZSTD_isError(ZSTD_decompress(raw.data(), raw.size(), z.data(), z.size())));
    }
    REQUIRE(raw.size() > 20);
    REQUIRE(raw[0] == 'H');
    REQUIRE(raw[raw.size() - 9] == 'E');
    struct Field {
        const char* name;
        size_t at, width;
    };
    const Field fields[] = {{"k", 1, 4}, {"K", 5, 4}, {"N", 9, 1}, {"M", 10, 1}, {"type count", raw.size() - 8, 8}};
    const std::string db = std::string(HEXNODE_SOURCE_DIR) + "/results/certificates-n12.sqlite";
    for (const Field& f : fields) {
        std::uint64_t original = 0;
        for (size_t i = 0; i < f.width; ++i) original |= std::uint64_t(static_cast<unsigned char>(raw[f.at + i])) << (8 * i);
        const std::uint64_t top = f.width == 8 ? ~0ULL : (1ULL << (8 * f.width)) - 1;
        for (const std::uint64_t v : {std::uint64_t(0), std::uint64_t(1), std::uint64_t(3), std::uint64_t(4), std::uint64_t(21),
                                      std::uint64_t(255), std::uint64_t(100001), std::uint64_t(0x7fffffff), std::uint64_t(0x80000000),
                                      std::uint64_t(0x7fffffffffffffffULL), top, top - 1, original + 1, original - 1}) {
            const std::uint64_t value = v & top;
            std::string r = raw;
            for (size_t i = 0; i < f.width; ++i) r[f.at + i] = static_cast<char>((value >> (8 * i)) & 0xff);
            std::string z(ZSTD_compressBound(r.size()), '\0');
            z.resize(ZSTD_compress(z.data(), z.size(), r.data(), r.size(), 3));
            spit(dir + "/t.zst", z);
            std::string out;
            const int rc = fixtures::run_verifier(verifier, "--theorem " + dir + "/t.zst --db " + db + " 2>&1", out);
            INFO("header field " << f.name << " = " << value << " (was " << original << "): exit " << rc << "\n" << out.substr(0, 600));
            CHECK(rc == (value == original ? 0 : 1));
            CHECK(out.rfind(value == original ? "VERIFIED" : "NOT VERIFIED", 0) == 0);
            CHECK(out.find("internal error") == std::string::npos);
        }
    }
    fs::remove_all(dir);
}

}  // namespace

TEST_CASE("fuzz: every reader refuses mutated input with a message, never an internal error", "[fuzz]") {
    run_all_targets(2000);
    run_programs(25);
    stream_header_extremes();
}

TEST_CASE("fuzz: the long run (25 times as many mutants)", "[.fuzz-long]") {
    run_all_targets(50000);
    run_programs(600);
}
