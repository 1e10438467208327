#include <catch2/catch.hpp>

#include "cycles.h"
#include "fixtures.h"
#include "generator.h"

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

TEST_CASE("cycles: sides on a generated map equal sides on its triangulation (every cycle, n <= 9)", "[cycles]") {
    // Both directions of every simple cycle of every type with n <= 9
    // (the map's count is bit-parallel, the triangulation's a search).
    GeneratorOptions g;
    g.max_n = 9;
    long cycles = 0, mismatches = 0;
    generate(g, [&](const GeneratedMap& m) {
        const Triangulation t = m.to_triangulation();
        for_each_simple_cycle(t, 3, t.n(), [&](const std::vector<int>& c) {
            for (const auto& x : {c, std::vector<int>(c.rbegin(), c.rend())}) {
                ++cycles;
                mismatches += cycle_sides(m, x.data(), static_cast<int>(x.size())) != cycle_sides(t, x);
            }
            return true;
        });
    });
    CHECK(mismatches == 0);
    CHECK(cycles == 2 * 32887);  // 32,887 simple cycles over the 73 types
    // Not a cycle: two consecutive vertices that are not adjacent.
    GeneratedMap octahedron;
    generate(GeneratorOptions{6, 6}, [&](const GeneratedMap& m) {
        if (m.max_degree() == 4) octahedron = m;
    });
    int opposite = -1;
    for (int v = 1; v < 6; ++v)
        if (!(octahedron.nbr[0] >> v & 1)) opposite = v;
    const int bad[3] = {0, opposite, octahedron.adj[0][0]};
    CHECK(cycle_sides(octahedron, bad, 3) == std::pair(-1, -1));
}
