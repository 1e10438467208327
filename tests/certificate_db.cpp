// The certificate database as a reader meets it: opened read-only, never
// written, and every fault named as the database's (issue 20, item 5).
#include <catch2/catch.hpp>

#include <sqlite3.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "certificate_db.h"
#include "error.h"
#include "fixtures.h"
#include "recipe_tree.h"

using namespace hexnode;

namespace {
const std::string bin = HEXNODE_BINARY, verifier = HEXNODE_VERIFY;
const std::string kN10 = std::string(HEXNODE_SOURCE_DIR) + "/results/certificates-n10.sqlite";

std::string bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

/// A copy of the committed n <= 10 database with `sql` applied.
std::string damaged_copy(const std::string& dir, const std::string& name, const std::string& sql) {
    const std::string p = dir + "/" + name;
    std::filesystem::copy_file(kN10, p);
    sqlite3* db = nullptr;
    REQUIRE(sqlite3_open(p.c_str(), &db) == SQLITE_OK);
    REQUIRE(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr) == SQLITE_OK);
    sqlite3_close(db);
    return p;
}

long scalar(const std::string& path, const char* sql) {
    sqlite3* db = nullptr;
    sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr);
    sqlite3_stmt* s = nullptr;
    long v = -1;
    if (sqlite3_prepare_v2(db, sql, -1, &s, nullptr) == SQLITE_OK && sqlite3_step(s) == SQLITE_ROW) v = sqlite3_column_int64(s, 0);
    sqlite3_finalize(s);
    sqlite3_close(db);
    return v;
}
}  // namespace

TEST_CASE("certificate_db: a reader never writes, a missing table is named", "[certificate_db]") {
    const auto dir = fixtures::temp_dir();
    const auto p = damaged_copy(dir, "a.sqlite", "DROP TABLE splits");
    const auto before = bytes(p);
    CHECK_THROWS_WITH(CertificateDb(p, DbAccess::read_only),
                      "database " + p + ": the schema is incomplete: no splits table (a certificate database has meta, types, splits and "
                                        "complete); regenerate it with hexnode certify");
    CHECK_THROWS_AS(CertificateDb(p, DbAccess::read_write), InputError);
    std::string out;
    CHECK(fixtures::run(bin + " query '(0,4,4)' --db " + p + " 2>&1", out) == 2);
    CHECK(out.find("the schema is incomplete: no splits table") != std::string::npos);
    CHECK(bytes(p) == before);  // the table was once re-created here
    // A writer (certify) completes an older schema; that is what create is for.
    CHECK_NOTHROW(CertificateDb(p, DbAccess::create));
    CHECK(scalar(p, "SELECT count(*) FROM sqlite_master WHERE name = 'splits'") == 1);
    std::filesystem::remove_all(dir);
}

TEST_CASE("certificate_db: a node stored as a leaf, and a cycle in the split graph, are the database's faults", "[certificate_db]") {
    const auto dir = fixtures::temp_dir();
    std::string out;
    REQUIRE(fixtures::run(bin + " local-mesh '(0,4,4)' -o " + dir + "/n.vtk", out) == 0);
    // status = leaf on a node type: query and scan once died with an
    // out-of-range index (exit 4).
    const auto leaf = damaged_copy(dir, "leaf.sqlite", "UPDATE types SET status = 'leaf' WHERE signature = '(0,4,4)'");
    {
        CertificateDb db(leaf, DbAccess::read_only);
        CHECK_THROWS_WITH(db.types_with_signature("(0,4,4)"),
                          "database " + leaf + ": type G`zTzw (0,4,4) has status leaf but class node: only curves and the octahedron are leaves");
    }
    for (const std::string& cmd : {" query '(0,4,4)' --db " + leaf, " scan " + dir + "/n.vtk --db " + leaf}) {
        CHECK(fixtures::run(bin + cmd + " 2>&1", out) == 2);
        CHECK(out.find("has status leaf but class node") != std::string::npos);
    }
    // Stored integers are range-checked before they are narrowed: 2^32 + 5 is not 5.
    const auto wide = damaged_copy(dir, "wide.sqlite", "UPDATE types SET n = 4294967301 WHERE signature = '(0,4,4)'");
    CHECK(fixtures::run(bin + " query '(0,4,4)' --db " + wide + " 2>&1", out) == 2);
    CHECK(out == "hexnode: error: database " + wide + ": type G`zTzw: n 4294967301 outside 4..100000\n");
    const auto k = damaged_copy(dir, "k.sqlite", "UPDATE splits SET k = -9223372036854775808 WHERE parent = 'G`zTzw'");
    CHECK(fixtures::run(bin + " query '(0,4,4)' --db " + k + " 2>&1", out) == 2);
    CHECK(out.find("split of G`zTzw: k -9223372036854775808 outside 3..100000") != std::string::npos);
    // (0,4,4)'s split made to point back at (0,3,6), whose split points at
    // (0,4,4): scan once called the node non-manifold.
    const auto cyc = damaged_copy(dir, "cycle.sqlite",
                                  "UPDATE splits SET child1 = (SELECT key FROM types WHERE signature = '(0,3,6)') WHERE parent = 'G`zTzw'");
    {
        CertificateDb db(cyc, DbAccess::read_only);
        CHECK_THROWS_WITH(recipe_tree(&db, CertificateDb::decode(db.types_with_signature("(0,3,6)").at(0))),
                          Catch::Contains("the split graph has a cycle: HEutZhj -> G`zTzw -> HEutZhj"));
    }
    CHECK(fixtures::run(bin + " scan " + dir + "/n.vtk --db " + cyc + " 2>&1", out) == 2);
    CHECK(out.find("the split graph has a cycle: G`zTzw -> HEutZhj -> G`zTzw") != std::string::npos);
    CHECK(out.find("non-manifold") == std::string::npos);
    std::filesystem::remove_all(dir);
}

TEST_CASE("certificate_db: a hot journal from a killed writer is rolled back, not called damage", "[certificate_db]") {
    const auto dir = fixtures::temp_dir();
    const std::string p = dir + "/hot.sqlite";
    std::filesystem::copy_file(kN10, p);
    const long sizes = scalar(p, "SELECT sum(tree_size) FROM types");
    // A writer that dies inside a transaction after its pages spilled into
    // the file: the journal it leaves is hot.
    const pid_t child = fork();
    REQUIRE(child >= 0);
    if (child == 0) {
        sqlite3* db = nullptr;
        sqlite3_open(p.c_str(), &db);
        sqlite3_exec(db, "PRAGMA cache_size = 1; BEGIN; UPDATE types SET tree_size = tree_size + 1; UPDATE splits SET depth = depth + 1",
                     nullptr, nullptr, nullptr);
        _exit(0);  // no commit, no close
    }
    int status = 0;
    waitpid(child, &status, 0);
    REQUIRE(std::filesystem::exists(p + "-journal"));
    REQUIRE(std::filesystem::file_size(p + "-journal") > 0);
    std::string out;
    // The independent checker does not write: it names the journal and the way out.
    CHECK(fixtures::run(verifier + " " + p + " 2>&1", out) != 0);
    CHECK(out.find("it has a hot journal, " + p + "-journal, left by a writer interrupted mid-transaction; the file is not damaged") !=
          std::string::npos);
    CHECK(out.find("damaged:") == std::string::npos);
    // A hexnode reader rolls it back (it can write the folder) and says so.
    CHECK(fixtures::run(bin + " query '(0,4,4)' --db " + p + " 2>&1", out) == 0);
    CHECK(out.find("hexnode: warning: database " + p + ": rolled back the hot journal " + p + "-journal") != std::string::npos);
    CHECK(!std::filesystem::exists(p + "-journal"));
    CHECK(scalar(p, "SELECT sum(tree_size) FROM types") == sizes);
    CHECK(fixtures::run(verifier + " " + p + " 2>&1", out) == 0);
    CHECK(out.rfind("VERIFIED: 306 types", 0) == 0);
    std::filesystem::remove_all(dir);
}

TEST_CASE("certificate_db: a path that is no database file, a file cut short, and a lock held elsewhere are named as such", "[certificate_db]") {
    const auto dir = fixtures::temp_dir();
    std::string out;
    // Neither reader blocks on a FIFO (query once waited for ever), nor dies
    // on a symbolic-link loop (query once exited 4, an internal error).
    const std::string fifo = dir + "/fifo", folder = dir + "/folder", loop = dir + "/loop";
    REQUIRE(mkfifo(fifo.c_str(), 0600) == 0);
    std::filesystem::create_directory(folder);
    std::filesystem::create_symlink(loop, loop);
    const std::pair<std::string, std::string> cases[] = {
        {fifo, ": is a FIFO (a named pipe), not a database file"},
        {folder, ": is a folder, not a database file"},
        {loop, ": cannot be examined: Too many levels of symbolic links"},
        {dir + "/missing.sqlite", " does not exist: pass --db PATH or set HEXNODE_DB (looked for results/certificates-n12.sqlite in the working folder and at "}};
    for (const auto& [path, why] : cases) {
        CHECK(fixtures::run("timeout 20 " + bin + " query '(0,4,4)' --db " + path + " 2>&1", out) == 2);
        CHECK(out.rfind("hexnode: error: database " + path + why, 0) == 0);
        CHECK(std::count(out.begin(), out.end(), '\n') == 1);
        CHECK(fixtures::run("timeout 20 " + verifier + " " + path + " 2>&1", out) == 1);
        CHECK(out.rfind("NOT VERIFIED: 1 failure\n  cannot open " + path + ": ", 0) == 0);
    }
    // A file cut short: SQLite's words, after the path the user gave.
    const std::string cut = dir + "/cut.sqlite";
    {
        const auto whole = bytes(kN10);
        std::ofstream(cut, std::ios::binary) << whole.substr(0, 50000);
    }
    CHECK(fixtures::run(bin + " query '(0,4,4)' --db " + cut + " 2>&1", out) == 2);
    CHECK(out == "hexnode: error: database " + cut + ": database disk image is malformed\n");
    CHECK(fixtures::run(verifier + " " + cut + " 2>&1", out) == 1);
    CHECK(out.find("database file " + cut + " is damaged: ") != std::string::npos);
    // A writer inside a transaction: waited for once (5 s), then named as a
    // lock, not as damage ("database is locked" once read as the file's fault).
    const std::string held = dir + "/held.sqlite";
    std::filesystem::copy_file(kN10, held);
    sqlite3* writer = nullptr;
    REQUIRE(sqlite3_open(held.c_str(), &writer) == SQLITE_OK);
    REQUIRE(sqlite3_exec(writer, "BEGIN EXCLUSIVE; UPDATE types SET tree_size = tree_size", nullptr, nullptr, nullptr) == SQLITE_OK);
    CHECK(fixtures::run(bin + " query '(0,4,4)' --db " + held + " 2>&1", out) == 2);
    CHECK(out == "hexnode: error: database " + held + ": locked by another process (waited 5 s for it; try again when that process has finished)\n");
    CHECK(fixtures::run(verifier + " " + held + " 2>&1", out) == 1);
    CHECK(out.find("cannot read " + held + ": it is locked by another process (waited 5 s; the file is not known to be damaged)") !=
          std::string::npos);
    CHECK(out.find("damaged:") == std::string::npos);
    sqlite3_exec(writer, "ROLLBACK", nullptr, nullptr, nullptr);
    sqlite3_close(writer);
    CHECK(fixtures::run(verifier + " " + held + " 2>&1", out) == 0);
    std::filesystem::remove_all(dir);
}
