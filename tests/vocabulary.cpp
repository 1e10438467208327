#include <catch2/catch.hpp>

#include <string>

#include "vocabulary.h"

using namespace hexnode;

namespace {
/// Every value's text parses back to it, and the texts are exactly these.
template <class E>
void round_trip(const std::vector<std::pair<E, std::string>>& table) {
    for (auto& [v, text] : table) {
        INFO(text);
        CHECK(std::string(name(v)) == text);
        REQUIRE(parse<E>(text));
        CHECK(*parse<E>(text) == v);
    }
}
}  // namespace

TEST_CASE("vocabulary: one text per value, and back", "[vocabulary]") {
    round_trip<TypeClass>({{TypeClass::regular, "regular"}, {TypeClass::curve, "curve"}, {TypeClass::node, "node"},
                           {TypeClass::anomaly, "anomaly"}});
    round_trip<TypeStatus>({{TypeStatus::leaf, "leaf"}, {TypeStatus::certified, "certified"}, {TypeStatus::open, "open"}});
    round_trip<Rule>({{Rule::none, ""}, {Rule::leaf, "leaf"}, {Rule::base, "base"}, {Rule::prop1, "prop1"},
                      {Rule::shrinking, "shrinking"}, {Rule::fixpoint, "fixpoint"}, {Rule::exception, "exception"}});
    round_trip<Prop1Status>({{Prop1Status::not_applicable, "not_applicable"}, {Prop1Status::no_path, "no_path"},
                             {Prop1Status::found, "found"}, {Prop1Status::found_not_shrinking, "found_not_shrinking"}});
}

TEST_CASE("vocabulary: unknown words are refused, not guessed", "[vocabulary][errors]") {
    CHECK_FALSE(parse<TypeStatus>("Leaf"));
    CHECK_FALSE(parse<TypeStatus>(" leaf"));
    CHECK_FALSE(parse<TypeStatus>(""));
    CHECK_FALSE(parse<Rule>("open"));
    CHECK_FALSE(parse<Prop1Status>("found "));
    CHECK_FALSE(parse<TypeClass>("bipyramid"));
}
