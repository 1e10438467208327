#include <catch2/catch.hpp>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>

#include "canonical.h"
#include "error.h"
#include "fixtures.h"
#include "generator.h"
#include "planar_code.h"
#include "reader.h"
#include "signature.h"

using namespace hexnode;

namespace {
GeneratorOptions opts(int min_n, int max_n) {
    GeneratorOptions o;
    o.min_n = min_n;
    o.max_n = max_n;
    return o;
}

/// planar_code records of a run, in output order.
std::vector<std::string> records(const GeneratorOptions& o) {
    std::vector<std::string> out;
    generate_serialised(
        o, [](const GeneratedMap& m, std::string& b) { m.append_planar_code(b); b += '\x7f'; },
        [&](const std::string& s) {
            size_t p = 0;
            while (p < s.size()) {
                // Records are self-delimiting: n, then n zero-terminated lists; we
                // appended a 0x7f marker after each.
                size_t q = s.find('\x7f', p);
                out.push_back(s.substr(p, q - p));
                p = q + 1;
            }
        });
    return out;
}

std::vector<std::string> keys_of(const std::vector<std::string>& recs) {
    std::vector<std::string> keys;
    for (auto& r : recs) {
        std::istringstream in(r);
        PlanarCodeReader rd(in);
        auto t = rd.next();
        REQUIRE(t);
        t->validate();
        keys.push_back(canonical_key(*t));
    }
    return keys;
}
}  // namespace

TEST_CASE("generator: counts equal OEIS A000109 for n = 4..14", "[generator]") {
    const std::vector<uint64_t> expected{1, 1, 2, 5, 14, 50, 233, 1249, 7595, 49566, 339722};
    auto c = generate(opts(4, 14));
    for (int n = 4; n <= 14; ++n) {
        INFO("n = " << n);
        CHECK(c.by_n[n] == expected[n - 4]);
        CHECK(a000109(n) == expected[n - 4]);
    }
    CHECK(c.total() == 398438);
}

TEST_CASE("generator: oriented counts for n = 4..12", "[generator]") {
    const std::vector<uint64_t> expected{1, 1, 2, 6, 17, 73, 389, 2274, 14502};
    auto o = opts(4, 12);
    o.oriented = true;
    auto c = generate(o);
    for (int n = 4; n <= 12; ++n) {
        INFO("n = " << n);
        CHECK(c.by_n[n] == expected[n - 4]);
    }
}

TEST_CASE("generator: the 11 types with all degrees <= 5", "[generator]") {
    auto o = opts(4, 16);
    o.max_degree = 5;
    std::vector<std::pair<int, std::string>> got;
    generate(o, [&](const GeneratedMap& m) {
        auto t = m.to_triangulation();
        t.validate();
        got.push_back({t.n(), signature_of(t).str()});
    });
    std::sort(got.begin(), got.end());
    std::vector<std::pair<int, std::string>> expected{
        {4, "(4,0,0)"}, {5, "(2,3,0)"}, {6, "(0,6,0)"}, {6, "(2,2,2)"}, {7, "(0,5,2)"}, {7, "(1,3,3)"},
        {8, "(0,4,4)"}, {8, "(2,0,6)"}, {9, "(0,3,6)"}, {10, "(0,2,8)"}, {12, "(0,0,12)"}};
    CHECK(got == expected);
    // And the fixtures' independent constructions are exactly these classes.
    std::set<std::string> gen_keys, fix_keys;
    generate(o, [&](const GeneratedMap& m) { gen_keys.insert(canonical_key(m.to_triangulation())); });
    for (auto& f : fixtures::degree5_family()) fix_keys.insert(canonical_key(f.t));
    CHECK(gen_keys == fix_keys);
}

TEST_CASE("generator: --max-valence equals filtering the unbounded output", "[generator]") {
    // The excess rule (issue 19) prunes a map whose degrees exceed D by more
    // than the vertices still to come; n = 13, D = 6 and 7 exercise it most.
    for (auto [n, bound] : std::vector<std::pair<int, int>>{{4, 3}, {6, 4}, {8, 4}, {9, 5}, {10, 6}, {11, 5}, {11, 7}, {12, 6}, {13, 6}, {13, 7}}) {
        const int d = bound;  // a lambda may not capture a structured binding (C++20, Clang 14)
        INFO("n = " << n << ", D = " << d);
        auto o = opts(n, n);
        std::vector<std::string> filtered, bounded;
        generate(o, [&](const GeneratedMap& m) {
            if (m.max_degree() <= d) filtered.push_back(canonical_key(m.to_triangulation()));
        });
        o.max_degree = d;
        auto c = generate(o, [&](const GeneratedMap& m) { bounded.push_back(canonical_key(m.to_triangulation())); });
        std::sort(filtered.begin(), filtered.end());
        std::sort(bounded.begin(), bounded.end());
        CHECK(filtered == bounded);
        CHECK(c.by_n[n] == bounded.size());
    }
}

TEST_CASE("generator: Euler's formula bounds n under a valence bound <= 5", "[generator]") {
    CHECK(euler_max_n(3) == 4);
    CHECK(euler_max_n(4) == 6);
    CHECK(euler_max_n(5) == 12);
    CHECK(euler_max_n(6) == kGeneratorMaxN);
    CHECK(euler_max_n(0) == kGeneratorMaxN);
    // -N 20 -M 20 --max-valence 5 used to search for minutes to print 0.
    auto o = opts(20, 20);
    o.max_degree = 5;
    CHECK(generate(o).total() == 0);
    o = opts(4, 20);
    o.max_degree = 4;
    auto c = generate(o);
    CHECK(c.total() == 3);  // the tetrahedron, (2,3,0) and the octahedron
    CHECK(c.by_n[5] == 1);
    CHECK(c.by_n[6] == 1);
}

TEST_CASE("generator: every output is valid and keys are pairwise distinct", "[generator]") {
    auto recs = records(opts(4, 11));
    REQUIRE(recs.size() == 1 + 1 + 2 + 5 + 14 + 50 + 233 + 1249);
    auto keys = keys_of(recs);
    std::set<std::string> distinct(keys.begin(), keys.end());
    CHECK(distinct.size() == keys.size());
}

TEST_CASE("generator: oriented output has distinct oriented map codes", "[generator]") {
    auto o = opts(10, 10);
    o.oriented = true;
    std::set<std::vector<uint16_t>> codes;
    uint64_t chiral = 0;
    generate(o, [&](const GeneratedMap& m) {
        auto ms = map_symmetry(m.to_triangulation());
        codes.insert(ms.oriented_code);
        chiral += ms.chiral;
    });
    CHECK(codes.size() == 389);
    // Achiral classes appear once, chiral ones twice: 233 = 389 - chiral/2.
    CHECK(chiral == 2 * (389 - 233));
}

TEST_CASE("generator: parts are disjoint and cover everything", "[generator]") {
    auto whole = opts(4, 12);
    auto all = keys_of(records(whole));
    std::multiset<std::string> all_set(all.begin(), all.end());
    for (int m : {1, 3, 7}) {
        std::multiset<std::string> uni;
        for (int i = 0; i < m; ++i) {
            auto o = whole;
            o.part = i;
            o.parts = m;
            auto k = keys_of(records(o));
            uni.insert(k.begin(), k.end());
        }
        INFO("m = " << m);
        CHECK(uni == all_set);
    }
}

TEST_CASE("generator: output does not depend on the number of threads", "[generator]") {
    auto o = opts(4, 12);
    auto one = records(o);
    for (int t : {2, 3, 5}) {
        o.threads = t;
        CHECK(records(o) == one);
        o.parts = 3;
        o.part = 1;
        auto p = records(o);
        o.threads = 1;
        CHECK(records(o) == p);
        o.parts = 1;
        o.part = 0;
    }
}

TEST_CASE("generator: rejects unsupported bounds", "[generator][errors]") {
    CHECK_THROWS_WITH(generate(opts(4, 65)), Catch::Contains("GeneratorOptions::max_n = 65 outside 4..64"));
    CHECK_THROWS_WITH(generate(opts(4, 3)), Catch::Contains("GeneratorOptions::max_n = 3 outside 4..64"));
    CHECK_THROWS_WITH(generate(opts(9, 8)), Catch::Contains("GeneratorOptions::min_n = 9 outside 4..8"));
    auto o = opts(4, 8);
    o.max_degree = 2;
    CHECK_THROWS_WITH(generate(o), Catch::Contains("GeneratorOptions::max_degree = 2 outside 3..63 (0: no bound)"));
    o.max_degree = 0;
    o.parts = 3;
    o.part = 3;
    CHECK_THROWS_WITH(generate(o), Catch::Contains("GeneratorOptions::part = 3 outside 0..2 (0..parts - 1)"));
}

TEST_CASE("generator: --max-valence counts equal plantri's output counted by maximum degree (n <= 14)", "[generator][plantri]") {
    // An independent check of the valence-bounded counts (issue 19): plantri
    // (PLANTRI=/path, or on PATH) writes every triangulation with n
    // vertices; its maximum degrees are counted here.
    std::string plantri;
    if (const char* p = std::getenv("PLANTRI")) plantri = p;
    else if (std::string out; fixtures::run("command -v plantri", out) == 0) plantri = out.substr(0, out.find('\n'));
    if (plantri.empty()) return fixtures::skip("plantri is not on PATH and PLANTRI is not set: the cross-check needs it");
    const std::string dir = fixtures::temp_dir();
    for (int n = 4; n <= 14; ++n) {
        const std::string file = dir + "/p" + std::to_string(n);
        std::string out;
        REQUIRE(fixtures::run("'" + plantri + "' " + std::to_string(n) + " '" + file + "' 2>/dev/null", out) == 0);
        std::ifstream in(file, std::ios::binary);
        PlanarCodeReader r(in);
        std::map<int, long> by_max;  // maximum degree -> triangulations
        while (auto t = r.next()) ++by_max[t->max_degree()];
        long total = 0;
        for (auto [d, c] : by_max) total += c;
        INFO("n = " << n);
        CHECK(total == static_cast<long>(a000109(n)));
        for (int bound : {5, 6, 7}) {
            auto o = opts(n, n);
            o.max_degree = bound;
            long want = 0;
            for (auto [d, c] : by_max)
                if (d <= bound) want += c;
            CHECK(static_cast<long>(generate(o).by_n[n]) == want);
        }
    }
    std::filesystem::remove_all(dir);
}

TEST_CASE("generator: the split level balances parts without replaying the run", "[generator]") {
    // L: the smallest n with 2048 classes per part, capped for m > 1 parts
    // at the largest L with 16 m A000109(L) <= A000109(N) (each part replays
    // the tree above L), but not below m classes at L. Before the cap, 64
    // parts of N = 14 split at 14.
    auto level = [](int n, int m) {
        GeneratorOptions o;
        o.max_n = n;
        o.parts = m;
        return split_level(o);
    };
    CHECK(level(14, 1) == 12);   // 7595 >= 2048
    CHECK(level(14, 64) == 10);  // 64 * 233 * 16 <= 339722 < 64 * 1249 * 16
    CHECK(level(17, 64) == 13);  // the committed n <= 17 run's chunks
    CHECK(level(17, 1000) == 12);
    CHECK(level(20, 1000) == 15);  // 2,406,841 >= 2048 * 1000: balance decides
    CHECK(level(8, 64) == 8);  // no level below 8 has 64 classes
    CHECK(level(8, 4) == 7);   // 5 classes at n = 7: one subtree or more per part
    CHECK(level(12, 1000) == 11);
    CHECK(level(30, 64) == 14);  // N past the table of A000109 (n <= 23): the balance rule alone
}

TEST_CASE("generator: counting without a sink gives the counts of the emitted maps", "[generator]") {
    // The last level's E3 children are accepted from their parents' degrees
    // (only ties are tested by canonical()); with nothing to emit they are
    // counted without being built, so count-only runs follow another path
    // than emitting ones. They must agree per n and maximum degree, for
    // parts, threads and valence bounds.
    struct Case {
        int min_n, max_n, max_degree, part, parts, threads;
    };
    for (const Case& k : std::vector<Case>{{4, 13, 0, 0, 1, 1}, {13, 13, 0, 1, 3, 1}, {12, 13, 0, 0, 1, 2}, {13, 13, 6, 0, 1, 1},
                                           {12, 12, 7, 2, 5, 2}, {4, 12, 5, 0, 1, 1}}) {
        INFO("n = " << k.min_n << ".." << k.max_n << ", D = " << k.max_degree << ", part " << k.part + 1 << "/" << k.parts
                    << ", threads " << k.threads);
        auto o = opts(k.min_n, k.max_n);
        o.max_degree = k.max_degree;
        o.part = k.part;
        o.parts = k.parts;
        o.threads = k.threads;
        std::map<std::pair<int, int>, uint64_t> emitted;
        std::mutex mu;
        generate(o, [&](const GeneratedMap& m) {
            std::lock_guard<std::mutex> lock(mu);
            ++emitted[{m.n, m.max_degree()}];
        });
        const GeneratorCounts counted = generate(o);
        std::map<std::pair<int, int>, uint64_t> by_count;
        for (int n = 0; n <= k.max_n; ++n)
            for (size_t d = 0; d < counted.by_n_degree[n].size(); ++d)
                if (counted.by_n_degree[n][d]) by_count[{n, static_cast<int>(d)}] = counted.by_n_degree[n][d];
        CHECK(by_count == emitted);
    }
    // And the unbounded counts are A000109's (n = 13: 49,566).
    CHECK(generate(opts(13, 13)).by_n[13] == 49566);
}

TEST_CASE("generator: threads drawing subtrees as tickets take each subtree once", "[generator]") {
    // Which thread takes which subtree depends on timing; the counts must not.
    const std::vector<uint64_t> expected{1, 1, 2, 5, 14, 50, 233, 1249, 7595, 49566};
    for (int threads : {2, 3, 5}) {
        INFO("threads = " << threads);
        auto o = opts(4, 13);
        o.threads = threads;
        for (int rep = 0; rep < 3; ++rep) {
            const GeneratorCounts c = generate(o);
            for (int n = 4; n <= 13; ++n) CHECK(c.by_n[n] == expected[n - 4]);
        }
        uint64_t parts = 0;  // three parts, each on these threads, add up to n = 13's count
        for (int i = 0; i < 3; ++i) {
            auto p = opts(13, 13);
            p.threads = threads;
            p.part = i;
            p.parts = 3;
            parts += generate(p).by_n[13];
        }
        CHECK(parts == 49566);
    }
}

TEST_CASE("generator: a map's planar_code is written as the triangulation's, for degrees 3 to 22", "[generator]") {
    // Bipyramids over rings of 3..22 vertices: apexes of degree 3..22 and
    // ring vertices of degree 4, with every row's unused entries set to
    // 0xff, which must not reach the code.
    for (int k = 3; k <= 22; ++k) {
        INFO("ring of " << k);
        const Triangulation t = fixtures::from(fixtures::bipyramid(k));
        GeneratedMap m;
        std::memset(m.adj, 0xff, sizeof m.adj);
        m.n = t.n();
        for (int v = 0; v < t.n(); ++v) {
            m.deg[v] = static_cast<uint8_t>(t.neighbours(v).size());
            m.nbr[v] = 0;
            for (size_t i = 0; i < t.neighbours(v).size(); ++i) {
                m.adj[v][i] = static_cast<uint8_t>(t.neighbours(v)[i]);
                m.nbr[v] |= uint64_t{1} << t.neighbours(v)[i];
            }
        }
        std::string expected, written;
        append_planar_code(m.to_triangulation(), expected);
        m.append_planar_code(written);
        CHECK(written == expected);
        CHECK(written.size() == m.planar_code_size());
        CHECK(written.size() == static_cast<size_t>(1 + (k + 2) + 6 * k));  // n, a 0 per vertex, 2E = 2 * 3k
    }
}
