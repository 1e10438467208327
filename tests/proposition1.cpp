#include <catch2/catch.hpp>

#include <algorithm>

#include "cycles.h"
#include "fixtures.h"
#include "generator.h"
#include "proposition1.h"
#include "signature.h"

using namespace hexnode;

TEST_CASE("proposition1: Proposition 1's construction and where it fails", "[proposition1]") {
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
        if (p.status == Prop1Status::not_applicable) {
            ++not_applicable;
            CHECK(t.max_degree() <= 5);
            CHECK_FALSE(p.found());
        } else if (p.status == Prop1Status::no_path) {
            no_path.push_back(signature_of(t).str());
            CHECK(p.cycle.empty());
        } else {
            ++found;
            CHECK(p.status == Prop1Status::found);  // never found_not_shrinking for n <= 9
            CHECK(p.found());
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

TEST_CASE("proposition1: not applicable below degree 6, the hexagonal bipyramid", "[proposition1]") {
    for (auto& f : fixtures::degree5_family()) {
        INFO(f.signature);
        CHECK(proposition1(f.t).status == Prop1Status::not_applicable);
    }
    // The hexagonal bipyramid (0,6,0,2): apex 0 of degree 6, its link the
    // ring 2..7. a and b are opposite on the ring; the path between them
    // avoiding the ring goes through the other apex: the cycle 0, a, 1, b,
    // with two ring vertices on each side (shrinking: children of 7).
    auto b6 = fixtures::from(fixtures::bipyramid(6));
    auto p = proposition1(b6);
    CHECK(p.status == Prop1Status::found);
    CHECK(p.found());
    CHECK(p.u == 0);
    REQUIRE(p.cycle.size() == 4);
    CHECK(p.cycle[0] == 0);
    CHECK(p.cycle[2] == 1);
    CHECK(is_shrinking(b6, p.cycle));
}
