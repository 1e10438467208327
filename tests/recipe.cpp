#include <catch2/catch.hpp>

#include "error.h"
#include "recipe.h"

using namespace hexnode;

TEST_CASE("recipe: recipes parse", "[recipe][errors]") {
    auto r = parse_recipe("(0,3,6) = (0,4,4) +5 (0,4,4)");
    CHECK(r.parent.str() == "(0,3,6)");
    CHECK(r.k == 5);
    CHECK(parse_recipe("(0,0,12)=(0,4,4)+n(0,2,8)").k == 0);
    CHECK(parse_recipe("(0,0,12)=(0,4,4)+n(0,2,8)").str() == "(0,0,12) = (0,4,4) +n (0,2,8)");
    CHECK_THROWS_WITH(parse_recipe("(0,3,6)"), Catch::Contains("expected PARENT=LEFT+kRIGHT"));
    CHECK_THROWS_WITH(parse_recipe("(0,3,6)=(0,4,4)+x(0,4,4)"), Catch::Contains("join valence \"x\" is not a number"));
    CHECK_THROWS_WITH(parse_recipe("(0,3,6)=(0,4,4)+2(0,4,4)"), Catch::Contains("outside 3..1000"));
    CHECK_THROWS_AS(parse_recipe("(0,3)=(0,4,4)+5(0,4,4)"), InputError);
}

TEST_CASE("recipe: exhaustive checks", "[recipe]") {
    auto c = check_recipe(parse_recipe("(0,3,6)=(0,4,4)+5(0,4,4)"));
    CHECK(c.exists);
    CHECK(c.k == 5);
    CHECK(c.cycle.size() == 5);
    auto no = check_recipe(parse_recipe("(0,3,6)=(0,4,4)+4(0,4,4)"));
    CHECK_FALSE(no.exists);
    CHECK(no.k_mismatch);
    CHECK(no.k == 5);
    CHECK_THROWS_WITH(check_recipe(parse_recipe("(1,0,0)=(0,4,4)+5(0,4,4)")), Catch::Contains("has no triangulation"));
}
