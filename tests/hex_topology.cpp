#include <catch2/catch.hpp>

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

TEST_CASE("hex_topology: a face in three hexes is named", "[hex_topology][errors]") {
    auto m = fixtures::grid(1, 1, 2);
    m.hexes.push_back(m.hexes[0]);
    CHECK_THROWS_WITH(hex_topology(m), Catch::Contains("is shared by more than two hexes (0, 1, 2)"));
}
