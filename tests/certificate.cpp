#include <catch2/catch.hpp>

#include "certificate.h"

using namespace hexnode;

namespace {
Certificate leaf(const std::string& key, int n) {
    Certificate c;
    c.type.key = key;
    c.type.n = n;
    c.type.status = TypeStatus::leaf;
    c.type.rule = Rule::leaf;
    return c;
}
}  // namespace

TEST_CASE("certificate: an in-memory set replaces by key and claims by n", "[certificate]") {
    CertificateSet s;
    CertificateBatch a;
    a.certificates = {leaf("E", 6), leaf("C~", 4)};
    a.claims = {{6, 2, 0}, {4, 1, 0}};
    s.add(a);
    REQUIRE(s.size() == 2);
    CHECK(s.all()[0].type.key == "C~");  // key order
    CHECK(s.claims()[0].n == 4);         // n order
    CertificateBatch b;
    Certificate x = leaf("E", 6);
    x.type.status = TypeStatus::certified;
    x.type.rule = Rule::prop1;
    x.split = SplitRow{"E", {0, 1, 2, 3}, 4, "C~", "C~", {0, 1, 2, 3}, {0, 1, 2, 3}, 1, 1};
    b.certificates = {x};
    b.claims = {{6, 3, 0}};
    s.add(b);
    CHECK(s.size() == 2);
    REQUIRE(s.find("E"));
    CHECK(s.find("E")->type.rule == Rule::prop1);
    CHECK(s.find("E")->split->k == 4);
    CHECK(s.find("nope") == nullptr);
    REQUIRE(s.claims().size() == 2);
    CHECK(s.claims()[1].count == 3);
}
