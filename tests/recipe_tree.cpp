#include <catch2/catch.hpp>

#include <filesystem>

#include "canonical.h"
#include "certificate_db.h"
#include "generator.h"
#include "error.h"
#include "fixtures.h"
#include "generator.h"
#include "recipe_tree.h"
#include "signature.h"

using namespace hexnode;

namespace {
const std::string kDb = std::string(HEXNODE_SOURCE_DIR) + "/results/certificates-n12.sqlite";
}

TEST_CASE("recipe_tree: the database's tree of (0,3,6), exactly", "[recipe_tree]") {
    CertificateDb db(kDb, DbAccess::read_only);
    auto t = fixtures::from(fixtures::triaugmented_prism());
    auto tree = recipe_tree(&db, t);
    tree.validate();
    CHECK(tree.source == "database " + kDb);
    CHECK(tree.splits() == 3);
    CHECK(tree.depth() == 2);
    CHECK(tree.nodes.size() == 7);
    CHECK(tree.lines() == std::vector<std::string>{"(0,3,6) = (0,4,4) +5 (0,4,4)", "  (0,4,4) = (0,5,2) +4 (0,5,2)",
                                                   "    (0,5,2) curve, valence 5", "    (0,5,2) curve, valence 5",
                                                   "  (0,4,4) = (0,5,2) +4 (0,5,2)", "    (0,5,2) curve, valence 5",
                                                   "    (0,5,2) curve, valence 5"});
    CHECK(tree.nodes[0].key == canonical_key(t));
}

TEST_CASE("recipe_tree: a leaf is a one-node tree", "[recipe_tree]") {
    CertificateDb db(kDb, DbAccess::read_only);
    auto oct = recipe_tree(&db, fixtures::from(fixtures::bipyramid(4)));
    oct.validate();
    CHECK(oct.splits() == 0);
    CHECK(oct.lines() == std::vector<std::string>{"(0,6,0) regular"});
    auto curve = recipe_tree(nullptr, fixtures::from(fixtures::bipyramid(3)));
    curve.validate();
    CHECK(curve.source == "on the fly");
    CHECK(curve.lines() == std::vector<std::string>{"(2,3,0) curve, valence 3"});
}

TEST_CASE("recipe_tree: every type with n <= 9 from the database, n <= 8 on the fly, validates", "[recipe_tree]") {
    CertificateDb db(kDb, DbAccess::read_only);
    GeneratorOptions o;
    o.max_n = 9;
    long checked = 0, on_the_fly = 0;
    generate(o, [&](const GeneratedMap& m) {
        auto t = m.to_triangulation();
        auto a = recipe_tree(&db, t);
        REQUIRE(a.found());
        a.validate();
        CHECK(a.source.rfind("database", 0) == 0);
        ++checked;
        if (t.n() > 8) return;  // the exact search takes about 160 s for the 50 types with n = 9
        auto b = recipe_tree(nullptr, t);
        REQUIRE(b.found());
        b.validate();
        CHECK(b.source == "on the fly");
        CHECK(a.nodes[0].key == b.nodes[0].key);
        CHECK(b.splits() <= a.splits());  // on the fly is the exact minimum for n <= 9
        ++on_the_fly;
    });
    CHECK(checked == 73);
    CHECK(on_the_fly == 23);
}

TEST_CASE("recipe_tree: the icosahedron on the fly (n > 9: Proposition 1 first)", "[recipe_tree]") {
    auto tree = recipe_tree(nullptr, fixtures::from(fixtures::gyroelongated_bipyramid(5)));
    tree.validate();
    CHECK(tree.nodes[0].signature == "(0,0,12)");
    CHECK(tree.splits() == 15);
    for (auto& n : tree.nodes)
        if (n.is_leaf()) CHECK(is_leaf(n.t));
}

TEST_CASE("recipe_tree: validate() names a broken split", "[recipe_tree]") {
    CertificateDb db(kDb, DbAccess::read_only);
    auto tree = recipe_tree(&db, fixtures::from(fixtures::triaugmented_prism()));
    auto bad = tree;
    std::swap(bad.nodes[0].left, bad.nodes[0].right);  // (0,4,4) both: still fine
    bad.validate();
    bad = tree;
    bad.nodes[0].cycle.pop_back();
    CHECK_THROWS_AS(bad.validate(), InputError);
    bad = tree;
    bad.nodes[1].key = bad.nodes[0].key;
    CHECK_THROWS_WITH(bad.validate(), Catch::Contains("recipe tree node 0") && Catch::Contains("does not split it into its children"));
    bad = tree;
    bad.nodes[2].t = bad.nodes[0].t;
    CHECK_THROWS_WITH(bad.validate(), Catch::Contains("recipe tree node 2") && Catch::Contains("does not have key"));
}

TEST_CASE("recipe_tree: a database with a missing child is named", "[recipe_tree]") {
    auto dir = fixtures::temp_dir();
    const std::string copy = dir + "/db.sqlite";
    std::filesystem::copy_file(kDb, copy);
    std::string key;
    {
        CertificateDb db(copy, DbAccess::read_write);
        auto rows = db.types_with_signature("(0,3,6)");
        REQUIRE(rows.size() == 1);
        auto s = db.split_of(rows[0].key);
        REQUIRE(s);
        s->child1 = "Zz~not-a-key";
        db.begin();
        db.put_split(*s);
        db.commit();
    }
    CertificateDb db(copy, DbAccess::read_only);
    CHECK_THROWS_WITH(recipe_tree(&db, fixtures::from(fixtures::triaugmented_prism())),
                      Catch::Contains("db.sqlite") && Catch::Contains("referenced but missing"));
}
