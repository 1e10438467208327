#include <catch2/catch.hpp>

#include <algorithm>
#include <tuple>

#include "cycles.h"
#include "fixtures.h"
#include "split_orbits.h"

using namespace hexnode;

TEST_CASE("split_orbits: the tetrahedron splits one way only", "[split_orbits]") {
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

TEST_CASE("split_orbits: the octahedron's splits up to symmetry", "[split_orbits]") {
    auto oct = fixtures::from(fixtures::bipyramid(4));
    // The equators (4-cycles) are vertex links and excluded. What is left,
    // as (k, smaller child, larger child, orbit size), sorted:
    std::vector<std::tuple<int, std::string, std::string, long>> got;
    long cycles = 0;
    for (auto& x : all_splits(oct)) {
        CHECK_FALSE(x.shrinking);  // 6 vertices: no side holds two
        got.emplace_back(x.k, std::min(x.sig1, x.sig2), std::max(x.sig1, x.sig2), x.orbit);
        cycles += x.orbit;
    }
    std::sort(got.begin(), got.end());
    const std::vector<std::tuple<int, std::string, std::string, long>> expected{
        {3, "(1,3,3)", "(4,0,0)", 8},  {4, "(0,5,2)", "(2,3,0)", 12}, {5, "(1,3,3)", "(2,2,2)", 24},
        {6, "(2,2,2,1)", "(2,2,2,1)", 12}, {6, "(3,0,3,1)", "(3,0,3,1)", 4}};
    CHECK(got == expected);
    CHECK(cycles == 60);
    CHECK(cycles == for_each_simple_cycle(oct, 3, 6, [](auto&) { return true; }) - 3);  // less the three equators
}

TEST_CASE("split_orbits: orbit sizes add up to the simple cycles", "[split_orbits]") {
    auto ico = fixtures::from(fixtures::gyroelongated_bipyramid(5));
    long orbits = 0;
    for (auto& x : all_splits(ico, 5)) orbits += x.orbit;
    // All simple cycles of length 3..5, less the 12 vertex links (5-cycles).
    CHECK(orbits == for_each_simple_cycle(ico, 3, 5, [](auto&) { return true; }) - 12);
}
