// The tamper suite: hexnode-verify must reject every mutation of a valid
// database with a message naming it, and accept the unmodified database.
#include <catch2/catch.hpp>
#include <sqlite3.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <numeric>
#include <random>

#include "../verify/reference.h"
#include "../verify/sphere.h"
#include "certificate_db.h"
#include "certification.h"
#include "fixtures.h"
#include "planar_code.h"
#include "split.h"

using namespace hexnode;

namespace {
const std::string verifier = HEXNODE_VERIFY;

struct Fixture {
    std::string dir, good;
    Fixture() {
        dir = fixtures::temp_dir();
        good = dir + "/good.sqlite";
        CertificateDb db(good, DbAccess::create);
        CertifyOptions o;
        o.max_n = 8;
        certify_database(db, o, false, "test");
    }
    ~Fixture() { std::filesystem::remove_all(dir); }

    std::string query1(const std::string& sql) {
        sqlite3* db = nullptr;
        sqlite3_open(good.c_str(), &db);
        sqlite3_stmt* s = nullptr;
        REQUIRE(sqlite3_prepare_v2(db, sql.c_str(), -1, &s, nullptr) == SQLITE_OK);
        std::string out;
        if (sqlite3_step(s) == SQLITE_ROW) out = reinterpret_cast<const char*>(sqlite3_column_text(s, 0));
        sqlite3_finalize(s);
        sqlite3_close(db);
        return out;
    }

    /// Copy the good database, run `sql` on the copy, verify it; returns the
    /// verifier's exit code and output.
    int tamper(const std::string& name, const std::string& sql, std::string& out) {
        std::string p = dir + "/" + name + ".sqlite";
        std::filesystem::copy_file(good, p, std::filesystem::copy_options::overwrite_existing);
        if (!sql.empty()) {
            sqlite3* db = nullptr;
            REQUIRE(sqlite3_open(p.c_str(), &db) == SQLITE_OK);
            char* err = nullptr;
            int rc = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &err);
            INFO((err ? err : ""));
            REQUIRE(rc == SQLITE_OK);
            sqlite3_close(db);
        }
        return fixtures::run_verifier(verifier, "'" + p + "'", out);
    }
};

std::string quote(const std::string& s) {
    std::string o = "'";
    for (char c : s) o += c == '\'' ? std::string("''") : std::string(1, c);
    return o + "'";
}
}  // namespace

TEST_CASE("verify: the unmodified database verifies", "[verify]") {
    Fixture f;
    std::string out;
    CHECK(f.tamper("same", "", out) == 0);
    CHECK(out == "VERIFIED: 23 types, 19 splits, n <= 8 complete; 23 annotations: quality bounds checked, optimality claims not "
                 "checked; 14 Proposition 1 outcomes of types split otherwise not checked\n");
    CHECK(f.tamper("noann", "DROP TABLE annotations", out) == 0);  // a first-order database has none to report
    CHECK(out == "VERIFIED: 23 types, 19 splits, n <= 8 complete; 14 Proposition 1 outcomes of types split otherwise not checked\n");
}

TEST_CASE("verify: tampered databases are rejected, naming the fault", "[verify]") {
    Fixture f;
    std::string out;
    // A certified type of n = 8 and its split; (0,4,4) splits into two curves.
    const std::string p = f.query1("SELECT key FROM types WHERE signature = '(0,4,4)'");
    const std::string cyc = f.query1("SELECT cycle FROM splits WHERE parent = " + quote(p));
    const std::string m1 = f.query1("SELECT map1 FROM splits WHERE parent = " + quote(p));
    REQUIRE(!p.empty());
    auto where = "WHERE parent = " + quote(p);
    auto ints = split_ints(cyc);
    REQUIRE(ints.size() == 4);

    SECTION("one cycle vertex changed") {
        // Replace a cycle vertex by one not on the cycle.
        int other = 0;
        while (std::find(ints.begin(), ints.end(), other) != ints.end()) ++other;
        auto c = ints;
        c[1] = other;
        CHECK(f.tamper("cycle", "UPDATE splits SET cycle = '" + join_ints(c) + "' " + where, out) == 1);
        CHECK(out.find("split of " + p + ":") != std::string::npos);
    }
    SECTION("a chirality outside 0 and 1") {
        // Issue 41: a chiral type's 1 made 2 was VERIFIED (only != 0 was read).
        const std::string c = f.query1("SELECT key FROM types WHERE chiral = 1 LIMIT 1");
        REQUIRE(!c.empty());
        CHECK(f.tamper("chiral", "UPDATE types SET chiral = 2 WHERE key = " + quote(c), out) == 1);
        CHECK(out.find("stored chiral = 2, not 0 or 1") != std::string::npos);
    }
    SECTION("part of the cycle reversed") {
        auto c = ints;
        std::swap(c[1], c[2]);
        CHECK(f.tamper("reverse", "UPDATE splits SET cycle = '" + join_ints(c) + "' " + where, out) == 1);
        CHECK(out.find("split of " + p + ": the cycle is not a simple cycle of the parent") != std::string::npos);
    }
    SECTION("a child key changed") {
        const std::string other = f.query1("SELECT key FROM types WHERE signature = '(2,3,0)'");
        CHECK(f.tamper("child", "UPDATE splits SET child1 = " + quote(other) + " " + where, out) == 1);
        CHECK(out.find("split of " + p + ": child 1 (" + other + ")") != std::string::npos);
    }
    SECTION("one entry of a vertex map changed") {
        auto m = split_ints(m1);
        m[0] = m[1];
        CHECK(f.tamper("map", "UPDATE splits SET map1 = '" + join_ints(m) + "' " + where, out) == 1);
        CHECK(out.find("split of " + p + ": child 1 (") != std::string::npos);
        CHECK(out.find("vertex map is not a permutation (entry 1)") != std::string::npos);
    }
    SECTION("the children's maps swapped") {
        // Use a split whose children differ in size: (2,2,2) = (2,3,0) +4 (0,5,2).
        const std::string q = f.query1("SELECT key FROM types WHERE signature = '(2,2,2)'");
        CHECK(f.tamper("swap", "UPDATE splits SET map1 = map2, map2 = map1 WHERE parent = " + quote(q), out) == 1);
        CHECK(out.find("split of " + q + ": child 1") != std::string::npos);
        CHECK(out.find("vertex map has") != std::string::npos);
    }
    SECTION("a type row a split needs deleted") {
        const std::string c1 = f.query1("SELECT child1 FROM splits " + where);
        CHECK(f.tamper("delete", "DELETE FROM types WHERE key = " + quote(c1), out) == 1);
        CHECK(out.find("split of " + p + ": child 1 " + c1 + " is missing from types") != std::string::npos);
        CHECK(out.find("type " + p + ": its decomposition does not reach only leaves") != std::string::npos);
    }
    SECTION("a type duplicated under a different key") {
        CHECK(f.tamper("dup",
                       "INSERT INTO types SELECT 'G~~~~~~', n, signature, max_valence, aut, chiral, class, planar_code, status, rule, "
                       "prop1, tree_size, depth FROM types WHERE key = " + quote(p),
                       out) == 1);
        CHECK(out.find("type G~~~~~~: the key is not the graph6 of the stored triangulation") != std::string::npos);
        CHECK(out.find("is isomorphic to another stored type") != std::string::npos);
        CHECK(out.find("claim n = 8: 14 types claimed, 15 stored") != std::string::npos);
    }
    SECTION("a split closing a cycle in the split graph") {
        // (1,3,3) = (0,5,2) +4 (2,2,2) in this database; let (2,2,2) split
        // back into (1,3,3).
        const std::string a = f.query1("SELECT key FROM types WHERE signature = '(1,3,3)'");
        const std::string b = f.query1("SELECT child2 FROM splits WHERE parent = " + quote(a));
        const std::string c = f.query1("SELECT child1 FROM splits WHERE parent = " + quote(a));
        const std::string bb = f.query1("SELECT status FROM types WHERE key = " + quote(b)) == "certified" ? b : c;
        CHECK(f.tamper("loop", "UPDATE splits SET child1 = " + quote(a) + " WHERE parent = " + quote(bb), out) == 1);
        CHECK(out.find("the split graph has a cycle: ") != std::string::npos);
    }
    SECTION("a stored key changed (types.key)") {
        // A leaf no split points to: the key is then checked on its own.
        const std::string leaf = f.query1("SELECT key FROM types WHERE status = 'leaf' AND n = 8");
        CHECK(f.tamper("key", "UPDATE types SET key = 'G~~~~~~' WHERE key = " + quote(leaf), out) == 1);
        CHECK(out.find("type G~~~~~~: the key is not the graph6 of the stored triangulation (" + leaf + ")") != std::string::npos);
    }
    SECTION("a split's second child replaced (splits.child2)") {
        const std::string a = f.query1("SELECT key FROM types WHERE signature = '(1,3,3)'");
        const std::string other = f.query1("SELECT key FROM types WHERE signature = '(0,6,0)'");
        CHECK(f.tamper("child2", "UPDATE splits SET child2 = " + quote(other) + " WHERE parent = " + quote(a), out) == 1);
        CHECK(out.find("split of " + a + ": ") != std::string::npos);
    }
    SECTION("a deleted completeness row weakens the verdict") {
        CHECK(f.tamper("nocomplete", "DELETE FROM complete WHERE n = 6", out) == 0);
        CHECK(out.find("VERIFIED: ") == 0);
        CHECK(out.find("n <= 5 complete") != std::string::npos);
    }
    SECTION("a completeness row outside the schema's domain is a fault, not a smaller claim (issue 40)") {
        for (const char* row : {"(3, 0, 2)", "(0, 0, 0)", "(2, 1, 0)", "(-5, 0, 0)", "(9, -1, 0)"}) {
            INFO(row);
            CHECK(f.tamper("domain", std::string("INSERT INTO complete VALUES") + row, out) == 1);
            CHECK(out.find("is outside the schema's domain (n >= 4, count >= 0, max_valence 0 or >= 3)") != std::string::npos);
        }
    }
    SECTION("a stored signature changed") {
        CHECK(f.tamper("sig", "UPDATE types SET signature = '(0,5,3)' WHERE key = " + quote(p), out) == 1);
        CHECK(out.find("type " + p + ": stored signature (0,5,3) but the triangulation has (0,4,4)") != std::string::npos);
    }
    SECTION("a stored class changed") {
        CHECK(f.tamper("class", "UPDATE types SET class = 'curve' WHERE key = " + quote(p), out) == 1);
        CHECK(out.find("type " + p + ": stored class curve but the triangulation is node") != std::string::npos);
    }
    SECTION("a wrong n-count claim") {
        CHECK(f.tamper("count", "UPDATE complete SET count = 13 WHERE n = 8", out) == 1);
        CHECK(out.find("claim n = 8: 13 types claimed, 14 stored") != std::string::npos);
        CHECK(out.find("but there are 14 (OEIS A000109)") != std::string::npos);
    }
    SECTION("an unparsable row") {
        CHECK(f.tamper("parse", "UPDATE splits SET map2 = '1,,2' " + where, out) == 1);
        CHECK(out.find("split of " + p + ": row cannot be parsed") != std::string::npos);
    }
    SECTION("a stored n changed") {
        CHECK(f.tamper("n", "UPDATE types SET n = 9 WHERE key = " + quote(p), out) == 1);
        CHECK(out.find("type " + p + ": stored n = 9 but the triangulation has 8 vertices") != std::string::npos);
    }
    SECTION("a stored max valence changed") {
        CHECK(f.tamper("maxval", "UPDATE types SET max_valence = 6 WHERE key = " + quote(p), out) == 1);
        CHECK(out.find("type " + p + ": stored max valence 6 but it is 5") != std::string::npos);
    }
    SECTION("a stored |Aut| changed") {
        CHECK(f.tamper("aut", "UPDATE types SET aut = aut + 1 WHERE key = " + quote(p), out) == 1);
        CHECK(out.find("type " + p + ": stored |Aut| = 9 but it is 8") != std::string::npos);
    }
    SECTION("a stored chirality flipped") {
        CHECK(f.tamper("chiral", "UPDATE types SET chiral = 1 - chiral WHERE key = " + quote(p), out) == 1);
        CHECK(out.find("type " + p + ": stored chiral = 1 but the map is not chiral") != std::string::npos);
    }
    SECTION("a type's stored tree size changed") {
        CHECK(f.tamper("tsize", "UPDATE types SET tree_size = 7 WHERE key = " + quote(p), out) == 1);
        CHECK(out.find("type " + p + ": stored tree size 7 but the tree has 1 splits") != std::string::npos);
    }
    SECTION("a split's stored tree size changed") {
        CHECK(f.tamper("ssize", "UPDATE splits SET tree_size = 7 " + where, out) == 1);
        CHECK(out.find("split of " + p + ": stored tree size 7 but the tree has 1 splits") != std::string::npos);
    }
    SECTION("a leaf's rule changed") {
        const std::string leaf = f.query1("SELECT key FROM types WHERE signature = '(0,5,2)'");
        CHECK(f.tamper("leafrule", "UPDATE types SET rule = 'prop1' WHERE key = " + quote(leaf), out) == 1);
        CHECK(out.find("type " + leaf + ": status leaf but rule \"prop1\"") != std::string::npos);
    }
    SECTION("an unknown rule") {
        CHECK(f.tamper("rule", "UPDATE types SET rule = 'magic' WHERE key = " + quote(p), out) == 1);
        CHECK(out.find("type " + p + ": certified with rule \"magic\" (not prop1, shrinking or fixpoint)") != std::string::npos);
    }
    SECTION("a split with a larger child claimed shrinking") {
        // (4,0,0) = (2,3,0) +4 (2,3,0): its children have five vertices.
        const std::string tet = f.query1("SELECT key FROM types WHERE signature = '(4,0,0)'");
        CHECK(f.tamper("shrink", "UPDATE types SET rule = 'shrinking' WHERE key = " + quote(tet), out) == 1);
        CHECK(out.find("split of " + tet + ": rule shrinking but a child has 5 vertices, not fewer than 4") != std::string::npos);
    }
    SECTION("a split claimed to be Proposition 1's") {
        const std::string t = f.query1("SELECT key FROM types WHERE max_valence >= 6 AND status = 'certified' ORDER BY key LIMIT 1");
        CHECK(f.tamper("p1rule", "UPDATE types SET rule = 'prop1', prop1 = 'found' WHERE key = " + quote(t), out) == 1);
        CHECK(out.find("split of " + t + ": ") != std::string::npos);
    }
    SECTION("Proposition 1's outcome on a type without a degree >= 6") {
        CHECK(f.tamper("p1", "UPDATE types SET prop1 = 'found' WHERE key = " + quote(p), out) == 1);
        CHECK(out.find("type " + p + ": prop1 found but the largest degree is 5") != std::string::npos);
        CHECK(f.tamper("p1word", "UPDATE types SET prop1 = 'perhaps' WHERE key = " + quote(p), out) == 1);
        CHECK(out.find("type " + p + ": unknown prop1 \"perhaps\"") != std::string::npos);
    }
    SECTION("a deleted type hidden under a vacuous valence bound") {
        // D >= n - 1 bounds nothing: the claim is checked against OEIS A000109.
        const std::string q = f.query1("SELECT key FROM types WHERE n = 8 AND key NOT IN (SELECT child1 FROM splits) AND key NOT IN "
                                       "(SELECT child2 FROM splits) ORDER BY key LIMIT 1");
        CHECK(f.tamper("vacuous", "DELETE FROM types WHERE key = " + quote(q) + "; DELETE FROM splits WHERE parent = " + quote(q) +
                                      "; DELETE FROM annotations WHERE key = " + quote(q) +
                                      "; UPDATE complete SET count = 13, max_valence = 100 WHERE n = 8",
                       out) == 1);
        CHECK(out.find("claim n = 8, valence <= 100: 13 types claimed, but there are 14 (OEIS A000109)") != std::string::npos);
    }
    SECTION("a real valence bound is checked against plantri's counts by maximum degree") {
        CHECK(f.tamper("bounded", "UPDATE complete SET max_valence = 5, count = (SELECT count(*) FROM types WHERE n = 8 AND "
                                  "max_valence <= 5) WHERE n = 8",
                       out) == 0);
        CHECK(out.find("n <= 8 complete (1 of the counts under a valence bound, checked against plantri's counts by maximum degree)") !=
              std::string::npos);
        // A deleted type and a claim lowered to match, under a real bound:
        // only the independent count can notice.
        const std::string q = f.query1("SELECT key FROM types WHERE n = 8 AND max_valence = 6 AND key NOT IN (SELECT child1 FROM splits) "
                                       "AND key NOT IN (SELECT child2 FROM splits) ORDER BY key LIMIT 1");
        REQUIRE_FALSE(q.empty());
        CHECK(f.tamper("bounded_deleted", "DELETE FROM types WHERE key = " + quote(q) + "; DELETE FROM splits WHERE parent = " + quote(q) +
                                              "; DELETE FROM annotations WHERE key = " + quote(q) +
                                              "; UPDATE complete SET count = 9, max_valence = 6 WHERE n = 8",
                       out) == 1);
        CHECK(out.find("claim n = 8, valence <= 6: 9 types claimed, but there are 10 (plantri's triangulations counted by maximum degree)") !=
              std::string::npos);
    }
    SECTION("an annotation's quality bound changed") {
        CHECK(f.tamper("annq", "UPDATE annotations SET quality_bound = 0.5 WHERE key = " + quote(p), out) == 1);
        CHECK(out.find("annotation of " + p + ": quality bound 0.500000 but the stored tree's leaves give") != std::string::npos);
    }
    SECTION("an annotation's optimum above the stored tree size") {
        CHECK(f.tamper("anno", "UPDATE annotations SET optimum = 5 WHERE key = " + quote(p), out) == 1);
        CHECK(out.find("annotation of " + p + ": optimum 5 outside 0..tree_size (1)") != std::string::npos);
    }
    SECTION("an annotation of a type that is not stored") {
        CHECK(f.tamper("annk", "INSERT INTO annotations VALUES('G~~~~~~', 1.0, 0)", out) == 1);
        CHECK(out.find("annotation of G~~~~~~: no such type") != std::string::npos);
    }
    SECTION("a type's stored depth changed") {
        CHECK(f.tamper("tdepth", "UPDATE types SET depth = 3 WHERE key = " + quote(p), out) == 1);
        CHECK(out.find("type " + p + ": stored depth 3 but the tree has depth 1") != std::string::npos);
    }
    SECTION("a split's stored depth changed") {
        CHECK(f.tamper("sdepth", "UPDATE splits SET depth = 3 " + where, out) == 1);
        CHECK(out.find("split of " + p + ": stored depth 3 but the tree has depth 1") != std::string::npos);
    }
    SECTION("an unknown status") {
        CHECK(f.tamper("status", "UPDATE types SET status = 'maybe' WHERE key = " + quote(p), out) == 1);
        CHECK(out.find("type " + p + ": unknown status \"maybe\"") != std::string::npos);
        CHECK(out.find("split of " + p + ": the parent's status is maybe") != std::string::npos);
    }
    SECTION("an open type") {
        CHECK(f.tamper("open", "UPDATE types SET status = 'open' WHERE key = " + quote(p), out) == 1);
        CHECK(out.find("type " + p + ": open: no decomposition is certified") != std::string::npos);
    }
    SECTION("a node stored as a leaf") {
        CHECK(f.tamper("leafnode", "UPDATE types SET status = 'leaf' WHERE key = " + quote(p), out) == 1);
        CHECK(out.find("type " + p + ": status leaf but class node") != std::string::npos);
        CHECK(out.find("type " + p + ": a leaf with tree size/depth != 0") != std::string::npos);
    }
    SECTION("a certified type without its split") {
        CHECK(f.tamper("nosplit", "DELETE FROM splits " + where, out) == 1);
        CHECK(out.find("type " + p + ": certified but has no split") != std::string::npos);
    }
    SECTION("a cycle length that is not k") {
        CHECK(f.tamper("k", "UPDATE splits SET k = 5 " + where, out) == 1);
        CHECK(out.find("split of " + p + ": the cycle has 4 vertices but k = 5") != std::string::npos);
    }
    SECTION("a split of a type that is not stored") {
        CHECK(f.tamper("orphan", "INSERT INTO splits SELECT 'G~~~~~~', cycle, k, child1, child2, map1, map2, tree_size, depth FROM splits " + where, out) == 1);
        CHECK(out.find("split of G~~~~~~: the parent type is missing") != std::string::npos);
    }
    SECTION("a stored triangulation that is not one") {
        CHECK(f.tamper("code", "UPDATE types SET planar_code = x'0402030400' WHERE key = " + quote(p), out) == 1);
        CHECK(out.find("type " + p + ": stored triangulation is invalid: ") != std::string::npos);
    }
    SECTION("stored planar codes that are not sphere triangulations, each named by its fault") {
        // Counter-clockwise rotations; the planar code lists them clockwise, 1-based.
        using R = std::vector<std::vector<int>>;
        auto code = [](const R& r) {
            static const char* hex = "0123456789abcdef";
            std::string bytes(1, static_cast<char>(r.size()));
            for (auto& l : r) {
                for (auto it = l.rbegin(); it != l.rend(); ++it) bytes += static_cast<char>(*it + 1);
                bytes += '\0';
            }
            std::string x = "x'";
            for (unsigned char c : bytes) x += hex[c >> 4], x += hex[c & 15];
            return x + "'";
        };
        const R tetrahedron{{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
        R torus(7), both = tetrahedron;  // Moebius' 7-vertex torus: faces (i, i+1, i+3) and (i, i+3, i+2)
        for (int i = 0; i < 7; ++i)
            for (int a : {1, 3, 2, 6, 4, 5}) torus[i].push_back((i + a) % 7);
        for (auto& l : torus) {  // a sphere and a torus: all faces triangles, and V - E + F = 2 + 0
            both.push_back(l);
            for (int& w : both.back()) w += 4;
        }
        const std::vector<std::pair<R, std::string>> bad{
            {{{1, 3}, {2, 0}, {3, 1}, {0, 2}}, "vertex 0 has degree 2 < 3"},
            {{{1, 2, 1, 3}, {0, 3, 0, 2}, {0, 1, 3}, {0, 2, 1}}, "vertex 0 has degree 4 >= n = 4: an edge is doubled"},
            {{{1, 2, 1, 3}, {0, 3, 0, 2}, {0, 1, 3}, {0, 2, 1}, {0, 1, 2}}, "double edge 0-1"},
            {{{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 1, 2}}, "the face left of 0->3 is not the triangle 0, 3, 1"},
            {{{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}, {0, 1, 2}}, "edge 4-0 is not listed at 0"},
            {{{1, 2, 3, 4}, {0, 4, 2}, {0, 1, 3}, {0, 2, 4}, {0, 3, 1}}, "the face left of 1->4 is not the triangle 1, 4, 2"},  // a square pyramid
            {torus, "Euler characteristic 0"},
            {both, "not connected"},
        };
        for (auto& [r, why] : bad) {
            INFO(why);
            CHECK(f.tamper("code", "UPDATE types SET planar_code = " + code(r) + " WHERE key = " + quote(p), out) == 1);
            CHECK(out.find("type " + p + ": stored triangulation is invalid: " + why) != std::string::npos);
        }
    }
    SECTION("a type row with a column of the wrong type") {
        CHECK(f.tamper("typecol", "UPDATE types SET n = 'eight' WHERE key = " + quote(p), out) == 1);
        CHECK(out.find("type " + p + ": row cannot be parsed (a column has the wrong type)") != std::string::npos);
    }
    SECTION("a type stored twice") {
        CHECK(f.tamper("twice",
                       "CREATE TABLE t2 AS SELECT * FROM types; DROP TABLE types; ALTER TABLE t2 RENAME TO types; "
                       "INSERT INTO types SELECT * FROM types WHERE key = " + quote(p),
                       out) == 1);
        CHECK(out.find("type " + p + ": stored twice") != std::string::npos);
    }
    SECTION("a type deleted and the claim lowered to match") {
        // A type with n = 8 that no split uses; its claim lowered by one: the
        // counts agree, and only OEIS A000109 tells.
        const std::string q = f.query1("SELECT key FROM types WHERE n = 8 AND key NOT IN (SELECT child1 FROM splits) AND key NOT IN "
                                       "(SELECT child2 FROM splits) ORDER BY key LIMIT 1");
        REQUIRE(!q.empty());
        CHECK(f.tamper("lowered", "DELETE FROM types WHERE key = " + quote(q) + "; DELETE FROM splits WHERE parent = " + quote(q) +
                                      "; DELETE FROM annotations WHERE key = " + quote(q) + "; UPDATE complete SET count = 13 WHERE n = 8",
                       out) == 1);
        CHECK(out == "NOT VERIFIED: 1 failure\n  claim n = 8: 13 types claimed, but there are 14 (OEIS A000109)\n");
    }
    SECTION("an unparsable claim") {
        CHECK(f.tamper("claimcol", "UPDATE complete SET count = 'many' WHERE n = 8", out) == 1);
        CHECK(out.find("complete: row cannot be parsed") != std::string::npos);
    }
    SECTION("another schema version") {
        CHECK(f.tamper("version", "UPDATE meta SET value = '2' WHERE key = 'schema_version'", out) == 1);
        CHECK(out == "NOT VERIFIED: 1 failure\n  schema_version is \"2\", expected 1\n");
    }
    SECTION("no meta table") {
        CHECK(f.tamper("nometa", "DROP TABLE meta", out) == 1);
        CHECK(out.find("no meta table: ") != std::string::npos);
    }
    SECTION("an empty database") {
        CHECK(f.tamper("empty", "DELETE FROM splits; DELETE FROM types; DELETE FROM complete; DELETE FROM annotations", out) == 1);
        CHECK(out == "NOT VERIFIED: 1 failure\n  the database holds no types\n");
    }
    SECTION("the file truncated") {
        std::string t = f.dir + "/trunc.sqlite";
        std::filesystem::copy_file(f.good, t);
        std::filesystem::resize_file(t, std::filesystem::file_size(t) / 2);
        CHECK(fixtures::run_verifier(verifier, t, out) == 1);
        CHECK(out.rfind("NOT VERIFIED", 0) == 0);
        CHECK(out.find("damaged") != std::string::npos);
    }
}

TEST_CASE("verify: the committed certificate databases verify", "[verify]") {
    const std::pair<const char*, const char*> dbs[] = {
        {"certificates-n12.sqlite",
         "VERIFIED: 9150 types, 9142 splits, n <= 12 complete; 9150 annotations: quality bounds checked, optimality claims "
         "not checked; 9134 Proposition 1 outcomes of types split otherwise not checked\n"},
        {"certificates-n10.sqlite",
         "VERIFIED: 306 types, 300 splits, n <= 10 complete; 306 annotations: quality bounds checked, optimality claims "
         "not checked; 293 Proposition 1 outcomes of types split otherwise not checked\n"},
    };
    for (auto [file, verdict] : dbs) {
        const std::string db = std::string(HEXNODE_SOURCE_DIR) + "/results/" + file;
        INFO(db);
        REQUIRE(std::filesystem::exists(db));
        std::string out;
        CHECK(fixtures::run_verifier(verifier, db, out) == 0);
        CHECK(out == verdict);
    }
}

TEST_CASE("verify: the per-row checks give the same verdict and failures, in row order, on any number of threads", "[verify]") {
    // 9150 types: enough rows for several workers per batch. Two faults on
    // many rows (|Aut| of every n = 11 type, the tree size of every n = 12
    // split) give thousands of failures, which must come out identically.
    const std::string dir = fixtures::temp_dir(), db = dir + "/n12.sqlite";
    std::filesystem::copy_file(std::string(HEXNODE_SOURCE_DIR) + "/results/certificates-n12.sqlite", db);
    sqlite3* h = nullptr;
    REQUIRE(sqlite3_open(db.c_str(), &h) == SQLITE_OK);
    REQUIRE(sqlite3_exec(h,
                         "UPDATE types SET aut = aut + 1 WHERE n = 11; "
                         "UPDATE splits SET tree_size = tree_size + 1 WHERE parent IN (SELECT key FROM types WHERE n = 12)",
                         nullptr, nullptr, nullptr) == SQLITE_OK);
    sqlite3_close(h);
    std::string one, three;
    CHECK(fixtures::run(verifier + " --threads 1 --max-failures 100000 " + db, one) == 1);
    CHECK(fixtures::run(verifier + " --threads 3 --max-failures 100000 " + db, three) == 1);
    CHECK(one.rfind("NOT VERIFIED: 8843 failures\n", 0) == 0);
    CHECK(one == three);
    std::string plain;  // the reference checker (one thread, the plain checks): the same failures
    CHECK(fixtures::run_verifier(verifier, "--max-failures 100000 " + db, plain) == 1);
    CHECK(plain == one);
    std::filesystem::remove_all(dir);
}

// The verifier's sphere code (verify/sphere.cpp, compiled into this test
// binary as well) against the library, on maps larger than the databases
// hold: its vertex sets use one 64-bit word up to n = 64 and four beyond.
TEST_CASE("verify: the verifier's sphere checks, sides and codes agree with the library beyond 64 vertices", "[verify][property]") {
    std::mt19937 rng(17);
    auto decoded = [](const Triangulation& t) {
        std::string code;
        append_planar_code(t, code);
        verify::Rotation r;
        REQUIRE(verify::decode_planar_code(code, r) == "");
        return r;
    };
    for (int n : {10, 40, 63, 64, 65, 100, 200, 250}) {
        INFO("n = " << n);
        const Triangulation t = fixtures::random_triangulation(n, 3 * n, rng);
        const verify::Rotation r = decoded(t);
        REQUIRE(r.size() == static_cast<size_t>(n));
        CHECK(verify::check_sphere(r) == "");
        for (int j = 0; j < 10; ++j) {
            const auto c = fixtures::random_cycle(t, rng);
            const auto s = split(t, c);
            const int k = static_cast<int>(c.size());
            int left = -1, right = -1;
            CHECK(verify::split_sides(r, c, left, right) == "");
            CHECK(left + k + 1 == s.t1.n());  // child 1 lies left of the directed cycle in both
            CHECK(right + k + 1 == s.t2.n());
        }
        // The canonical code is the same for a relabelled copy and for the
        // mirror image (every list reversed).
        std::vector<uint8_t> code, other;
        verify::canonical_code(r, code);
        CHECK(code.size() == static_cast<size_t>(n + r.darts()));
        std::vector<int> perm(n);
        std::iota(perm.begin(), perm.end(), 0);
        std::shuffle(perm.begin(), perm.end(), rng);
        verify::Rotation relabelled, mirror;
        REQUIRE(verify::relabel(r, perm, relabelled) == "");
        CHECK(verify::check_sphere(relabelled) == "");
        verify::canonical_code(relabelled, other);
        CHECK(other == code);
        for (int v = 0; v < n; ++v) {
            mirror.add_vertex();
            for (int i = static_cast<int>(r[v].size()); i-- > 0;) mirror.push_back(r[v][i]);
        }
        CHECK(verify::check_sphere(mirror) == "");
        verify::canonical_code(mirror, other);
        CHECK(other == code);
        // A repeated cycle vertex above 64 is named.
        const std::vector<int> bad{n - 1, r[n - 1][0], r[n - 1][1], n - 1};
        int left = 0, right = 0;
        CHECK(verify::split_sides(r, bad, left, right) == "cycle vertex " + std::to_string(n - 1) + " repeated");
    }
    // Two disjoint spheres of 40 vertices each: every face a triangle, but
    // the second lies beyond the first word of the vertex sets.
    const verify::Rotation a = decoded(fixtures::random_triangulation(40, 120, rng));
    verify::Rotation both;
    for (int copy = 0; copy < 2; ++copy)
        for (size_t v = 0; v < a.size(); ++v) {
            both.add_vertex();
            for (int w : a[v]) both.push_back(w + 40 * copy);
        }
    CHECK(verify::check_sphere(both) == "not connected");
    // A list naming a vertex twice, at vertex 70 of 100.
    const verify::Rotation big = decoded(fixtures::random_triangulation(100, 300, rng));
    verify::Rotation twice;
    for (int v = 0; v < 100; ++v) {
        twice.add_vertex();
        for (int w : big[v]) twice.push_back(w);
        if (v == 70) twice.push_back(big[v][0]);
    }
    CHECK(verify::check_sphere(twice).find("double edge 70-" + std::to_string(big[70][0])) != std::string::npos);
}

// hexnode-verify --reference runs verify/reference.h's plain checks instead
// of sphere.cpp's fast ones; here both, in this process, on random maps of
// up to 250 vertices (beyond the fast path's first word) and on their
// relabellings, mirror images and damaged copies, must give the same answers.
TEST_CASE("verify: the plain checks of --reference give the fast checks' answers", "[verify][property]") {
    std::mt19937 rng(41);
    auto lists = [](const verify::Rotation& r) {
        std::vector<std::vector<int>> out;
        for (size_t v = 0; v < r.size(); ++v) out.emplace_back(r[v].begin(), r[v].end());
        return out;
    };
    long compared = 0;
    for (int n : {6, 10, 40, 63, 64, 65, 100, 250}) {
        INFO("n = " << n);
        const Triangulation t = fixtures::random_triangulation(n, 3 * n, rng);
        std::string code;
        append_planar_code(t, code);
        verify::Rotation r, p;
        REQUIRE(verify::decode_planar_code(code, r) == "");
        REQUIRE(verify::plain::decode_planar_code(code, p) == "");
        CHECK(lists(p) == lists(r));
        // Damaged planar codes: the same message from both decoders.
        for (int j = 0; j < 200; ++j, ++compared) {
            std::string m = code;
            m[rng() % m.size()] = static_cast<char>(rng() % (n + 3));
            if (rng() % 3 == 0) m.erase(rng() % m.size(), 1);
            verify::Rotation a, b;
            std::string ea = verify::decode_planar_code(m, a), eb = verify::plain::decode_planar_code(m, b);
            CHECK(ea == eb);
            if (ea.empty()) {
                ea = verify::check_sphere(a), eb = verify::plain::check_sphere(b);
                CHECK(ea.empty() == eb.empty());
                // A list naming a vertex twice can be caught at another dart
                // (the fast tables keep its later entry, a scan finds the first).
                if (a.lists_simple()) CHECK(ea == eb);
            }
        }
        verify::Rotation mirror, shuffled;
        for (int v = 0; v < n; ++v) {
            mirror.add_vertex();
            for (int i = static_cast<int>(r[v].size()); i-- > 0;) mirror.push_back(r[v][i]);
        }
        std::vector<int> perm(n);
        std::iota(perm.begin(), perm.end(), 0);
        std::shuffle(perm.begin(), perm.end(), rng);
        REQUIRE(verify::relabel(r, perm, shuffled) == "");
        for (const verify::Rotation* x : {&r, &mirror, &shuffled}) {
            CHECK(verify::plain::check_sphere(*x) == "");
            std::vector<uint8_t> fast_code, plain_code, fast_sym, plain_sym;
            verify::canonical_code(*x, fast_code);
            verify::plain::canonical_code(*x, plain_code);
            CHECK(plain_code == fast_code);
            long fast_aut = 0, plain_aut = 0;
            bool fast_chiral = false, plain_chiral = true;
            verify::symmetry(*x, fast_aut, fast_chiral, &fast_sym);
            verify::plain::symmetry(*x, plain_aut, plain_chiral, &plain_sym);
            CHECK(plain_aut == fast_aut);
            CHECK(plain_chiral == fast_chiral);
            CHECK(plain_sym == fast_code);
            CHECK(fast_sym == fast_code);
            // Its canonical labelling (the code's lists) passes both
            // least-root checks.
            verify::Rotation canon;
            for (size_t i = 0; i < fast_code.size(); ++i) {
                if (i == 0 || fast_code[i - 1] == 0) canon.add_vertex();
                if (fast_code[i] != 0) canon.push_back(fast_code[i] - 1);
            }
            CHECK(verify::check_least_root(canon) == "");
            CHECK(verify::plain::check_least_root(canon) == "");
        }
        for (int j = 0; j < 20; ++j, ++compared) {
            std::vector<int> c = fixtures::random_cycle(t, rng);
            if (j % 4 == 1) c[rng() % c.size()] = static_cast<int>(rng() % n);       // maybe no longer a cycle
            if (j % 4 == 2) c.push_back(c[rng() % c.size()]);                          // a vertex repeated
            int fl = -1, fr = -1, pl = -2, pr = -2;
            const std::string fe = verify::split_sides(r, c, fl, fr), pe = verify::plain::split_sides(r, c, pl, pr);
            CHECK(pe == fe);
            if (fe.empty()) CHECK((pl == fl && pr == fr));
            // The children, built from either side assignment.
            verify::Rotation fa, fb, pa, pb;
            const std::string fs = verify::split(r, c, fa, fb);
            verify::use_reference(true);
            const std::string ps = verify::split(r, c, pa, pb);
            verify::use_reference(false);
            CHECK(ps == fs);
            if (fs.empty()) CHECK((lists(pa) == lists(fa) && lists(pb) == lists(fb)));
        }
    }
    CHECK(compared == 8 * 220);
}
