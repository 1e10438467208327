// The boundary surface of a hex mesh and its closest points.
#include <catch2/catch.hpp>

#include <cmath>

#include "boundary_surface.h"
#include "error.h"
#include "fixtures.h"

using namespace hexnode;
using vec3::V3;

TEST_CASE("boundary_surface: closest points of a triangle, by region", "[boundary_surface]") {
    const V3 a{0, 0, 0}, b{2, 0, 0}, c{0, 2, 0};
    CHECK(closest_point_on_triangle({0.5, 0.5, 3}, a, b, c) == V3{0.5, 0.5, 0});  // inside: straight down
    CHECK(closest_point_on_triangle({-1, -1, 1}, a, b, c) == a);                  // the corners' regions
    CHECK(closest_point_on_triangle({3, -1, 0}, a, b, c) == b);
    CHECK(closest_point_on_triangle({-1, 3, 0}, a, b, c) == c);
    CHECK(closest_point_on_triangle({1, -2, 0}, a, b, c) == V3{1, 0, 0});  // the edges' regions
    CHECK(closest_point_on_triangle({-2, 1, 5}, a, b, c) == V3{0, 1, 0});
    const V3 e = closest_point_on_triangle({2, 2, 0}, a, b, c);  // beyond the hypotenuse
    CHECK(e[0] == Approx(1));
    CHECK(e[1] == Approx(1));
    const V3 d = closest_point_on_triangle({1, 1, 1}, a, b, b);  // degenerate: a segment
    CHECK(d[0] == Approx(1));
    CHECK(d[1] == Approx(0));
}

TEST_CASE("boundary_surface: the surface of a grid, and what it keeps", "[boundary_surface]") {
    HexMesh g = fixtures::grid(2, 3, 4);  // the box [0,2] x [0,3] x [0,4]
    const BoundarySurface s(g);
    CHECK(s.triangles() == 2 * 2 * (2 * 3 + 2 * 4 + 3 * 4));  // two per boundary quad
    CHECK(s.diagonal() == Approx(std::sqrt(29.0)));
    CHECK(s.distance({1, 1.5, 2}) == Approx(1));   // the centre: 1 from the faces x = 0 and x = 2
    CHECK(s.distance({1, 1.5, 7}) == Approx(3));   // above the top face
    CHECK(s.distance({3, 4, 5}) == Approx(std::sqrt(3.0)));  // off the corner (2, 3, 4)
    const V3 c = s.closest({0.5, 1, 9});
    CHECK(c[0] == Approx(0.5));
    CHECK(c[1] == Approx(1));
    CHECK(c[2] == Approx(4));
    CHECK(s.farthest(g) == 0);
    HexMesh lifted = g;  // the top raised by 1, the face vertex (1, 1, 0) pushed 0.5 down
    for (auto& p : lifted.points)
        if (p[2] == 4) p[2] = 5;
    lifted.points[1 + 3 * 1][2] = -0.5;
    CHECK(s.farthest(lifted) == Approx(1 / std::sqrt(29.0)));
    CHECK(s.farthest(HexMesh{}) == 0);
    for (auto& p : g.points) p[2] += 10;  // the copy stays where the mesh was
    CHECK(s.distance({1, 1.5, 7}) == Approx(3));
    HexMesh none;
    CHECK_THROWS_AS(BoundarySurface(none), InputError);
}
