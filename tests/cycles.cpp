#include <catch2/catch.hpp>

#include "cycles.h"
#include "fixtures.h"

using namespace hexnode;

TEST_CASE("cycles: counts on small triangulations", "[cycles]") {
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

TEST_CASE("cycles: normal cycles", "[cycles]") {
    CHECK(normal_cycle({5, 2, 7, 3}) == std::vector<int>{2, 5, 3, 7});
    CHECK(normal_cycle({2, 7, 3, 5}) == std::vector<int>{2, 5, 3, 7});
    CHECK(normal_cycle({0, 1, 2}) == std::vector<int>{0, 1, 2});
}

TEST_CASE("cycles: shrinking splits", "[cycles]") {
    auto oct = fixtures::from(fixtures::bipyramid(4));
    CHECK_FALSE(is_shrinking(oct, {2, 3, 4, 5}));  // one vertex on each side
    auto ico = fixtures::from(fixtures::gyroelongated_bipyramid(5));
    // The antiprism's two 5-rings leave one apex each side: not shrinking.
    CHECK_FALSE(is_shrinking(ico, {2, 3, 4, 5, 6}));
}
