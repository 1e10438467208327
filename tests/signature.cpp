#include <catch2/catch.hpp>

#include "error.h"
#include "fixtures.h"
#include "signature.h"

using namespace hexnode;

TEST_CASE("signature: the 11 triangulations with all degrees <= 5", "[signature]") {
    auto fam = fixtures::degree5_family();
    REQUIRE(fam.size() == 11);
    std::vector<int> expected_n{4, 5, 6, 6, 7, 7, 8, 8, 9, 10, 12};
    for (size_t i = 0; i < fam.size(); ++i) {
        const auto& f = fam[i];
        INFO(f.signature);
        f.t.validate();
        CHECK(signature_of(f.t).str() == f.signature);
        CHECK(classify(f.t).name() == f.cls);
        CHECK(f.t.n() == expected_n[i]);
        CHECK(signature_of(f.t).euler_consistent());
        CHECK(parse_signature(f.signature) == signature_of(f.t));
    }
    CHECK(classify(fam[1].t).str() == "curve(3)");
    CHECK(classify(fam[4].t).str() == "curve(5)");
    CHECK(classify(fam[2].t).str() == "regular");
}

TEST_CASE("signature: bipyramids are curves of their valence", "[signature]") {
    for (int k = 3; k <= 12; ++k) {
        auto t = fixtures::from(fixtures::bipyramid(k));
        auto c = classify(t);
        if (k == 4) {
            CHECK(c.kind == TypeClass::regular);
        } else {
            CHECK(c.kind == TypeClass::curve);
            CHECK(c.valences == std::vector<int>{k, k});
        }
        CHECK(signature_of(t).n() == k + 2);
        CHECK(signature_of(t).max_degree() == std::max(4, k));
    }
}

TEST_CASE("signature: parse and format", "[signature]") {
    CHECK(parse_signature("(0,2,8,1)").counts == std::vector<int>{0, 2, 8, 1});
    CHECK(parse_signature(" ( 4 , 0 , 0 ) ").str() == "(4,0,0)");
    CHECK(parse_signature("(0,0,12,0,0)").str() == "(0,0,12)");
    CHECK(parse_signature("(2,3,0,2)").n() == 7);
    CHECK(parse_signature("(2,3,0,2)").max_degree() == 6);
    CHECK(parse_signature("(0,2,8,1)").euler_consistent());
    CHECK_FALSE(parse_signature("(1,1,1)").euler_consistent());
    CHECK_THROWS_WITH(parse_signature("(1,2)"), Catch::Contains("at least three entries"));
    CHECK_THROWS_WITH(parse_signature("4,0,0"), Catch::Contains("expected '('"));
    CHECK_THROWS_WITH(parse_signature("(4,0,0"), Catch::Contains("character 7"));
    CHECK_THROWS_WITH(parse_signature("(4,-1,0)"), Catch::Contains("non-negative"));
    CHECK_THROWS_WITH(parse_signature("(4,0,0)x"), Catch::Contains("after ')'"));
    CHECK_THROWS_AS(parse_signature(""), InputError);
}
