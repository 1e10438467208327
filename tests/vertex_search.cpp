// The vertex pattern search: untangling, and keeping vertices where a
// constraint puts them.
#include <catch2/catch.hpp>

#include "fixtures.h"
#include "hex_topology.h"
#include "mesh_quality.h"
#include "vertex_search.h"

using namespace hexnode;

TEST_CASE("vertex_search: a vertex pushed through its neighbour comes back, a constrained one stays on its plane", "[vertex_search]") {
    HexMesh g = fixtures::grid(2, 2, 2);
    const int centre = 13;           // (1, 1, 1)
    g.points[centre][2] = -0.2;      // pushed through (1, 1, 0)
    const HexTopology t = hex_topology(g);
    std::vector<int> all(8);
    for (int h = 0; h < 8; ++h) all[h] = h;
    REQUIRE(min_scaled_jacobian(g) < 0);
    HexMesh free = g;
    CHECK(search_vertices(free, {centre}, {t.vertex_hexes[centre]}, all, 1.0));
    CHECK(min_scaled_jacobian(free) > 0);
    // Held on the plane y = 1 (a constraint that drops y's move).
    VertexSearchOptions o;
    o.constrain = [](int, const vec3::V3& p) { return vec3::V3{p[0], 1, p[2]}; };
    o.ceiling = 2;
    o.stop_when_valid = false;
    HexMesh held = g;
    held.points[centre][1] = 1;
    CHECK(search_vertices(held, {centre}, {t.vertex_hexes[centre]}, all, 1.0, o));
    CHECK(held.points[centre][1] == 1);
    CHECK(min_scaled_jacobian(held) > 0.99);  // the grid's own position, found again
    // Nothing movable: nothing changes, and the answer says it is inverted.
    HexMesh stuck = g;
    CHECK_FALSE(search_vertices(stuck, {}, {}, all, 1.0));
    CHECK(stuck.points == g.points);
}
