#include <catch2/catch.hpp>

#include <cmath>

#include "fixtures.h"
#include "tutte_embedding.h"

using namespace hexnode;

TEST_CASE("tutte_embedding: outer face pinned, every other vertex the mean of its neighbours", "[tutte_embedding]") {
    for (auto faces : {fixtures::bipyramid(4), fixtures::gyroelongated_bipyramid(5), fixtures::triaugmented_prism()}) {
        auto t = fixtures::from(faces);
        const auto outer = t.faces().front();
        auto p = tutte_embedding(t, outer);
        REQUIRE(static_cast<int>(p.size()) == t.n());
        const double pi = std::acos(-1.0);
        for (int i = 0; i < 3; ++i) {
            CHECK(p[outer[i]][0] == Approx(std::cos(pi / 2 - 2 * pi * i / 3)));
            CHECK(p[outer[i]][1] == Approx(std::sin(pi / 2 - 2 * pi * i / 3)));
        }
        for (int v = 0; v < t.n(); ++v) {
            if (v == outer[0] || v == outer[1] || v == outer[2]) continue;
            double x = 0, y = 0;
            for (int w : t.neighbours(v)) x += p[w][0], y += p[w][1];
            CHECK(p[v][0] == Approx(x / t.degree(v)).margin(1e-9));
            CHECK(p[v][1] == Approx(y / t.degree(v)).margin(1e-9));
            CHECK(std::hypot(p[v][0], p[v][1]) < 1.0);  // strictly inside
        }
    }
}
