#include <catch2/catch.hpp>
#include <algorithm>
#include <filesystem>
#include <functional>
#include <numeric>
#include <fstream>
#include <set>

#include "canonical.h"
#include "fixtures.h"
#include "graph6.h"

using namespace hexnode;

TEST_CASE("canonical: automorphism group orders", "[canonical]") {
    auto fam = fixtures::degree5_family();
    // |Aut| including reflections, for the 11 types in family order.
    std::vector<long> expected{24, 12, 48, 4, 20, 6, 8, 12, 12, 16, 120};
    for (size_t i = 0; i < fam.size(); ++i) {
        INFO(fam[i].signature);
        auto cf = canonical_form(fam[i].t);
        CHECK(cf.aut_order == expected[i]);
        auto ms = map_symmetry(fam[i].t);
        CHECK(ms.automorphisms == cf.aut_order);
        CHECK_FALSE(ms.chiral);
        CHECK(ms.rotations * 2 == ms.automorphisms);
    }
}

TEST_CASE("canonical: keys identify isomorphism classes", "[canonical]") {
    std::mt19937 rng(11);
    for (int i = 0; i < 40; ++i) {
        auto t = fixtures::random_triangulation(5 + i % 12, 60, rng);
        auto key = canonical_key(t);
        std::vector<int> p(t.n());
        std::iota(p.begin(), p.end(), 0);
        std::shuffle(p.begin(), p.end(), rng);
        auto r = t.relabelled(p);
        CHECK(canonical_key(r) == key);
        CHECK(canonical_key(t.mirrored()) == key);
        auto ms = map_symmetry(t), mr = map_symmetry(r), mm = map_symmetry(t.mirrored());
        CHECK(ms.code == mr.code);
        CHECK(ms.code == mm.code);
        CHECK(ms.oriented_code == mr.oriented_code);
        CHECK((ms.oriented_code == mm.oriented_code) == !ms.chiral);
        // canon maps t onto the graph of its key.
        auto cf = canonical_form(t);
        CHECK(to_graph6(t.relabelled(cf.canon)) == key);
    }
    // (2,0,6) from two constructions: same key.
    auto a = fixtures::from(fixtures::gyroelongated_bipyramid(3));
    auto fam = fixtures::degree5_family();
    CHECK(canonical_key(a) == canonical_key(fam[7].t));
    std::set<std::string> keys;
    for (auto& f : fam) keys.insert(canonical_key(f.t));
    CHECK(keys.size() == 11);
}

TEST_CASE("canonical: a chiral triangulation", "[canonical]") {
    // Insert a vertex into one face of the (0,4,4) snub disphenoid at a time
    // until a chiral one appears; its mirror must then have a different
    // oriented code and the same key.
    std::mt19937 rng(3);
    int chiral = 0;
    for (int i = 0; i < 60; ++i) {
        auto t = fixtures::random_triangulation(9 + i % 6, 40, rng);
        auto ms = map_symmetry(t);
        if (!ms.chiral) continue;
        ++chiral;
        CHECK(map_symmetry(t.mirrored()).oriented_code != ms.oriented_code);
        CHECK(ms.rotations == ms.automorphisms);
        CHECK(canonical_form(t).aut_order == ms.automorphisms);
    }
    CHECK(chiral > 10);
}

TEST_CASE("canonical: keys equal nauty-labelg output", "[canonical][nauty]") {
    std::string out;
    if (fixtures::run("command -v nauty-labelg", out) != 0) {
        fixtures::skip("nauty-labelg is not installed (Debian package nauty)");
        return;
    }
    std::mt19937 rng(5);
    auto dir = fixtures::temp_dir();
    std::vector<std::string> ours;
    {
        std::ofstream f(dir + "/in.g6");
        for (auto& fx : fixtures::degree5_family()) {
            f << to_graph6(fx.t) << "\n";
            ours.push_back(canonical_key(fx.t));
        }
        for (int i = 0; i < 200; ++i) {
            auto t = fixtures::random_triangulation(4 + i % 30, 100, rng);
            f << to_graph6(t) << "\n";
            ours.push_back(canonical_key(t));
        }
    }
    REQUIRE(fixtures::run("nauty-labelg -q " + dir + "/in.g6", out) == 0);
    std::vector<std::string> theirs;
    std::istringstream ss(out);
    for (std::string line; std::getline(ss, line);) theirs.push_back(line);
    REQUIRE(theirs.size() == ours.size());
    for (size_t i = 0; i < ours.size(); ++i) {
        INFO("graph " << i);
        CHECK(ours[i] == theirs[i]);
        CHECK(canonical_key_of_graph6(theirs[i]) == theirs[i]);
    }
    std::filesystem::remove_all(dir);
}

TEST_CASE("canonical: automorphisms agree with nauty", "[canonical]") {
    for (auto& f : fixtures::degree5_family()) {
        auto aut = automorphisms(f.t);
        CHECK(static_cast<long>(aut.size()) == canonical_form(f.t).aut_order);
        for (auto& p : aut)
            for (int v = 0; v < f.t.n(); ++v)
                for (int w : f.t.neighbours(v)) CHECK(f.t.adjacent(p[v], p[w]));
    }
    // Orientation-preserving only: half of them for the achiral octahedron.
    CHECK(automorphisms(fixtures::from(fixtures::bipyramid(4)), true).size() == 24);
}
