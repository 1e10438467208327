#include <catch2/catch.hpp>
#include <algorithm>
#include <functional>
#include <numeric>

#include "canonical.h"
#include "error.h"
#include "fixtures.h"
#include "signature.h"
#include "split.h"

using namespace hexnode;

TEST_CASE("split: every 3-cycle of the tetrahedron is a vertex link", "[split]") {
    auto t = fixtures::from(fixtures::tetrahedron());
    auto r = split(t, {0, 1, 2});
    CHECK(is_vertex_link(t, {0, 1, 2}));
    r.t1.validate();
    r.t2.validate();
    CHECK(r.t1.n() + r.t2.n() == t.n() + 3 + 2);
    // Left of 0->1->2 is the face (0,1,2) itself: T1 is the tetrahedron
    // again, T2 (the side with vertex 3) the triangular bipyramid.
    CHECK(signature_of(r.t1).str() == "(4,0,0)");
    CHECK(signature_of(r.t2).str() == "(2,3,0)");
}

TEST_CASE("split: the octahedron along its equator gives two octahedra", "[split]") {
    // Octahedron 0,1 apexes, equator 2,3,4,5: the equator is the link of 0
    // and of 1, each side a 4-wheel; both children are octahedra.
    auto t = fixtures::from(fixtures::bipyramid(4));
    auto r = split(t, {2, 3, 4, 5});
    r.t1.validate();
    r.t2.validate();
    CHECK(signature_of(r.t1).str() == "(0,6,0)");
    CHECK(signature_of(r.t2).str() == "(0,6,0)");
    CHECK(r.k == 4);
    // Left of 2->3->4->5 (ccw seen from the north apex 0) is the north side.
    CHECK(r.map1[0] >= 0);
    CHECK(r.map1[1] == -1);
    CHECK(r.map2[1] >= 0);
    CHECK(r.map2[0] == -1);
}

TEST_CASE("split: (0,3,6) = (0,4,4) +5 (0,4,4) along a 5-cycle", "[split]") {
    // In the triaugmented prism, the cycle through a cap, ... find by search
    // over all 5-cycles: at least one split gives two (0,4,4).
    auto t = fixtures::from(fixtures::triaugmented_prism());
    bool found = false;
    std::vector<int> path;
    std::function<void(int)> dfs = [&](int v) {
        if (found) return;
        if (path.size() == 5) {
            if (!t.adjacent(v, path[0])) return;
            auto r = split(t, path);
            if (signature_of(r.t1).str() == "(0,4,4)" && signature_of(r.t2).str() == "(0,4,4)") found = true;
            return;
        }
        for (int w : t.neighbours(v))
            if (w > path[0] && std::find(path.begin(), path.end(), w) == path.end()) {
                path.push_back(w);
                dfs(w);
                path.pop_back();
            }
    };
    for (int s = 0; s < t.n() && !found; ++s) {
        path = {s};
        dfs(s);
    }
    CHECK(found);
}

TEST_CASE("split: random cycles obey the counting rules and glue back", "[split][property]") {
    std::mt19937 rng(2024);
    int checked = 0;
    for (int i = 0; i < 60; ++i) {
        auto t = fixtures::random_triangulation(6 + i % 20, 80, rng);
        for (int j = 0; j < 10; ++j) {
            auto c = fixtures::random_cycle(t, rng);
            auto r = split(t, c);
            r.t1.validate();
            r.t2.validate();
            const int k = static_cast<int>(c.size());
            REQUIRE(r.k == k);
            CHECK(r.t1.n() + r.t2.n() == t.n() + k + 2);
            CHECK(r.t1.degree(r.apex1) == k);
            CHECK(r.t2.degree(r.apex2) == k);
            for (int v : c) CHECK(r.t1.degree(r.map1[v]) + r.t2.degree(r.map2[v]) == t.degree(v) + 4);
            for (int v = 0; v < t.n(); ++v) {
                bool on = std::find(c.begin(), c.end(), v) != c.end();
                CHECK(((r.map1[v] >= 0) && (r.map2[v] >= 0)) == on);
                CHECK(((r.map1[v] >= 0) || (r.map2[v] >= 0)));
                if (!on && r.map1[v] >= 0) CHECK(r.t1.degree(r.map1[v]) == t.degree(v));
                if (!on && r.map2[v] >= 0) CHECK(r.t2.degree(r.map2[v]) == t.degree(v));
            }
            // Glue back, then relabel to T's labels: exactly T.
            auto g = glue(r.t1, r.apex1, r.map1[c[0]], r.t2, r.apex2, r.map2[c[0]]);
            g.t.validate();
            REQUIRE(g.t.n() == t.n());
            std::vector<int> to_t(t.n(), -1);
            for (int v = 0; v < t.n(); ++v) {
                int x = r.map1[v] >= 0 ? g.from1[r.map1[v]] : g.from2[r.map2[v]];
                to_t[x] = v;
            }
            CHECK(g.t.relabelled(to_t) == t.normalised());
            std::vector<int> back;
            for (int x : g.cycle) back.push_back(to_t[x]);
            CHECK(back == c);
            ++checked;
        }
    }
    CHECK(checked == 600);
}

TEST_CASE("split: a vertex link gives back T", "[split]") {
    std::mt19937 rng(9);
    for (int i = 0; i < 20; ++i) {
        auto t = fixtures::random_triangulation(8 + i, 60, rng);
        int v = i % t.n();
        std::vector<int> link(t.neighbours(v).begin(), t.neighbours(v).end());
        CHECK(is_vertex_link(t, link));
        auto r = split(t, link);
        // Left of the ccw link is the umbrella: T1 is a bipyramid.
        CHECK(r.t1.n() == t.degree(v) + 2);
        CHECK(canonical_key(r.t2) == canonical_key(t));
    }
}

TEST_CASE("split: rejects what is not a simple cycle", "[split][errors]") {
    auto t = fixtures::from(fixtures::bipyramid(4));  // 0,1 apexes; ring 2..5
    CHECK_THROWS_WITH(split(t, {2, 3}), "a split cycle needs at least 3 vertices, got 2");
    CHECK_THROWS_WITH(split(t, {2, 3, 9}), Catch::Contains("cycle vertex 9 (position 3) is outside 0..5"));
    CHECK_THROWS_WITH(split(t, {0, 2, 3, 0, 4}), Catch::Contains("occurs twice: the cycle is not simple"));
    CHECK_THROWS_WITH(split(t, {2, 4, 0}), Catch::Contains("cycle vertices 2 and 4 (positions 1, 2) are not adjacent: no such edge"));
}

TEST_CASE("glue: rejects mismatched apexes and double edges", "[split][errors]") {
    auto oct = fixtures::from(fixtures::bipyramid(4));
    auto b5 = fixtures::from(fixtures::bipyramid(5));
    CHECK_THROWS_WITH(glue(oct, 0, 2, b5, 0, 2), Catch::Contains("degrees 4 and 5"));
    CHECK_THROWS_WITH(glue(oct, 0, 1, oct, 0, 2), Catch::Contains("vertex 1 is not a neighbour of apex1 = 0"));
    CHECK_THROWS_WITH(glue(oct, 9, 1, oct, 0, 2), Catch::Contains("apex1 = 9 out of range"));
    // Two triangular bipyramids glued at a degree-4 ring vertex, aligned so
    // that both sides carry the chord 3-4: a double edge.
    auto b3 = fixtures::from(fixtures::bipyramid(3));
    CHECK_THROWS_WITH(glue(b3, 2, 3, b3, 2, 3), Catch::Contains("joined by more than one edge"));
    // Aligned with the chords crossing, it is the paper's first example:
    // (4,0,0) = (2,3,0) +4 (2,3,0), two valence-3 curves.
    auto ok = glue(b3, 2, 0, b3, 2, 3);
    ok.t.validate();
    CHECK(signature_of(ok.t).str() == "(4,0,0)");
}
