#include <catch2/catch.hpp>

#include "error.h"
#include "fixtures.h"
#include "tree_order.h"

using namespace hexnode;

TEST_CASE("tree_order: leaf bounds, with valence 3 and 6 tied exactly", "[tree_order]") {
    CHECK(leaf_quality(4) == 1.0);
    CHECK(leaf_quality(5) == Approx(0.9510565163));
    CHECK(leaf_quality(3) == leaf_quality(6));  // sin(2 pi/3) = sin(pi/3), bit for bit
    CHECK(leaf_quality(3) == Approx(0.8660254038));
    CHECK(leaf_quality(7) == Approx(0.7818314825));
    CHECK(leaf_quality(8) == Approx(0.7071067812));
    CHECK_THROWS_AS(leaf_quality(2), std::invalid_argument);
    CHECK(leaf_quality(fixtures::from(fixtures::bipyramid(4))) == 1.0);  // the octahedron
    CHECK(leaf_quality(fixtures::from(fixtures::bipyramid(5))) == leaf_quality(5));
    CHECK_THROWS_AS(leaf_quality(fixtures::from(fixtures::tetrahedron())), std::invalid_argument);
}

TEST_CASE("tree_order: quality first, then splits, then the largest valence", "[tree_order]") {
    const TreeCost a{0.951, 9, 6}, b{0.866, 8, 6}, c{0.951, 9, 7}, d{0.951, 8, 9};
    CHECK(better(a, b, TreeOrder::best));
    CHECK_FALSE(better(b, a, TreeOrder::best));
    CHECK(better(b, a, TreeOrder::splits));
    CHECK(better(a, c, TreeOrder::best));
    CHECK_FALSE(better(a, c, TreeOrder::splits));  // the splits order ignores valences
    CHECK(better(d, a, TreeOrder::best));
    CHECK_FALSE(better(a, a, TreeOrder::best));
    CHECK(parse_tree_order("best") == TreeOrder::best);
    CHECK(name(parse_tree_order("splits")) == "splits");
    CHECK_THROWS_WITH(parse_tree_order("fast"), Catch::Contains("best, splits, first"));
}
