#include <catch2/catch.hpp>

#include "canonical.h"
#include "cycles.h"
#include "decomposer.h"
#include "error.h"
#include "fixtures.h"
#include "generator.h"
#include "signature.h"

using namespace hexnode;

TEST_CASE("cycles: counts on small triangulations", "[decomposer]") {
    auto k4 = fixtures::from(fixtures::tetrahedron());
    // K4: 4 triangles and 3 four-cycles.
    CHECK(for_each_simple_cycle(k4, 3, 3, [](auto&) { return true; }) == 4);
    CHECK(for_each_simple_cycle(k4, 4, 4, [](auto&) { return true; }) == 3);
    auto ico = fixtures::from(fixtures::gyroelongated_bipyramid(5));
    CHECK(for_each_simple_cycle(ico, 3, 3, [](auto&) { return true; }) == 20);
    CHECK(for_each_simple_cycle(ico, 4, 4, [](auto&) { return true; }) == 30);
    auto oct = fixtures::from(fixtures::bipyramid(4));
    CHECK(cycle_sides(oct, {2, 3, 4, 5}) == std::pair<int, int>{1, 1});
    CHECK(cycle_sides(oct, {0, 2, 3}) == std::pair<int, int>{0, 3});
}

TEST_CASE("decomposer: automorphisms agree with nauty", "[decomposer]") {
    for (auto& f : fixtures::degree5_family()) {
        auto aut = automorphisms(f.t);
        CHECK(static_cast<long>(aut.size()) == canonical_form(f.t).aut_order);
        for (auto& p : aut)
            for (int v = 0; v < f.t.n(); ++v)
                for (int w : f.t.neighbours(v)) CHECK(f.t.adjacent(p[v], p[w]));
    }
}

TEST_CASE("decomposer: normal cycles", "[decomposer]") {
    CHECK(normal_cycle({5, 2, 7, 3}) == std::vector<int>{2, 5, 3, 7});
    CHECK(normal_cycle({2, 7, 3, 5}) == std::vector<int>{2, 5, 3, 7});
    CHECK(normal_cycle({0, 1, 2}) == std::vector<int>{0, 1, 2});
}

TEST_CASE("decomposer: the tetrahedron splits one way only", "[decomposer]") {
    auto k4 = fixtures::from(fixtures::tetrahedron());
    auto s = all_splits(k4);
    // 3-cycles are vertex links (excluded); the three 4-cycles form one orbit.
    REQUIRE(s.size() == 1);
    CHECK(s[0].k == 4);
    CHECK(s[0].sig1 == "(2,3,0)");
    CHECK(s[0].sig2 == "(2,3,0)");
    CHECK(s[0].orbit == 3);
    CHECK_FALSE(s[0].shrinking);
}

TEST_CASE("decomposer: Proposition 1's construction and where it fails", "[decomposer]") {
    // Over all types with n <= 9: where a degree >= 6 vertex exists, the
    // construction finds a shrinking split except at exactly two types:
    // (3,0,3,1), whose degree-6 vertex is adjacent to every other vertex,
    // and (4,0,0,4), the triakis tetrahedron.
    GeneratorOptions o;
    o.max_n = 9;
    std::vector<std::string> no_path;
    long found = 0, not_applicable = 0;
    generate(o, [&](const GeneratedMap& m) {
        auto t = m.to_triangulation();
        auto p = proposition1(t);
        if (p.status == Prop1Result::Status::not_applicable) {
            ++not_applicable;
            CHECK(t.max_degree() <= 5);
        } else if (p.status == Prop1Result::Status::no_path) {
            no_path.push_back(signature_of(t).str());
        } else {
            ++found;
            CHECK(p.shrinking);
            CHECK(is_shrinking(t, p.cycle));
            CHECK(p.cycle.front() == p.u);
            CHECK(t.degree(p.u) >= 6);
        }
    });
    std::sort(no_path.begin(), no_path.end());
    CHECK(no_path == std::vector<std::string>{"(3,0,3,1)", "(4,0,0,4)"});
    CHECK(not_applicable == 9);  // the types with n <= 9 and all degrees <= 5
    CHECK(found == 1 + 1 + 2 + 5 + 14 + 50 - 9 - 2);
}

TEST_CASE("decomposer: recipes parse", "[decomposer][errors]") {
    auto r = parse_recipe("(0,3,6) = (0,4,4) +5 (0,4,4)");
    CHECK(r.parent.str() == "(0,3,6)");
    CHECK(r.k == 5);
    CHECK(parse_recipe("(0,0,12)=(0,4,4)+n(0,2,8)").k == 0);
    CHECK(parse_recipe("(0,0,12)=(0,4,4)+n(0,2,8)").str() == "(0,0,12) = (0,4,4) +n (0,2,8)");
    CHECK_THROWS_WITH(parse_recipe("(0,3,6)"), Catch::Contains("expected PARENT=LEFT+kRIGHT"));
    CHECK_THROWS_WITH(parse_recipe("(0,3,6)=(0,4,4)+x(0,4,4)"), Catch::Contains("join valence \"x\" is not a number"));
    CHECK_THROWS_WITH(parse_recipe("(0,3,6)=(0,4,4)+2(0,4,4)"), Catch::Contains("outside 3..1000"));
    CHECK_THROWS_AS(parse_recipe("(0,3)=(0,4,4)+5(0,4,4)"), InputError);
}
