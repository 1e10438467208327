#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include "error.h"
#include "fixtures.h"
#include "mesh_quality.h"
#include "untangler.h"

using namespace hexnode;

namespace {
std::vector<int> all_hexes(const HexMesh& m) {
    std::vector<int> h(m.hexes.size());
    for (size_t i = 0; i < h.size(); ++i) h[i] = static_cast<int>(i);
    return h;
}
}  // namespace

TEST_CASE("untangler: a vertex pushed through its neighbour comes back, the rest kept", "[untangler]") {
    // The interior vertex (1, 1, 1) of a 3 x 3 x 3 grid (index 21) moved 1.3
    // along x, past (2, 1, 1): eight hexes have inverted corners, the worst
    // at -1, where the scaled Jacobian has no slope.
    HexMesh g = fixtures::grid(3, 3, 3);
    g.points[21][0] += 1.3;
    const HexMesh before = g;
    const double start = min_scaled_jacobian(g);
    CHECK(start == Approx(-1));
    auto r = untangle(g, {21}, all_hexes(g));
    CHECK(r.ok);
    CHECK(r.before == Approx(start));
    CHECK(r.after == Approx(min_scaled_jacobian(g)));
    CHECK(r.after > 0);
    CHECK(r.evaluations > 1);
    for (size_t v = 0; v < g.points.size(); ++v)
        if (v != 21) CHECK(g.points[v] == before.points[v]);
    CHECK(g.points[21][0] > 0);
    CHECK(g.points[21][0] < 2);  // between its neighbours again
}

TEST_CASE("untangler: what cannot move stays, and nothing gets worse", "[untangler]") {
    HexMesh g = fixtures::grid(2, 2, 2);
    g.points[13][2] -= 1.5;  // the centre (1, 1, 1) pushed through (1, 1, 0)
    const HexMesh before = g;
    // Only a corner of the grid may move: it cannot help, so nothing changes.
    auto r = untangle(g, {0}, all_hexes(g));
    CHECK_FALSE(r.ok);
    CHECK(r.after == r.before);
    CHECK(g.points == before.points);
    // Nothing to do: an untangled mesh is left as it is, without evaluations.
    HexMesh h = fixtures::grid(2, 2, 2);
    auto q = untangle(h, {13}, all_hexes(h));
    CHECK(q.ok);
    CHECK(q.evaluations == 0);
    CHECK(q.after == Approx(1));
    // Bad input.
    CHECK_THROWS_WITH(untangle(g, {27}, all_hexes(g)), Catch::Contains("vertex 27 out of range (the mesh has 27)"));
    CHECK_THROWS_WITH(untangle(g, {13}, {8}), Catch::Contains("hex 8 out of range (the mesh has 8)"));
    UntangleOptions o;
    o.target = 0;
    CHECK_THROWS_WITH(untangle(g, {13}, all_hexes(g), o), Catch::Contains("target must lie in (0, 1]"));
}

TEST_CASE("untangler: the analytic gradient matches central differences", "[untangler]") {
    HexMesh g = fixtures::grid(2, 2, 2);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> d(-0.6, 0.6);
    for (auto& p : g.points)
        for (double& x : p) x += d(rng);
    const std::vector<int> movable{4, 10, 12, 13, 14, 16, 22};
    // At a target of 1 most corners are below their target, so most terms count.
    std::vector<double> grad, unused;
    const double f = untangling_objective(g, g, movable, all_hexes(g), 1.0, grad);
    CHECK(f > 1);
    const double h = 1e-6;
    double worst = 0;
    for (size_t v = 0; v < g.points.size(); ++v)
        for (int j = 0; j < 3; ++j) {
            if (std::find(movable.begin(), movable.end(), static_cast<int>(v)) == movable.end()) {
                CHECK(grad[3 * v + j] == 0);
                continue;
            }
            HexMesh a = g, b = g;
            a.points[v][j] += h;
            b.points[v][j] -= h;
            const double fd = (untangling_objective(g, a, movable, all_hexes(g), 1.0, unused) -
                               untangling_objective(g, b, movable, all_hexes(g), 1.0, unused)) / (2 * h);
            worst = std::max(worst, std::abs(fd - grad[3 * v + j]));
        }
    CHECK(worst < 1e-5);
    HexMesh other = g;
    other.hexes.pop_back();
    CHECK_THROWS_WITH(untangling_objective(g, other, movable, all_hexes(g), 1.0, unused), Catch::Contains("differ in connectivity"));
}
