#include <catch2/catch.hpp>

#include <algorithm>

#include "error.h"
#include "fixtures.h"
#include "hex_topology.h"

using namespace hexnode;

TEST_CASE("hex_topology: the 2 x 2 x 2 grid", "[hex_topology]") {
    const auto m = fixtures::grid(2, 2, 2);
    const auto t = hex_topology(m);
    CHECK(t.faces.size() == 36);  // 12 interior, 24 boundary
    long boundary = 0;
    for (auto& f : t.faces) boundary += f.boundary();
    CHECK(boundary == 24);
    CHECK(t.edges.size() == 54);
    long regular = 0, boundary_edges = 0;
    for (size_t e = 0; e < t.edges.size(); ++e) {
        regular += t.regular(static_cast<int>(e));
        boundary_edges += t.edges[e].boundary;
    }
    CHECK(regular == 6);  // the six half-axes at the centre
    CHECK(boundary_edges == 48);
    // Each face's edges, side by side with its corners.
    for (auto& f : t.faces)
        for (int i = 0; i < 4; ++i) CHECK(f.e[i] == t.edge_between(f.v[i], f.v[(i + 1) % 4]));
    // The faces at each vertex, in increasing order: the centre has the 12
    // interior faces, a corner of the grid 3, the middle of a side (vertex 4)
    // 8: its 4 boundary quads and the 4 interior faces through it.
    for (size_t v = 0; v < t.vertex_faces.size(); ++v) {
        CHECK(std::is_sorted(t.vertex_faces[v].begin(), t.vertex_faces[v].end()));
        for (int f : t.vertex_faces[v]) CHECK(std::count(t.faces[f].v.begin(), t.faces[f].v.end(), static_cast<int>(v)) == 1);
    }
    CHECK(t.vertex_faces[13].size() == 12);
    CHECK(t.vertex_faces[0].size() == 3);
    CHECK(t.vertex_faces[4].size() == 8);
    // The centre (vertex 13): interior, six edges, eight hexes.
    CHECK_FALSE(t.boundary_vertex[13]);
    CHECK(t.vertex_edges[13].size() == 6);
    CHECK(t.vertex_hexes[13].size() == 8);
    // The face at the centre between its neighbours 14 (+x) and 16 (+y):
    // corners 13 14 17 16, in the plane z = 1; its opposite across edge
    // 13-14 is the face 13 14 11 10 (z = 1, y < 1).
    const int f = t.face_at(13, 14, 16);
    REQUIRE(f >= 0);
    CHECK_FALSE(t.faces[f].boundary());
    const int e = t.edge_between(13, 14);
    REQUIRE(e >= 0);
    CHECK(t.edges[e].valence == 4);
    const int g = t.opposite_face(f, e);
    REQUIRE(g >= 0);
    CHECK(g == t.face_at(13, 14, 10));
    CHECK(t.face_at(13, 14, 15) == -1);  // 13, 14, 15 are on one line
    // Stored corners are outward for the first hex: its centre lies behind.
    for (auto& x : t.faces) {
        const auto& a = m.points[x.v[0]];
        const auto& b = m.points[x.v[1]];
        const auto& c = m.points[x.v[3]];
        double n[3] = {(b[1] - a[1]) * (c[2] - a[2]) - (b[2] - a[2]) * (c[1] - a[1]), (b[2] - a[2]) * (c[0] - a[0]) - (b[0] - a[0]) * (c[2] - a[2]),
                       (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])};
        double centre[3] = {0, 0, 0};
        for (int v : m.hexes[x.hexes[0]])
            for (int j = 0; j < 3; ++j) centre[j] += m.points[v][j] / 8;
        CHECK(n[0] * (centre[0] - a[0]) + n[1] * (centre[1] - a[1]) + n[2] * (centre[2] - a[2]) < 0);
    }
}

TEST_CASE("hex_topology: walking around an edge", "[hex_topology]") {
    const auto m = fixtures::grid(2, 2, 2);
    const auto t = hex_topology(m);
    // Around the interior edge 13-14 (the centre to +x): four hexes, four
    // faces, back to the start.
    const int e = t.edge_between(13, 14);
    const int f = t.face_at(13, 14, 16);
    const int h = t.faces[f].hexes[0];
    const auto walk = t.walk_around(e, f, h);
    REQUIRE(walk.size() == 4);
    CHECK(walk.front().first == h);
    CHECK(walk.back().second == f);  // closed
    std::vector<int> hexes;
    for (size_t k = 0; k < walk.size(); ++k) {
        const auto [hex, face] = walk[k];
        hexes.push_back(hex);
        const auto& at = t.edges[e].faces;
        CHECK(std::find(at.begin(), at.end(), face) != at.end());
        if (k + 1 < walk.size()) CHECK(t.other_hex(face, hex) == walk[k + 1].first);
    }
    std::sort(hexes.begin(), hexes.end());
    CHECK(std::adjacent_find(hexes.begin(), hexes.end()) == hexes.end());
    // Around the boundary edge 1-4 ((1, 0, 0) to (1, 1, 0), on the bottom):
    // from its one interior face, one hex, then a boundary face.
    const int b = t.edge_between(1, 4);
    REQUIRE(b >= 0);
    REQUIRE(t.edges[b].boundary);
    int interior = -1;
    for (int x : t.edges[b].faces)
        if (!t.faces[x].boundary()) interior = x;
    REQUIRE(interior >= 0);
    const auto open = t.walk_around(b, interior, t.faces[interior].hexes[0]);
    REQUIRE(open.size() == 1);
    CHECK(t.faces[open.back().second].boundary());
    CHECK(t.other_hex(open.back().second, open.back().first) == -1);
    // Hex 0, the cube [0, 1]^3, is not at edge 13-14.
    CHECK(t.next_face_around(e, 0, f) == -1);
}

TEST_CASE("hex_topology: a face in three hexes is named", "[hex_topology][errors]") {
    auto m = fixtures::grid(1, 1, 2);
    m.hexes.push_back(m.hexes[0]);
    CHECK_THROWS_WITH(hex_topology(m), Catch::Contains("is shared by more than two hexes (0, 1, 2)"));
}
