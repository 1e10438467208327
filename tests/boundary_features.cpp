// The boundary's patches, feature curves and corners, and the constraints
// they give a mesh's vertices.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "boundary_features.h"
#include "boundary_surface.h"
#include "error.h"
#include "fixtures.h"
#include "hex_topology.h"
#include "sheet.h"

using namespace hexnode;
using vec3::V3;
using Kind = VertexConstraint::Kind;

namespace {
/// Whether p lies on the box [0, a] x [0, b] x [0, c]'s boundary, and on how
/// many of its face planes (1: a face, 2: an edge, 3: a corner).
int planes(const V3& p, double a, double b, double c) {
    const double hi[3] = {a, b, c};
    int k = 0;
    for (int j = 0; j < 3; ++j) k += p[j] == 0 || p[j] == hi[j];
    return k;
}
}  // namespace

TEST_CASE("boundary_features: closest points by the grid index", "[boundary_features]") {
    // A unit square cut into two triangles, and a segment.
    const TriangleIndex sq({{V3{0, 0, 0}, V3{1, 0, 0}, V3{1, 1, 0}}, {V3{0, 0, 0}, V3{1, 1, 0}, V3{0, 1, 0}}});
    CHECK(sq.closest({0.25, 0.75, 2}) == V3{0.25, 0.75, 0});
    CHECK(sq.closest({3, 0.5, 0}) == V3{1, 0.5, 0});  // outside the grid's box
    CHECK(sq.distance({2, 2, 1}) == Approx(std::sqrt(3.0)));
    const TriangleIndex seg({{V3{0, 0, 0}, V3{0, 0, 4}, V3{0, 0, 4}}});
    CHECK(seg.closest({1, 1, 3}) == V3{0, 0, 3});
    const TriangleIndex none({});
    CHECK(none.empty());
    CHECK(none.closest({1, 2, 3}) == V3{1, 2, 3});
}

TEST_CASE("boundary_features: the grid index finds what a scan of every triangle finds", "[boundary_features]") {
    // 800 small triangles on a unit sphere (cells of about two triangles),
    // 1 of them a sliver, asked from 3,000 points inside, near and far
    // outside the grid's box: the distance must be the brute force's.
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    auto on_sphere = [&] {
        V3 p{u(rng), u(rng), u(rng)};
        const double l = std::sqrt(vec3::dot(p, p));
        return l > 1e-3 ? vec3::scale(p, 1 / l) : V3{1, 0, 0};
    };
    std::vector<std::array<V3, 3>> tris;
    for (int i = 0; i < 800; ++i) {
        const V3 c = on_sphere();
        tris.push_back({c, vec3::add(c, V3{0.05 * u(rng), 0.05 * u(rng), 0.05 * u(rng)}), vec3::add(c, V3{0.05 * u(rng), 0.05 * u(rng), 0.05 * u(rng)})});
    }
    tris.push_back({V3{-1, -1, 0}, V3{1, 1, 0}, V3{1, 1, 1e-9}});
    const TriangleIndex index(tris);
    int wrong = 0;
    for (int i = 0; i < 3000; ++i) {
        const double reach = i < 1000 ? 1 : i < 2000 ? 1.3 : 6;
        const V3 p{reach * u(rng), reach * u(rng), reach * u(rng)};
        double brute = HUGE_VAL;
        for (auto& t : tris) {
            const V3 q = closest_point_on_triangle(p, t[0], t[1], t[2]);
            brute = std::min(brute, vec3::dot(vec3::sub(p, q), vec3::sub(p, q)));
        }
        const V3 q = index.closest(p);
        wrong += std::abs(vec3::dot(vec3::sub(p, q), vec3::sub(p, q)) - brute) > 1e-12;
    }
    CHECK(wrong == 0);
}

TEST_CASE("boundary_features: quads_cosine, with a vertex moved or not", "[boundary_features]") {
    // One hex, the unit cube: its bottom quad (z = 0) and its front quad
    // (y = 0) meet at a right angle along the edge of vertices 0 and 1.
    const HexMesh m = fixtures::grid(1, 1, 1);
    const HexTopology t = hex_topology(m);
    std::vector<std::array<int, 4>> bottom, front;
    for (const auto& f : t.faces) {
        int z = 0, y = 0;
        for (int v : f.v) z += m.points[v][2] == 0, y += m.points[v][1] == 0;
        if (z == 4) bottom.push_back(f.v);
        if (y == 4) front.push_back(f.v);
    }
    REQUIRE(bottom.size() == 1);
    REQUIRE(front.size() == 1);
    CHECK(quads_cosine(m, bottom[0], front[0]) == Approx(0).margin(1e-12));
    CHECK(quads_cosine(m, bottom[0], bottom[0]) == Approx(1));
    // The front quad's top corner at (1, 0, 1) moved to (1, -1, 0): its
    // diagonals become (1, -1, 0) and (-1, 0, 1), its outward normal
    // -(1, 1, 1) / sqrt 3, and the angle between the normals goes from 90
    // degrees to 54.7 (cosine 1 / sqrt 3).
    int top = -1;
    for (int v : front[0])
        if (m.points[v][0] == 1 && m.points[v][2] == 1) top = v;
    REQUIRE(top >= 0);
    CHECK(quads_cosine(m, bottom[0], front[0], top, {1, -1, 0}) == Approx(1 / std::sqrt(3.0)).epsilon(1e-12));
    // A degenerate quad has no normal: 0, as feature_edges counts it.
    CHECK(quads_cosine(m, bottom[0], front[0], top, m.points[front[0][0]]) == Approx(0).margin(1e-12));
}

TEST_CASE("boundary_features: face_owners gives each boundary face its hex and local face", "[boundary_features]") {
    const HexMesh g = fixtures::grid(2, 1, 1);
    const HexTopology t = hex_topology(g);
    const auto own = face_owners(t);
    REQUIRE(own.size() == t.faces.size());
    long boundary = 0;
    for (size_t f = 0; f < t.faces.size(); ++f) {
        if (!t.faces[f].boundary()) {
            CHECK(own[f] == std::pair(-1, -1));  // the face between the two cubes
            continue;
        }
        ++boundary;
        CHECK(t.hex_faces[own[f].first][own[f].second] == static_cast<int>(f));
    }
    CHECK(boundary == 10);
}

TEST_CASE("boundary_features: a box has 6 patches, 12 curves and 8 corners", "[boundary_features]") {
    HexMesh g = fixtures::grid(2, 3, 4);
    const BoundaryFeatures f(g);
    CHECK(f.feature_angle() == 30);
    CHECK(f.patches() == 6);
    CHECK(f.curves() == 12);
    CHECK(f.curve_edges() == 4 * (2 + 3 + 4));
    CHECK(f.corners() == 8);
    CHECK(f.diagonal() == Approx(std::sqrt(29.0)));
    f.label(g);
    REQUIRE(g.face_patch.size() == g.hexes.size());
    const auto c = f.constraints(g);
    long count[4] = {0, 0, 0, 0};
    for (size_t v = 0; v < g.points.size(); ++v) {
        ++count[static_cast<int>(c[v].kind)];
        // The kind follows from the planes the vertex is on.
        const int k = planes(g.points[v], 2, 3, 4);
        CHECK(static_cast<int>(c[v].kind) == k);
        if (c[v].kind == Kind::corner) CHECK(c[v].at == g.points[v]);
    }
    CHECK(count[0] == 1 * 2 * 3);                          // interior
    CHECK(count[1] == 2 * (1 * 2 + 1 * 3 + 2 * 3));        // face interiors
    CHECK(count[2] == 4 * (1 + 2 + 3));                    // edge interiors
    CHECK(count[3] == 8);
    // Projections: onto the face, along the edge, to the corner.
    const int face = 1 + 3 * (1 + 4 * 0);  // (1, 1, 0) on the bottom
    CHECK(c[face].kind == Kind::surface);
    CHECK(f.project(c[face], {1.5, 2.5, -3}) == V3{1.5, 2.5, 0});
    const int edge = 1;  // (1, 0, 0) on the edge y = z = 0
    CHECK(c[edge].kind == Kind::curve);
    CHECK(f.project(c[edge], {1.25, 0.5, 0.5}) == V3{1.25, 0, 0});
    CHECK(f.project(c[0], {0.3, 0.3, 0.3}) == V3{0, 0, 0});
    CHECK(f.project(c[1 + 3 * (1 + 4 * 1)], {7, 7, 7}) == V3{7, 7, 7});  // interior: free
}

TEST_CASE("boundary_features: a flat boundary has no feature, a 30-degree fold is one", "[boundary_features]") {
    HexMesh g = fixtures::grid(2, 1, 1);
    // Fold the top along x = 1: raise its x = 2 end by tan(29) or tan(31).
    auto fold = [&](double degrees) {
        HexMesh m = g;
        for (auto& p : m.points)
            if (p[0] == 2 && p[2] == 1) p[2] += std::tan(degrees * M_PI / 180);
        return m;
    };
    const HexMesh below = fold(29), above = fold(31);
    const auto tb = hex_topology(below), ta = hex_topology(above);
    long nb = 0, na = 0;
    for (char x : feature_edges(below, tb, 30)) nb += x;
    for (char x : feature_edges(above, ta, 30)) na += x;
    CHECK(nb == 4 * (2 + 1 + 1));  // the box's edges only
    CHECK(na == nb + 1);           // and the fold
    CHECK(BoundaryFeatures(above).patches() == 7);
    CHECK_THROWS_WITH(BoundaryFeatures(g, 0), Catch::Contains("outside (0, 180)"));
    CHECK_THROWS_WITH(BoundaryFeatures(HexMesh{}), Catch::Contains("no boundary face"));
    HexMesh other = fixtures::grid(1, 1, 1);
    CHECK_THROWS_WITH(BoundaryFeatures(g).label(other), Catch::Contains("the mesh has 1 hexes, the reference 2"));
    CHECK_THROWS_WITH(BoundaryFeatures(g).constraints(other), Catch::Contains("carry no patch labels"));
}

TEST_CASE("boundary_features: an inflated sheet's new boundary faces inherit their patches, its copies stay on the box", "[boundary_features][sheet]") {
    // The plane x = 1 of a 2 x 2 x 2 grid, inflated with the box kept.
    HexMesh g = fixtures::grid(2, 2, 2);
    const BoundaryFeatures f(g);
    f.label(g);
    const HexTopology t = hex_topology(g);
    std::vector<int> sheet;
    for (size_t i = 0; i < t.faces.size(); ++i) {
        bool on = !t.faces[i].boundary();
        for (int v : t.faces[i].v) on = on && g.points[v][0] == 1;
        if (on) sheet.push_back(static_cast<int>(i));
    }
    REQUIRE(sheet.size() == 4);
    const Inflated r = inflate_sheet(g, t, sheet, false, 1, &f);
    REQUIRE(r.ok);
    const HexMesh& m = r.mesh;
    REQUIRE(m.hexes.size() == 12);
    REQUIRE(m.face_patch.size() == 12);
    // Every boundary face of a new hex has its box face's patch: the one of
    // an old boundary face in the same plane.
    const HexTopology ot = hex_topology(m);
    for (size_t h = 8; h < 12; ++h)
        for (int lf = 0; lf < 6; ++lf) {
            const auto& face = ot.faces[ot.hex_faces[h][lf]];
            if (!face.boundary()) {
                CHECK(m.face_patch[h][lf] == -1);
                continue;
            }
            REQUIRE(m.face_patch[h][lf] >= 0);
            int axis = -1;  // the plane the face lies in
            for (int j = 0; j < 3; ++j) {
                bool same = true;
                for (int v : face.v) same = same && m.points[v][j] == m.points[face.v[0]][j];
                if (same) axis = j;
            }
            REQUIRE(axis >= 0);
            bool found = false;
            for (size_t k = 0; k < 8; ++k)
                for (int lk = 0; lk < 6; ++lk) {
                    const auto& old = ot.faces[ot.hex_faces[k][lk]];
                    bool in = old.boundary();
                    for (int v : old.v) in = in && m.points[v][axis] == m.points[face.v[0]][axis];
                    if (in) found = found || m.face_patch[k][lk] == m.face_patch[h][lf];
                }
            CHECK(found);
        }
    // The copies slid along the box: on its faces, edges and corners only.
    int corners = 0;
    for (size_t v = 0; v < m.points.size(); ++v) {
        if (!ot.boundary_vertex[v]) continue;
        const int k = planes(m.points[v], 2, 2, 2);
        CHECK(k >= 1);
        corners += k == 3;
    }
    CHECK(corners == 8);
}
