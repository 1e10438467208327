#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <random>

#include "error.h"
#include "fixtures.h"
#include "hex_topology.h"
#include "local_mesh.h"
#include "mesh_optimizer.h"
#include "mesh_quality.h"

using namespace hexnode;

namespace {
/// The largest gap between `gradient` and central differences (h = 1e-6)
/// of f around the positions of `at`, over every vertex coordinate.
double worst_difference(const HexMesh& at, const std::vector<double>& gradient, const std::function<double(const HexMesh&)>& f) {
    const double h = 1e-6;
    double worst = 0;
    for (size_t v = 0; v < at.points.size(); ++v)
        for (int j = 0; j < 3; ++j) {
            HexMesh a = at, b = at;
            a.points[v][j] += h;
            b.points[v][j] -= h;
            worst = std::max(worst, std::abs((f(a) - f(b)) / (2 * h) - gradient[3 * v + j]));
        }
    return worst;
}
}  // namespace

TEST_CASE("mesh_optimizer: the paper's bounds are reached, never exceeded", "[mesh_optimizer]") {
    // Any mesh with a (4,0,0) node has min SJ <= 4 / (3 sqrt 3) = 0.7698;
    // with a (0,0,12) node <= 0.7608 (the paper's Table 1).
    const double b400 = 4 / (3 * std::sqrt(3.0));
    HexMesh tet = local_mesh(fixtures::from(fixtures::tetrahedron()));
    auto r = optimize_mesh(tet, {});
    CHECK(r.after == Approx(b400).margin(0.001));
    CHECK(r.after <= b400 + 1e-9);
    CHECK(min_scaled_jacobian(tet) == Approx(r.after));
    HexMesh ico = local_mesh(fixtures::from(fixtures::gyroelongated_bipyramid(5)));
    auto q = optimize_mesh(ico, {});
    CHECK(q.after == Approx(0.7608).margin(0.001));
    CHECK(q.after <= 0.7609);
}

TEST_CASE("mesh_optimizer: regular meshes go back to cubes", "[mesh_optimizer]") {
    // The octahedron's eight cubes, as local_mesh places them, with every
    // point but the centre pushed off along a fixed pattern.
    HexMesh oct = local_mesh(fixtures::from(fixtures::bipyramid(4)));
    for (size_t i = 1; i < oct.points.size(); ++i)
        for (int k = 0; k < 3; ++k) oct.points[i][k] += 0.3 * std::sin(3.0 * static_cast<double>(i) + k);
    const double before = min_scaled_jacobian(oct);
    CHECK(before < 0.5);
    auto r = optimize_mesh(oct, {});
    CHECK(r.before == Approx(before));
    CHECK(r.after >= 0.999);
    // A perturbed 3 x 3 x 3 grid.
    HexMesh g = fixtures::grid(3, 3, 3);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> d(-0.2, 0.2);
    for (auto& p : g.points)
        for (double& x : p) x += d(rng);
    auto s = optimize_mesh(g, {});
    CHECK(s.before < 0.9);
    CHECK(s.after >= 0.999);
}

TEST_CASE("mesh_optimizer: a fixed boundary stays, and nothing gets worse", "[mesh_optimizer]") {
    HexMesh g = fixtures::grid(3, 3, 3);
    const auto t = hex_topology(g);
    g.points[21][0] += 0.3;  // the interior vertex (1, 1, 1)
    g.points[0][1] += 0.3;   // a boundary corner
    const HexMesh before = g;
    OptimizeOptions o;
    o.fixed_boundary = true;
    auto r = optimize_mesh(g, o);
    CHECK(r.after >= r.before);
    for (size_t v = 0; v < g.points.size(); ++v)
        if (t.boundary_vertex[v]) CHECK(g.points[v] == before.points[v]);
    CHECK(g.points[21] != before.points[21]);
    CHECK(r.boundary_drift == 0);
    // A free boundary moves, and the result says how far: the largest move
    // of a boundary vertex over the input's bounding box diagonal.
    HexMesh f = before;
    auto q = optimize_mesh(f, {});
    double most = 0;
    const double diag = std::sqrt(27.0);  // the box [0, 3]^3 (corner 0 moved inwards)
    for (size_t v = 0; v < f.points.size(); ++v)
        if (t.boundary_vertex[v])
            most = std::max(most, std::hypot(f.points[v][0] - before.points[v][0], f.points[v][1] - before.points[v][1], f.points[v][2] - before.points[v][2]));
    CHECK(most > 0.01);
    CHECK(q.boundary_drift == Approx(most / diag));
    HexMesh empty;
    CHECK_THROWS_AS(optimize_mesh(empty, {}), InputError);
    o.max_iterations = 0;
    CHECK_THROWS_WITH(optimize_mesh(g, o), Catch::Contains("OptimizeOptions::max_iterations = 0 outside 1..1000000"));
}

TEST_CASE("mesh_optimizer: a sliding boundary stays on its surface, its corners and edges fixed", "[mesh_optimizer]") {
    // The 3 x 3 x 3 grid with the boundary vertex (1, 1, 0), inside the face
    // z = 0, moved 0.3 along x (in that face) and the interior vertex
    // (1, 1, 1) moved 0.3 along y. Sliding, the face vertex goes back in
    // its face; the 32 vertices on the cube's edges and corners (boundary
    // faces 90 degrees apart) stay where they are.
    HexMesh g = fixtures::grid(3, 3, 3);
    const auto t = hex_topology(g);
    const int face_vertex = 5, interior = 21;  // (1, 1, 0) and (1, 1, 1)
    REQUIRE(t.boundary_vertex[face_vertex]);
    REQUIRE_FALSE(t.boundary_vertex[interior]);
    g.points[face_vertex][0] += 0.3;
    g.points[interior][1] += 0.3;
    const HexMesh before = g;
    OptimizeOptions o;
    o.sliding_boundary = true;
    auto r = optimize_mesh(g, o);
    CHECK(r.before < 0.9);
    CHECK(r.after > 0.99);
    CHECK(r.fixed_features == 32);
    auto on_edge = [](const std::array<double, 3>& p) {  // two coordinates at 0 or 3
        int at = 0;
        for (double x : p) at += x == 0 || x == 3;
        return at >= 2;
    };
    double off = 0;  // each boundary vertex's distance from the cube's surface
    for (size_t v = 0; v < g.points.size(); ++v) {
        if (!t.boundary_vertex[v]) continue;
        if (on_edge(before.points[v])) CHECK(g.points[v] == before.points[v]);
        double d = HUGE_VAL;
        for (int j = 0; j < 3; ++j) d = std::min({d, std::abs(g.points[v][j]), std::abs(g.points[v][j] - 3)});
        off = std::max(off, d);
    }
    CHECK(std::abs(g.points[face_vertex][2]) < 1e-3);     // still in its face
    CHECK(std::abs(g.points[face_vertex][0] - 1) < 0.05);  // and back where it belongs
    CHECK(r.surface_distance == Approx(off / std::sqrt(27.0)).margin(1e-12));
    CHECK(r.surface_distance < 1e-3);
    CHECK(r.boundary_drift > 0.2 / std::sqrt(27.0));  // the slide itself
    // A fixed boundary takes precedence: nothing on it moves.
    HexMesh f = before;
    o.fixed_boundary = true;
    auto q = optimize_mesh(f, o);
    for (size_t v = 0; v < f.points.size(); ++v)
        if (t.boundary_vertex[v]) CHECK(f.points[v] == before.points[v]);
    CHECK(q.surface_distance == 0);
}

TEST_CASE("mesh_optimizer: the analytic gradient matches central differences", "[mesh_optimizer]") {
    HexMesh m = local_mesh(fixtures::from(fixtures::insert_in_face(fixtures::bipyramid(3), 0)), false);  // (2,2,2), placed
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> d(-0.05, 0.05);
    for (auto& p : m.points)
        for (double& x : p) x += d(rng);
    for (double p : {5.0, 50.0}) {
        std::vector<double> g, unused;
        const double f = optimizer_objective(m, p, g);
        CHECK(std::isfinite(f));
        // The penalty is measured from the perturbed mesh itself, so it
        // vanishes in both: the difference is that of S_p alone.
        INFO("p = " << p);
        CHECK(worst_difference(m, g, [&](const HexMesh& x) { return optimizer_objective(x, p, unused); }) < 1e-5);
    }
    // Away from the start: the centroid moved, the radius changed and one
    // edge shrank to a tenth, below the collapse guard's threshold.
    HexMesh at = m;
    for (auto& q : at.points) q[0] = 1.1 * q[0] + 0.05;
    at.points[m.hexes[0][1]] = at.points[m.hexes[0][0]];
    for (int j = 0; j < 3; ++j) at.points[m.hexes[0][1]][j] += 0.1 * (m.points[m.hexes[0][1]][j] - m.points[m.hexes[0][0]][j]);
    std::vector<double> g, unused, none;
    const double f_here = optimizer_objective(at, 50.0, none);
    const double f = optimizer_objective(m, at, 50.0, g);
    CHECK(f < f_here - 0.5);  // the guard costs (log 0.4)^2 = 0.84 at a tenth of the length
    CHECK(worst_difference(at, g, [&](const HexMesh& x) { return optimizer_objective(m, x, 50.0, unused); }) < 1e-5);
    HexMesh other = m;
    other.hexes.pop_back();
    CHECK_THROWS_WITH(optimizer_objective(m, other, 50.0, unused), Catch::Contains("differ in connectivity"));
}

TEST_CASE("mesh_optimizer: hexes do not collapse to raise the minimum", "[mesh_optimizer]") {
    // Without the collapse guard the local (0,4,4) mesh "reached" 0.8994 with
    // an edge at 7e-10 of its length; with it, edges keep a tenth or more.
    HexMesh m = local_mesh(fixtures::from(fixtures::snub_disphenoid()), false);  // (0,4,4), placed
    auto r = optimize_mesh(m, {});
    CHECK(r.after >= 0.90);
    CHECK(r.after <= 0.9511);  // the bound of the valence-5 curves at the node
    CHECK(r.shortest_edge_ratio >= 0.1);
}
