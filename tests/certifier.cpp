#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <unistd.h>

#include "canonical.h"
#include "certificate_db.h"
#include "certification.h"
#include "certifier.h"
#include "error.h"
#include "fixtures.h"
#include "generator.h"
#include "minimal_tree.h"
#include "planar_code.h"
#include "tree_order.h"
#include "signature.h"
#include "split.h"

using namespace hexnode;

namespace {
/// Every stored split reproduces its stored children (the verifier's check 2,
/// done here with the library's own split()).
void check_splits(CertificateDb& db) {
    for (auto& row : db.all_types()) {
        if (row.status == TypeStatus::leaf) continue;
        REQUIRE(row.status == TypeStatus::certified);
        auto s = db.split_of(row.key);
        REQUIRE(s);
        auto parent = CertificateDb::decode(row);
        auto r = split(parent, s->cycle);
        for (auto [child, map, key] : {std::tuple{r.t1, s->map1, s->child1}, std::tuple{r.t2, s->map2, s->child2}}) {
            auto stored = db.type(key);
            REQUIRE(stored);
            auto st = CertificateDb::decode(*stored).normalised();
            auto mine = child.relabelled(map);
            CHECK((mine == st || mine.mirrored() == st));
        }
        auto c1 = db.type(s->child1), c2 = db.type(s->child2);
        CHECK(row.tree_size == 1 + c1->tree_size + c2->tree_size);
        CHECK(row.depth == 1 + std::max(c1->depth, c2->depth));
    }
}

std::map<std::string, long> tree_sizes(CertificateDb& db) {
    std::map<std::string, long> m;
    for (auto& r : db.all_types())
        if (r.n <= 12 && (r.signature == "(4,0,0)" || r.signature == "(2,2,2)" || r.signature == "(0,4,4)" ||
                          r.signature == "(1,3,3)" || r.signature == "(0,3,6)" || r.signature == "(0,2,8)" ||
                          r.signature == "(2,0,6)" || r.signature == "(0,0,12)"))
            m[r.signature] = r.tree_size;
    return m;
}
}  // namespace

TEST_CASE("certifier: every type with n <= 10 decomposes", "[certifier]") {
    auto dir = fixtures::temp_dir();
    CertificateDb db(dir + "/c.sqlite", DbAccess::create);
    CertifyOptions o;
    o.max_n = 10;
    o.order = TreeOrder::first;  // pass 1 and the fixpoint: the theorem's method
    auto rep = certify_database(db, o, false, "test");
    const std::vector<long> totals{1, 1, 2, 5, 14, 50, 233};
    REQUIRE(rep.rows.size() == 7);
    for (size_t i = 0; i < 7; ++i) {
        INFO("n = " << rep.rows[i].n);
        CHECK(rep.rows[i].total == totals[i]);
        CHECK(rep.rows[i].open == 0);
        CHECK(rep.rows[i].leaf + rep.rows[i].prop1 + rep.rows[i].shrinking + rep.rows[i].fixpoint == totals[i]);
    }
    CHECK(rep.open == 0);
    // Exceptions: types no shrinking split settles.
    std::vector<std::string> exc;
    for (auto& e : rep.exceptions) exc.push_back(e.signature);
    std::sort(exc.begin(), exc.end());
    CHECK(exc == std::vector<std::string>{"(1,3,3)", "(2,2,2)", "(3,0,3,1)", "(4,0,0)"});
    CHECK(db.count_types() == 306);
    CHECK(db.count_splits() == 306 - 6);  // all but the leaves: octahedron, bipyramids n = 5, 7..10
    // The paper's nodes with n <= 10 have certificates.
    for (std::string s : {"(4,0,0)", "(2,2,2)", "(0,4,4)", "(1,3,3)", "(0,3,6)", "(0,2,8)", "(2,0,6)"}) {
        auto rows = db.types_with_signature(s);
        REQUIRE(rows.size() == 1);
        CHECK(rows[0].status == TypeStatus::certified);
        CHECK(db.split_of(rows[0].key));
    }
    check_splits(db);
    auto claims = db.claims();
    REQUIRE(claims.size() == 7);
    CHECK(claims.back().n == 10);
    CHECK(claims.back().count == 233);
    CHECK(claims.back().max_valence == 0);
    std::filesystem::remove_all(dir);
}

TEST_CASE("certifier: minimal split counts of the paper's small nodes", "[certifier]") {
    auto dir = fixtures::temp_dir();
    CertificateDb db(dir + "/m.sqlite", DbAccess::create);
    CertifyOptions o;
    o.max_n = 8;
    o.order = TreeOrder::splits;
    auto rep = certify_database(db, o, false, "test");
    CHECK(rep.open == 0);
    auto m = tree_sizes(db);
    CHECK(m["(4,0,0)"] == 1);
    CHECK(m["(2,2,2)"] == 1);
    CHECK(m["(0,4,4)"] == 1);
    CHECK(m["(1,3,3)"] == 2);
    CHECK(m["(2,0,6)"] == 4);  // the paper needs 7 inflations
    check_splits(db);
    std::filesystem::remove_all(dir);
}

TEST_CASE("certifier: resume continues an interrupted class", "[certifier]") {
    auto dir = fixtures::temp_dir();
    {
        CertificateDb db(dir + "/r.sqlite", DbAccess::create);
        CertifyOptions o;
        o.max_n = 8;
        o.order = TreeOrder::first;  // resumes keep what is settled (the exhaustive orders start afresh)
        certify_database(db, o, false, "test");
    }
    CertificateDb db(dir + "/r.sqlite", DbAccess::read_write);
    CertifyOptions o;
    o.max_n = 10;
    o.order = TreeOrder::first;
    auto rep = certify_database(db, o, true, "test --resume");
    CHECK(rep.open == 0);
    CHECK(db.count_types() == 306);
    CHECK(db.claims().size() == 7);
    check_splits(db);
    std::filesystem::remove_all(dir);
}

TEST_CASE("certificate_db: bad files are named and rejected", "[certifier][errors]") {
    auto dir = fixtures::temp_dir();
    std::ofstream(dir + "/junk.sqlite") << "this is not a database, just text that is long enough to be read";
    CHECK_THROWS_WITH(CertificateDb(dir + "/junk.sqlite", DbAccess::read_only), Catch::Contains("database " + dir + "/junk.sqlite: file is not a database"));
    CHECK_THROWS_WITH(CertificateDb(dir + "/missing.sqlite", DbAccess::read_only), "database " + dir + "/missing.sqlite: does not exist");
    CHECK_THROWS_WITH(CertificateDb(dir, DbAccess::create), "database " + dir + ": is a folder, not a database file");
    {
        CertificateDb db(dir + "/t.sqlite", DbAccess::create);
        CertifyOptions o;
        o.max_n = 6;
        certify_database(db, o, false, "test");
    }
    // Truncate: the header survives, the pages do not.
    std::FILE* f = std::fopen((dir + "/t.sqlite").c_str(), "r+");
    REQUIRE(f);
    REQUIRE(::ftruncate(fileno(f), 2048) == 0);
    std::fclose(f);
    CHECK_THROWS_AS(CertificateDb(dir + "/t.sqlite", DbAccess::read_only), InputError);
    CertificateDb fresh(dir + "/u.sqlite", DbAccess::create);
    CertifyOptions bad;
    bad.max_n = 40;
    CHECK_THROWS_WITH(certify_database(fresh, bad, false, "test"), Catch::Contains("CertifyOptions::max_n = 40 outside 4..16"));
    std::filesystem::remove_all(dir);
}

TEST_CASE("minimal_tree: fewest splits of the paper's nodes", "[certifier]") {
    // Exact within the universe of types with at most n + 2 vertices.
    auto fam = fixtures::degree5_family();
    std::map<std::string, int> got;
    for (auto& f : fam) {
        if (f.t.n() > 9) continue;  // (0,2,8): see the slow test below
        auto m = minimal_tree(f.t, f.t.n() + 2, 8);
        REQUIRE(m.found);
        got[f.signature] = m.cost;
        // The tree is consistent: costs add up, leaves are curves/regular.
        for (auto& x : m.nodes)
            if (x.left >= 0) CHECK(x.cost == 1 + m.nodes[x.left].cost + m.nodes[x.right].cost);
    }
    std::map<std::string, int> expected{{"(4,0,0)", 1}, {"(2,3,0)", 0}, {"(0,6,0)", 0}, {"(2,2,2)", 1},
                                        {"(0,5,2)", 0}, {"(1,3,3)", 2}, {"(0,4,4)", 1}, {"(2,0,6)", 4},
                                        {"(0,3,6)", 3}};
    CHECK(got == expected);
    CHECK_THROWS_WITH(minimal_tree(fam[0].t, 30, 3), Catch::Contains("universe bound 30"));
}

TEST_CASE("minimal_tree: proven minima and best bounds of the paper's eight nodes", "[certifier]") {
    // Within the universe of types with at most 12 vertices (the committed
    // database's). splits: fewest splits at any bound; best: the highest
    // quality bound reachable and the fewest splits at it.
    struct Want {
        int splits;
        double best;
        int best_splits;
    };
    const std::map<std::string, Want> want{{"(4,0,0)", {1, 0.866, 1}}, {"(2,2,2)", {1, 0.866, 1}}, {"(0,4,4)", {1, 0.951, 1}},
                                           {"(1,3,3)", {2, 0.866, 2}}, {"(0,3,6)", {3, 0.951, 3}}, {"(2,0,6)", {4, 0.866, 4}},
                                           {"(0,2,8)", {5, 0.951, 5}}, {"(0,0,12)", {8, 0.951, 9}}};
    std::map<std::string, int> checked;
    for (auto& f : fixtures::degree5_family()) {
        auto it = want.find(f.signature);
        if (it == want.end()) continue;
        MinimalOptions o;
        o.max_vertices = 12;
        auto pareto = pareto_trees(f.t, o);
        REQUIRE(!pareto.empty());
        INFO(f.signature);
        CHECK(pareto.front().quality == Approx(it->second.best).margin(5e-4));
        CHECK(pareto.front().tree.cost == it->second.best_splits);
        CHECK(pareto.back().tree.cost == it->second.splits);
        CHECK(pareto.back().tree.lower_bound == it->second.splits);  // every smaller budget refuted
        for (auto& p : pareto) CHECK(p.tree.limit.empty());
        ++checked[f.signature];
    }
    CHECK(checked.size() == 8);
}

TEST_CASE("minimal_tree: the defect lower bound and the thresholds", "[certifier]") {
    auto ico = fixtures::from(fixtures::gyroelongated_bipyramid(5));
    CHECK(split_lower_bound(ico, 0) == 5);                 // 12 defects: ceil(12/2) - 1
    CHECK(split_lower_bound(ico, 1.0) == -1);              // defects never vanish: no tree of octahedra
    CHECK(split_lower_bound(ico, leaf_quality(5)) == 5);   // valence-5 curves are fine
    auto tet = fixtures::from(fixtures::tetrahedron());
    CHECK(split_lower_bound(tet, 0) == 1);
    CHECK(split_lower_bound(tet, leaf_quality(5)) == -1);  // degree-3 vertices never vanish
    auto oct = fixtures::from(fixtures::bipyramid(4));
    CHECK(split_lower_bound(oct, 1.0) == 0);
    // A search with a quality threshold above what the type can reach ends
    // at once, with every budget refuted.
    MinimalOptions o;
    o.max_vertices = 8;
    o.max_splits = 6;
    o.min_quality = leaf_quality(5);
    auto m = minimal_tree(tet, o);
    CHECK_FALSE(m.found);
    CHECK(m.lower_bound == 7);
    CHECK(m.types_explored == 0);
}

TEST_CASE("minimal_tree: a time limit stops the search with the bound proven", "[certifier]") {
    auto ico = fixtures::from(fixtures::gyroelongated_bipyramid(5));
    MinimalOptions o;
    o.max_vertices = 14;
    o.max_splits = 12;
    o.time_limit = 1e-9;
    auto m = minimal_tree(ico, o);
    CHECK_FALSE(m.found);
    CHECK(m.limit.find("time limit") != std::string::npos);
    CHECK(m.lower_bound >= 5);
}

TEST_CASE("certifier: leaves restricted to valence-3 and valence-5 curves", "[certifier]") {
    auto dir = fixtures::temp_dir();
    CertificateDb db(dir + "/l.sqlite", DbAccess::create);
    CertifyOptions o;
    o.max_n = 9;
    o.max_leaf_valence = 5;
    auto rep = certify_database(db, o, false, "test");
    CHECK(rep.open == 0);
    long leaves = 0;
    for (auto& r : db.all_types()) {
        if (r.status != TypeStatus::leaf) continue;
        ++leaves;
        auto c = classify(CertificateDb::decode(r));
        CHECK((c.kind == TypeClass::regular || c.valences[0] <= 5));
    }
    CHECK(leaves == 3);  // the octahedron and the valence-3 and valence-5 curves
    // The valence-6 curve is two valence-5 curves, as in the paper.
    auto b6 = db.types_with_signature("(0,6,0,2)");
    REQUIRE(b6.size() == 1);
    CHECK(b6[0].status == TypeStatus::certified);
    auto s = db.split_of(b6[0].key);
    REQUIRE(s);
    CHECK(db.type(s->child1)->signature == "(0,5,2)");
    CHECK(db.type(s->child2)->signature == "(0,5,2)");
    check_splits(db);
    std::filesystem::remove_all(dir);
}

TEST_CASE("certifier: the search alone, into memory (no SQLite)", "[certifier]") {
    CertificateSet store;
    long batches = 0;
    CertifyOptions o;
    o.max_n = 8;
    o.order = TreeOrder::first;
    auto rep = certify(o, {}, [&](const CertificateBatch& b) {
        ++batches;
        store.add(b);
    });
    CHECK(batches == 5 + 1);  // one per n = 4..8, then the claims
    CHECK(rep.open == 0);
    CHECK(rep.splits_stored == 19);
    REQUIRE(store.size() == 23);
    REQUIRE(store.claims().size() == 5);
    CHECK(store.claims().back().n == 8);
    CHECK(store.claims().back().count == 14);
    long leaves = 0, with_split = 0;
    for (const auto& c : store.all()) {
        INFO(c.type.signature);
        CHECK(c.type.status != TypeStatus::open);
        CHECK((c.type.status == TypeStatus::leaf) == !c.split.has_value());
        CHECK((c.type.rule == Rule::leaf) == (c.type.status == TypeStatus::leaf));
        if (!c.split) {
            ++leaves;
            continue;
        }
        ++with_split;
        const Certificate* a = store.find(c.split->child1);
        const Certificate* b = store.find(c.split->child2);
        REQUIRE(a);
        REQUIRE(b);
        CHECK(c.type.tree_size == 1 + a->type.tree_size + b->type.tree_size);
    }
    CHECK(leaves == 4);  // the octahedron and the bipyramids with n = 5, 7, 8
    CHECK(with_split == 19);
    // (4,0,0) needs the fixpoint; (0,4,4) is split by a shrinking split.
    for (const auto& c : store.all()) {
        if (c.type.signature == "(4,0,0)") CHECK(c.type.rule == Rule::fixpoint);
        if (c.type.signature == "(0,4,4)") CHECK(c.type.rule == Rule::shrinking);
    }
}

TEST_CASE("certifier: order best, every stored tree checked against the independent search", "[certifier]") {
    // Knuth per quality threshold (certifier) against iterative deepening A*
    // (minimal_tree), over all 68 nodes with n <= 9: the annotation's
    // optimum is the fewest splits at the stored tree's quality bound, and
    // no tree has a better bound.
    CertificateSet set;
    CertifyOptions o;
    o.max_n = 9;
    auto rep = certify(o, {}, [&](const CertificateBatch& b) { set.add(b); });
    CHECK(rep.open == 0);
    CHECK(rep.order_stats.exact + rep.order_stats.not_exact == 68);
    CHECK(rep.order_stats.quality == std::map<std::string, long>{{"0.866", 64}, {"0.951", 4}});
    int checked = 0;
    for (auto& c : set.all()) {
        if (c.type.n > 9 || c.type.status == TypeStatus::leaf) continue;
        REQUIRE(c.annotation);
        INFO(c.type.signature << " " << c.type.key);
        const auto t = CertificateDb::decode(c.type);
        MinimalOptions mo;
        mo.max_vertices = 9;
        mo.min_quality = c.annotation->quality_bound;
        auto at = minimal_tree(t, mo);
        REQUIRE(at.found);
        CHECK(at.cost == c.annotation->optimum);
        CHECK(c.type.tree_size >= c.annotation->optimum);
        mo.min_quality = c.annotation->quality_bound + 1e-3;  // nothing better
        mo.max_splits = 10;
        CHECK_FALSE(minimal_tree(t, mo).found);
        ++checked;
    }
    CHECK(checked == 68);
}

TEST_CASE("certifier: order splits is exact where the old fixpoint was not", "[certifier]") {
    // (2,3,2,1,0,1), key HCQrP~~: the n <= 9 minimal database of the last
    // release stored a 5-split tree; the fewest is 4 (minimal_tree agrees).
    CertificateSet set;
    CertifyOptions o;
    o.max_n = 9;
    o.order = TreeOrder::splits;
    o.explore_slack = 2;
    certify(o, {}, [&](const CertificateBatch& b) { set.add(b); });
    const Certificate* c = set.find("HCQrP~~");
    REQUIRE(c);
    CHECK(c->type.signature == "(2,3,2,1,0,1)");
    CHECK(c->type.tree_size == 4);
    CHECK(minimal_tree(CertificateDb::decode(c->type), 11, 8).cost == 4);
    long total = 0;
    for (auto& x : set.all())
        if (x.type.n <= 9) total += x.type.tree_size;
    CHECK(total == 222);
}

TEST_CASE("certifier: the committed icosahedron tree is the paper's, valence-5 only and exact at its bound", "[certifier]") {
    CertificateDb db(std::string(HEXNODE_SOURCE_DIR) + "/results/certificates-n12.sqlite", DbAccess::read_only);
    CHECK(db.meta("class") == std::optional<std::string>("n<=12 slack=2 order=best"));
    auto rows = db.types_with_signature("(0,0,12)");
    REQUIRE(rows.size() == 1);
    const TypeRow& r = rows[0];
    CHECK(r.tree_size == 9);
    const auto ann = db.annotation(r.key);
    REQUIRE(ann);
    CHECK(ann->optimum == 9);  // no tree with only valence-5 curves has fewer (within 12 vertices)
    CHECK(ann->quality_bound == leaf_quality(5));
    const auto s = db.split_of(r.key);
    REQUIRE(s);
    CHECK(db.type(s->child1)->signature == "(0,2,8,1)");
    CHECK(db.type(s->child2)->signature == "(0,4,4,1)");
    CHECK(s->k == 6);
    // Every leaf of the stored tree is a valence-5 curve.
    std::vector<std::string> todo{r.key};
    int leaves = 0;
    while (!todo.empty()) {
        const auto k = todo.back();
        todo.pop_back();
        const auto t = db.type(k);
        REQUIRE(t);
        if (t->status == TypeStatus::leaf) {
            CHECK(t->signature == "(0,5,2)");
            ++leaves;
            continue;
        }
        const auto sp = db.split_of(k);
        REQUIRE(sp);
        todo.push_back(sp->child1);
        todo.push_back(sp->child2);
    }
    CHECK(leaves == 10);
}

TEST_CASE("certifier: class types are stored as the generator gives them, even where a split meets them first", "[certifier]") {
    // The tetrahedron's fixpoint meets the bipyramids of n = 5 and 6 as
    // children before their own level comes; each is still stored in the
    // generator's orientation, so that databases do not depend on the order
    // of the search.
    CertificateSet store;
    CertifyOptions o;
    o.max_n = 8;
    o.order = TreeOrder::first;
    certify(o, {}, [&](const CertificateBatch& b) { store.add(b); });
    GeneratorOptions g;
    g.max_n = 8;
    long checked = 0;
    generate(g, [&](const GeneratedMap& m) {
        const Triangulation t = m.to_triangulation();
        const CanonicalForm cf = canonical_form(t);
        std::string code;
        append_planar_code(t.relabelled(cf.canon), code);
        const Certificate* c = store.find(cf.key);
        REQUIRE(c);
        CHECK(c->type.planar_code == code);
        ++checked;
    });
    CHECK(checked == 1 + 1 + 2 + 5 + 14);
    const Certificate* bipyramid = store.find("D^{");
    REQUIRE(bipyramid);
    CHECK(bipyramid->type.planar_code == std::string("\x05\x04\x05\x03\x00\x05\x04\x03\x00\x05\x02\x04\x01\x00\x03\x02\x05\x01\x00\x04\x02\x03\x01\x00", 24));
}

TEST_CASE("certifier: a resumed run reports the exceptions it loaded, with their signatures", "[certifier]") {
    auto dir = fixtures::temp_dir();
    CertificateDb db(dir + "/x.sqlite", DbAccess::create);
    CertifyOptions o;
    o.max_n = 6;
    o.order = TreeOrder::first;
    certify_database(db, o, false, "test");
    const auto settled = db.settled_types();
    CHECK(settled.size() == 22);
    o.max_n = 7;
    auto rep = certify_database(db, o, true, "test --resume");
    // (4,0,0) and (2,2,2) were loaded (n <= 6), the other two found now:
    // the same list as a fresh run's.
    std::vector<std::string> got;
    for (auto& e : rep.exceptions) got.push_back(e.key + " " + e.signature + " " + resolution_name(e));
    CHECK(got == std::vector<std::string>{"C~ (4,0,0) fixpoint", "ER~w (2,2,2) fixpoint", "FEl~w (3,0,3,1) fixpoint",
                                          "FJz\\w (1,3,3) fixpoint"});
    CHECK(rep.open == 0);
    std::filesystem::remove_all(dir);
}
