#include <catch2/catch.hpp>

#include <regex>

#include "drawing.h"
#include "fixtures.h"
#include "generator.h"

using namespace hexnode;

namespace {
double cross(std::array<double, 2> o, std::array<double, 2> a, std::array<double, 2> b) {
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}
/// Proper crossing of segments pq and rs (shared endpoints excluded by the caller).
bool crosses(std::array<double, 2> p, std::array<double, 2> q, std::array<double, 2> r, std::array<double, 2> s) {
    double d1 = cross(p, q, r), d2 = cross(p, q, s), d3 = cross(r, s, p), d4 = cross(r, s, q);
    return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}
size_t count(const std::string& s, const std::string& what) {
    size_t c = 0;
    for (size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++c;
    return c;
}
}  // namespace

TEST_CASE("drawing: Tutte drawings have no crossing edges and stay inside the picture", "[drawing]") {
    GeneratorOptions o;
    o.max_n = 10;
    long drawn = 0;
    generate(o, [&](const GeneratedMap& m) {
        auto t = m.to_triangulation();
        auto p = tutte_embedding(t, best_outer_face(t));
        std::vector<std::pair<int, int>> e;
        for (int v = 0; v < t.n(); ++v) {
            CHECK(p[v][0] * p[v][0] + p[v][1] * p[v][1] <= 1 + 1e-9);
            for (int w : t.neighbours(v))
                if (v < w) e.push_back({v, w});
        }
        bool ok = true;
        for (size_t i = 0; i < e.size() && ok; ++i)
            for (size_t j = i + 1; j < e.size() && ok; ++j) {
                auto [a, b] = e[i];
                auto [c, d] = e[j];
                if (a == c || a == d || b == c || b == d) continue;
                if (crosses(p[a], p[b], p[c], p[d])) ok = false;
            }
        CHECK(ok);
        // and in the SVG, every vertex disc lies inside the picture (480 x 504)
        const auto svg = svg_drawing(t);
        const std::regex disc("<circle cx=\"([-0-9.]+)\" cy=\"([-0-9.]+)\" r=\"8\"");
        int discs = 0;
        for (auto it = std::sregex_iterator(svg.begin(), svg.end(), disc); it != std::sregex_iterator(); ++it, ++discs) {
            const double x = std::stod((*it)[1]), y = std::stod((*it)[2]);
            CHECK((x >= 8 && x <= 480 - 8 && y >= 8 && y <= 504 - 8));
        }
        CHECK(discs == t.n());
        ++drawn;
    });
    CHECK(drawn == 306);
}

TEST_CASE("drawing: the SVG has every vertex and edge, the cycle thick", "[drawing]") {
    auto t = fixtures::from(fixtures::gyroelongated_bipyramid(5));
    auto svg = svg_drawing(t);
    CHECK(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0) == 0);
    CHECK(count(svg, "<circle") == 12);
    CHECK(count(svg, "<line") == 30);
    CHECK(count(svg, "fill=\"#2ca02c\"") == 12);  // twelve degree-5 vertices, green
    CHECK(svg.find(">(0,0,12)</text>") != std::string::npos);
    DrawOptions d;
    d.cycle = {2, 3, 4, 5, 6};  // the top ring
    auto hl = svg_drawing(t, d);
    CHECK(count(hl, "stroke-width=\"5\"") == 5);
    CHECK(svg_drawing(t) == svg);  // deterministic
}
