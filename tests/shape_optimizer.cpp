// Optimising with the boundary held on the input's shape.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "boundary_features.h"
#include "error.h"
#include "fixtures.h"
#include "hex_topology.h"
#include "mesh_quality.h"
#include "shape_comparison.h"
#include "shape_optimizer.h"

using namespace hexnode;

TEST_CASE("shape_optimizer: a shaken grid comes back, its boundary on the box", "[shape_optimizer]") {
    const HexMesh box = fixtures::grid(3, 3, 3);
    const BoundaryFeatures f(box);
    HexMesh m = box;
    f.label(m);
    // Shake every vertex by up to 0.3 along the coordinates it may move in
    // (interior: all three; faces: two; edges: one; corners: none).
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> d(-0.3, 0.3);
    for (auto& p : m.points)
        for (int j = 0; j < 3; ++j)
            if (p[j] != 0 && p[j] != 3) p[j] += d(rng);
    const double shaken = min_scaled_jacobian(m);
    REQUIRE(shaken < 0.8);
    const ShapeOptimizeResult r = optimize_keeping_shape(m, f);
    CHECK(r.before == Approx(shaken));
    CHECK(r.after == Approx(min_scaled_jacobian(m)));
    CHECK(r.after > 0.97);
    CHECK(r.corners_fixed == 8);
    CHECK(r.curve_vertices == 12 * 2);
    CHECK(r.surface_vertices == 6 * 4);
    // Every boundary vertex on the box: on as many planes as before.
    const HexTopology t = hex_topology(m);
    for (size_t v = 0; v < m.points.size(); ++v) {
        int was = 0, is = 0;
        for (int j = 0; j < 3; ++j) {
            was += box.points[v][j] == 0 || box.points[v][j] == 3;
            is += m.points[v][j] == 0 || m.points[v][j] == 3;
        }
        CHECK(is == was);
        if (!t.boundary_vertex[v]) CHECK(is == 0);
    }
}

namespace {
/// A roof, 5 x 3 x 1 hexes: x in 0..5, y at 0, 0.5, 1, 2 (the ridge at y =
/// 1), the floor at z = 0, the roof rising from the eaves at z = 1 by
/// 10 degrees to y = 0.5, by 20 degrees to the ridge, and falling by 11
/// degrees beyond it: one patch each side of the ridge (the fold at y = 0.5
/// is 10 degrees), the ridge a feature curve of 31 degrees. The gables
/// lean out by 0.6 at the top, so that the end hexes, at pinned corners,
/// are the worst, and the middle ones may change.
HexMesh roof() {
    HexMesh m = fixtures::grid(5, 3, 1);
    const double ys[] = {0, 0.5, 1, 2}, rad = M_PI / 180;
    auto top = [&](double y) {
        return y <= 0.5 ? 1 + y * std::tan(10 * rad)
             : y <= 1   ? 1 + 0.5 * std::tan(10 * rad) + (y - 0.5) * std::tan(20 * rad)
                        : 1 + 0.5 * std::tan(10 * rad) + 0.5 * std::tan(20 * rad) - (y - 1) * std::tan(11 * rad);
    };
    for (auto& p : m.points) {
        p[1] = ys[static_cast<int>(std::lround(p[1]))];
        if (p[2] > 0.5) p[2] = top(p[1]), p[0] += p[0] == 0 ? -0.6 : p[0] == 5 ? 0.6 : 0;
    }
    return m;
}

/// The edge a-b of m as the angle in degrees between the normals of its two
/// boundary quads (-1: no such boundary edge).
double edge_angle(const HexMesh& m, int a, int b) {
    const HexTopology t = hex_topology(m);
    for (size_t e = 0; e < t.edges.size(); ++e) {
        if (t.edges[e].a != std::min(a, b) || t.edges[e].b != std::max(a, b)) continue;
        const auto two = boundary_faces_at(t, static_cast<int>(e));
        return two[0] < 0 ? -1 : std::acos(quads_cosine(m, t.faces[two[0]].v, t.faces[two[1]].v)) * 180 / M_PI;
    }
    return -1;
}

/// The vertex of the roof at (x, y, top).
int roof_vertex(const HexMesh& roof, double x, double y) {
    for (size_t v = 0; v < roof.points.size(); ++v)
        if (roof.points[v][0] == x && roof.points[v][1] == y && roof.points[v][2] > 0.5) return static_cast<int>(v);
    return -1;
}
}  // namespace

TEST_CASE("shape_optimizer: a feature-curve edge tilted below the angle is opened again, the minimum kept", "[shape_optimizer]") {
    const HexMesh reference = roof();
    const BoundaryFeatures f(reference);
    CHECK(f.patches() == 7);  // the floor, the two gables, the two walls and each side of the roof
    // The ridge's middle edge, between x = 2 and 3.
    const int r1 = roof_vertex(reference, 2, 1), r2 = roof_vertex(reference, 3, 1);
    CHECK(edge_angle(reference, r1, r2) == Approx(31));
    // The fold's roof vertices between the gables slid down the roof's
    // lower facet to y = 0.2, as a sheet's placement slides a copy: the
    // ridge's quad on that side then spans both facets, 16.4 degrees
    // steep, and the ridge meets at 27.4 degrees.
    HexMesh tilted = reference;
    f.label(tilted);
    for (auto& p : tilted.points)
        if (p[1] == 0.5 && p[2] > 0.5 && p[0] > 0.5 && p[0] < 4.5) p[1] = 0.2, p[2] = 1 + 0.2 * std::tan(10 * M_PI / 180);
    REQUIRE(edge_angle(tilted, r1, r2) == Approx(27.4).margin(0.05));
    ShapeOptimizeOptions off;
    off.restore = false;
    HexMesh left = tilted, opened = tilted;
    const ShapeOptimizeResult a = optimize_keeping_shape(left, f, off), b = optimize_keeping_shape(opened, f);
    CHECK(a.edges_restored == 0);
    CHECK(edge_angle(left, r1, r2) < 30);
    CHECK(b.edges_restored == 3);  // the ridge's edges from x = 1 to 4 (27.7 degrees without)
    CHECK(edge_angle(opened, r1, r2) >= 30.5);  // 31: the fold's vertices back on the fold
    CHECK(b.after == a.after);                      // the same rounds
    CHECK(min_scaled_jacobian(opened) >= b.after);  // and no hex below their minimum after the restoration
}

TEST_CASE("shape_optimizer: the boundary comes back towards the reference samples it left, the minimum kept", "[shape_optimizer]") {
    // A 4 x 2 x 1 block whose top bends up by 20 degrees at x = 2 (one
    // patch: less than the feature angle), its gables leaning out by 1.2 at
    // the top (the end hexes, at pinned corners, are the worst). The top's
    // middle vertex on the bend slid to x = 1.4 along the flat part, as a
    // sheet's placement slides a copy: the top's faces then cut the bend,
    // 1.9% of the diagonal below the reference's vertex there, and the
    // vertex search alone leaves it so.
    HexMesh reference = fixtures::grid(4, 2, 1);
    for (auto& p : reference.points)
        if (p[2] > 0.5) p[2] = 1 + std::max(0.0, p[0] - 2) * std::tan(20 * M_PI / 180), p[0] += p[0] == 0 ? -1.2 : p[0] == 4 ? 1.2 : 0;
    const BoundaryFeatures f(reference);
    CHECK(f.patches() == 6);
    HexMesh slid = reference;
    f.label(slid);
    for (auto& p : slid.points)
        if (p[0] == 2 && p[1] == 1 && p[2] > 0.5) p[0] = 1.4;
    const double off = compare_shapes(reference, slid).a_to_b;  // from the reference's samples to the mesh
    REQUIRE(off == Approx(0.0191).margin(0.0005));
    ShapeOptimizeOptions no;
    no.restore = false;
    HexMesh left = slid, covered = slid;
    const ShapeOptimizeResult a = optimize_keeping_shape(left, f, no), b = optimize_keeping_shape(covered, f);
    CHECK(a.cover_steps == 0);
    CHECK(compare_shapes(reference, left).a_to_b == Approx(off));
    CHECK(b.cover_steps > 0);
    // Nearer by a third or more (1.2% measured): each step moves one
    // vertex and keeps its hexes at the minimum, so the bend's other faces
    // hold it back.
    CHECK(compare_shapes(reference, covered).a_to_b < 0.67 * off);
    CHECK(b.after == a.after);
    CHECK(min_scaled_jacobian(covered) >= b.after);
}

TEST_CASE("shape_optimizer: a folded grid is untangled first, its boundary on the box", "[shape_optimizer]") {
    // The 4 x 4 x 4 grid with its interior mirrored in x and the inner
    // vertices of its faces mirrored within them (tests/untangler.cpp):
    // min SJ -1, and no vertex search alone unfolds it.
    const HexMesh box = fixtures::grid(4, 4, 4);
    const BoundaryFeatures f(box);
    HexMesh m = box;
    f.label(m);
    for (auto& p : m.points) {
        int on = 0, axis = -1;
        for (int j = 0; j < 3; ++j)
            if (p[j] == 0 || p[j] == 4) ++on, axis = j;
        if (on == 0) p[0] = 4 - p[0];
        if (on == 1) p[axis == 0 ? 1 : 0] = 4 - p[axis == 0 ? 1 : 0];
    }
    REQUIRE(min_scaled_jacobian(m) == Approx(-1));
    const ShapeOptimizeResult r = optimize_keeping_shape(m, f);
    CHECK(r.untangled);
    CHECK(r.before == Approx(-1));
    CHECK(r.after > 0.97);
    CHECK(r.after == Approx(min_scaled_jacobian(m)));
    for (size_t v = 0; v < m.points.size(); ++v) {
        int was = 0, is = 0;
        for (int j = 0; j < 3; ++j) {
            was += box.points[v][j] == 0 || box.points[v][j] == 4;
            is += std::abs(m.points[v][j]) < 1e-9 || std::abs(m.points[v][j] - 4) < 1e-9;
        }
        INFO("vertex " << v);
        CHECK(is == was);
    }
}

TEST_CASE("shape_optimizer: bad options and an unlabelled mesh are named", "[shape_optimizer][errors]") {
    HexMesh g = fixtures::grid(1, 1, 1);
    const BoundaryFeatures f(g);
    CHECK_THROWS_WITH(optimize_keeping_shape(g, f), Catch::Contains("carry no patch labels"));
    f.label(g);
    ShapeOptimizeOptions o;
    o.rounds = 0;
    CHECK_THROWS_WITH(optimize_keeping_shape(g, f, o), Catch::Contains("rounds = 0 outside 1..100"));
    o.rounds = 1, o.sweeps = 0;
    CHECK_THROWS_WITH(optimize_keeping_shape(g, f, o), Catch::Contains("sweeps = 0 outside 1..1000"));
    HexMesh empty;
    CHECK_THROWS_WITH(optimize_keeping_shape(empty, f), Catch::Contains("no hexes"));
}
