#include <catch2/catch.hpp>

#include <map>

#include "fixtures.h"
#include "hex_topology.h"
#include "mesh_quality.h"
#include "sheet.h"
#include "singular_graph.h"

using namespace hexnode;

namespace {
/// The grid's vertex (i, j, k) of an n x n x n grid.
int at(int n, int i, int j, int k) { return (k * (n + 1) + j) * (n + 1) + i; }
}  // namespace

TEST_CASE("sheet: one face of a grid grows into its whole layer, and inflates", "[sheet]") {
    const int n = 3;
    const auto m = fixtures::grid(n, n, n);
    const auto t = hex_topology(m);
    // The face of the plane z = 1 in the middle of the grid.
    const int f = t.face_at(at(n, 1, 1, 1), at(n, 2, 1, 1), at(n, 1, 2, 1));
    REQUIRE(f >= 0);
    auto s = grow_sheet(t, {f});
    REQUIRE(s.ok);
    CHECK(s.faces.size() == 9);     // the 3 x 3 layer z = 1
    CHECK(s.closed_at.empty());     // no singular vertex on the way
    for (int x : s.faces)
        for (int v : t.faces[x].v) CHECK(m.points[v][2] == 1.0);
    auto inf = inflate_sheet(m, t, s.faces);
    REQUIRE(inf.ok);
    CHECK(inf.mesh.hexes.size() == 27 + 9);
    CHECK(inf.mesh.points.size() == 64 + 16);
    CHECK(inf.copies.size() == 16);
    std::vector<int> all(inf.mesh.hexes.size());
    for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
    CHECK(min_scaled_jacobian(inf.mesh, all) > 0.5);
    // Still a grid: no singular edge, every interior link an octahedron.
    auto g = singular_graph(inf.mesh);
    for (auto& e : g.edges) CHECK_FALSE(e.singular());
    CHECK(g.nodes.empty());
}

TEST_CASE("sheet: two seeds meeting along a line grow into one bent sheet", "[sheet]") {
    const int n = 3;
    const auto m = fixtures::grid(n, n, n);
    const auto t = hex_topology(m);
    const int z = t.face_at(at(n, 1, 1, 1), at(n, 2, 1, 1), at(n, 1, 2, 1));  // plane z = 1, x >= 1
    const int x = t.face_at(at(n, 1, 1, 1), at(n, 1, 2, 1), at(n, 1, 1, 2));  // plane x = 1, z >= 1
    auto s = grow_sheet(t, {z, x});
    REQUIRE(s.ok);
    CHECK(s.faces.size() == 12);  // z = 1 for x >= 1 (6 faces) and x = 1 for z >= 1 (6)
    for (int f : s.faces)
        for (int v : t.faces[f].v) {
            const auto& p = m.points[v];
            CHECK(((p[2] == 1.0 && p[0] >= 1.0) || (p[0] == 1.0 && p[2] >= 1.0)));
        }
    auto inf = inflate_sheet(m, t, s.faces);
    REQUIRE(inf.ok);
    CHECK(inf.mesh.hexes.size() == 27 + 12);
    // Along the bend the new layer turns: valence-3 and valence-5 edges.
    std::map<int, int> valences;
    for (auto& e : singular_graph(inf.mesh).edges)
        if (e.singular()) ++valences[e.valence];
    CHECK(valences == std::map<int, int>{{3, 3}, {5, 3}});
}

TEST_CASE("sheet: three faces at one edge are not a manifold sheet", "[sheet][errors]") {
    const int n = 3;
    const auto m = fixtures::grid(n, n, n);
    const auto t = hex_topology(m);
    const int z1 = t.face_at(at(n, 1, 1, 1), at(n, 2, 1, 1), at(n, 1, 2, 1));
    const int z0 = t.face_at(at(n, 1, 1, 1), at(n, 0, 1, 1), at(n, 1, 2, 1));
    const int x = t.face_at(at(n, 1, 1, 1), at(n, 1, 2, 1), at(n, 1, 1, 2));
    auto s = grow_sheet(t, {z1, z0, x});
    CHECK_FALSE(s.ok);
    CHECK(s.failure == "edge " + std::to_string(at(n, 1, 1, 1)) + "-" + std::to_string(at(n, 1, 2, 1)) +
                           " has three sheet faces (the sheet is not manifold there)");
}
