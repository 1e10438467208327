// Pulling a moved boundary back onto the input's surface, in stages.
#include <catch2/catch.hpp>

#include <cmath>

#include "boundary_pullback.h"
#include "error.h"
#include "fixtures.h"
#include "hex_topology.h"

using namespace hexnode;

namespace {
/// The 3 x 3 x 3 grid with its top face domed: the four vertices inside
/// the face z = 3 raised by `lift`, and the four interior vertices below
/// them by lift / 2 (as a free-boundary optimisation leaves a bulge).
HexMesh domed(double lift) {
    HexMesh g = fixtures::grid(3, 3, 3);
    for (auto& p : g.points) {
        const bool inner = p[0] > 0 && p[0] < 3 && p[1] > 0 && p[1] < 3;
        if (inner && p[2] == 3) p[2] += lift;
        else if (inner && p[2] == 2) p[2] += lift / 2;
    }
    return g;
}
}  // namespace

TEST_CASE("boundary_pullback: a domed face goes back onto the cube", "[boundary_pullback]") {
    const BoundarySurface cube(fixtures::grid(3, 3, 3));
    HexMesh m = domed(0.9);
    const HexTopology t = hex_topology(m);
    PullbackOptions o;
    o.stages = 4;
    const PullbackResult r = pull_back_boundary(m, cube, o);
    CHECK(r.complete);
    CHECK(r.stopped.empty());
    CHECK(r.stages_done == 4);
    CHECK(r.distance_before == Approx(0.9 / std::sqrt(27.0)));
    CHECK(r.distance_after < 1e-6);
    CHECK(r.min_before < 0.9);
    CHECK(r.min_after > 0.95);  // near the unit grid again (the last stage keeps the boundary where the slides left it)
    for (size_t v = 0; v < m.points.size(); ++v)
        if (t.boundary_vertex[v]) CHECK(cube.distance(m.points[v]) < 1e-6 * std::sqrt(27.0));
}

TEST_CASE("boundary_pullback: a surface that the mesh cannot follow stops it, valid, as far as it got", "[boundary_pullback]") {
    // The 3 x 3 x 3 grid pulled onto the surface of the 3 x 3 x 1 slab: the
    // vertices of its sides above z = 1 have their closest points on the
    // slab's top edges, several on one point, so the full move collapses
    // hexes. Stage 1 of 2 moves every boundary vertex half way (a box
    // still, as good as the grid); stage 2 fails and the pull-back stops
    // there, with the mesh of stage 1.
    const BoundarySurface slab(fixtures::grid(3, 3, 1));
    HexMesh m = fixtures::grid(3, 3, 3);
    PullbackOptions o;
    o.stages = 2;
    o.halvings = 0;
    const PullbackResult r = pull_back_boundary(m, slab, o);
    CHECK_FALSE(r.complete);
    CHECK(r.stages_done == 1);
    CHECK(r.stopped.rfind("stage 2 inverted a hex, with its move halved 0 times too", 0) == 0);
    CHECK(r.distance_before == Approx(2 / std::sqrt(19.0)));  // the top, z = 3, to the slab's top, z = 1, over its diagonal
    CHECK(r.distance_after == Approx(r.distance_before / 2));
    CHECK(r.min_after > 0.99);
    // A halving saves the last stage: half its move (three quarters of the way in all).
    HexMesh h = fixtures::grid(3, 3, 3);
    o.halvings = 1;
    const PullbackResult q = pull_back_boundary(h, slab, o);
    CHECK_FALSE(q.complete);
    CHECK(q.stages_done == 2);
    CHECK(q.stopped == "the last stage's full move inverted a hex; half of it did not");
    CHECK(q.distance_after == Approx(r.distance_before / 4));
}

TEST_CASE("boundary_pullback: bad options and an inverted start are rejected", "[boundary_pullback][errors]") {
    const BoundarySurface cube(fixtures::grid(3, 3, 3));
    HexMesh m = domed(0.5);
    PullbackOptions o;
    o.stages = 0;
    CHECK_THROWS_WITH(pull_back_boundary(m, cube, o), Catch::Contains("PullbackOptions::stages = 0 outside 1..100"));
    o.stages = 3, o.halvings = 11;
    CHECK_THROWS_WITH(pull_back_boundary(m, cube, o), Catch::Contains("PullbackOptions::halvings = 11 outside 0..10"));
    o.halvings = 2;
    HexMesh bad = fixtures::grid(2, 2, 2);
    bad.points[13][2] = -5;  // the centre vertex (1, 1, 1) pushed through the bottom
    CHECK_THROWS_WITH(pull_back_boundary(bad, cube, o), Catch::Contains("inverted hex"));
}
