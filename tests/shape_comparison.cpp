// Two meshes' boundaries compared both ways, with known answers.
#include <catch2/catch.hpp>

#include <cmath>

#include "error.h"
#include "fixtures.h"
#include "shape_comparison.h"

using namespace hexnode;

TEST_CASE("shape_comparison: a box and the box in its corner, both ways", "[shape_comparison]") {
    const HexMesh a = fixtures::grid(2, 2, 2);  // [0,2]^3
    const HexMesh b = fixtures::grid(1, 1, 1);  // [0,1]^3
    const ShapeComparison c = compare_shapes(a, b);
    CHECK(c.diagonal == Approx(std::sqrt(12.0)));
    // a's corner (2,2,2) is sqrt(3) from b's (1,1,1); b's corner (1,1,1) is
    // 1 from a's faces x, y, z = 2.
    CHECK(c.a_to_b == Approx(std::sqrt(3.0) / std::sqrt(12.0)));
    CHECK(c.b_to_a == Approx(1 / std::sqrt(12.0)));
    CHECK(c.hausdorff() == Approx(0.5));
    // Features: a's 24 edge midpoints, of which the three at the origin lie
    // on b's edges; b's 12, of which the same three lie on a's.
    CHECK(c.a_features == 24);
    CHECK(c.a_features_kept == 3);
    CHECK(c.b_features == 12);
    CHECK(c.b_features_kept == 3);
    const ShapeComparison same = compare_shapes(a, a);
    CHECK(same.a_to_b < 1e-15);  // triangle centroids: rounding only
    CHECK(same.b_to_a < 1e-15);
    CHECK(same.a_features_kept == 24);
    CHECK_THROWS_WITH(compare_shapes(a, b, 200), Catch::Contains("outside (0, 180)"));
    CHECK_THROWS_WITH(compare_shapes(a, b, 30, 2), Catch::Contains("outside 0..1"));
    CHECK_THROWS_WITH(compare_shapes(a, HexMesh{}), Catch::Contains("no boundary face"));
}
