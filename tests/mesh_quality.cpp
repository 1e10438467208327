#include <catch2/catch.hpp>

#include <cmath>

#include "error.h"
#include "fixtures.h"
#include "mesh_quality.h"

using namespace hexnode;

TEST_CASE("mesh_quality: a cube, a sheared hex, a mirrored hex", "[mesh_quality]") {
    HexMesh cube = fixtures::grid(1, 1, 1);
    CHECK(hex_quality(cube, 0, QualityMetric::corners) == Approx(1.0));
    CHECK(hex_quality(cube, 0, QualityMetric::verdict) == Approx(1.0));
    // The top face moved by s along x: every corner's frame has determinant
    // 1 and edge lengths 1, 1, sqrt(1 + s^2), and so has the centre's.
    for (double s : {0.5, 1.0, 2.0}) {
        HexMesh sh = cube;
        for (int c = 4; c < 8; ++c) sh.points[sh.hexes[0][c]][0] += s;
        CHECK(hex_quality(sh, 0, QualityMetric::corners) == Approx(1 / std::sqrt(1 + s * s)));
        CHECK(hex_quality(sh, 0, QualityMetric::verdict) == Approx(1 / std::sqrt(1 + s * s)));
    }
    // A tapered hex: the top face shrunk to half about its centre. At a
    // bottom corner the vertical edge leans in by 1/4 in x and y.
    HexMesh tap = cube;
    for (int c = 4; c < 8; ++c)
        for (int j = 0; j < 2; ++j) tap.points[tap.hexes[0][c]][j] = 0.5 + (tap.points[tap.hexes[0][c]][j] - 0.5) / 2;
    CHECK(corner_scaled_jacobian(tap, 0, 0) == Approx(1 / std::sqrt(1 + 2 * 0.0625)));
    // Mirrored corner order: inverted.
    HexMesh mir = cube;
    auto& h = mir.hexes[0];
    h = {h[4], h[5], h[6], h[7], h[0], h[1], h[2], h[3]};
    CHECK(hex_quality(mir, 0, QualityMetric::corners) == Approx(-1.0));
    // The minimum over all hexes: a 2 x 1 x 1 grid whose second hex has its
    // far top edge moved by 1 along y (the first stays a cube); no hexes at
    // all give 1.
    HexMesh two = fixtures::grid(2, 1, 1);
    for (int c = 4; c < 8; ++c)
        if (two.points[two.hexes[1][c]][0] > 1.5) two.points[two.hexes[1][c]][1] += 1;
    CHECK(min_scaled_jacobian(two) == Approx(min_scaled_jacobian(two, {0, 1})));
    CHECK(min_scaled_jacobian(two) == Approx(hex_scaled_jacobian(two, 1)));
    CHECK(min_scaled_jacobian(two) < 0.99);
    CHECK(min_scaled_jacobian(HexMesh{}) == 1.0);
}

TEST_CASE("mesh_quality: the report, and a mesh inverted as a whole", "[mesh_quality]") {
    HexMesh g = fixtures::grid(2, 1, 1);
    for (int c = 4; c < 8; ++c) g.points[g.hexes[1][c]][0] += 0;  // unchanged
    g.points[g.hexes[1][6]][2] = 1.5;                                // one corner raised: hex 1 worse
    auto r = quality_report(g, QualityMetric::corners, 1);
    CHECK(r.hexes == 2);
    CHECK_FALSE(r.flipped);
    CHECK(r.inverted == 0);
    REQUIRE(r.worst.size() == 1);
    CHECK(r.worst[0].hex == 1);
    CHECK(r.histogram[9] == 1);  // the cube
    CHECK(r.min == Approx(r.per_hex[1]));
    CHECK(r.mean == Approx((1 + r.per_hex[1]) / 2));
    HexMesh m = fixtures::grid(2, 2, 1);
    for (auto& h : m.hexes) h = {h[4], h[5], h[6], h[7], h[0], h[1], h[2], h[3]};
    auto f = quality_report(m, QualityMetric::corners);
    CHECK(f.flipped);
    CHECK(f.min == Approx(1.0));
    CHECK(f.inverted == 0);
    HexMesh empty;
    CHECK_THROWS_AS(quality_report(empty, QualityMetric::corners), InputError);
}
