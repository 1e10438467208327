#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <set>

#include "canonical.h"
#include "cycles.h"
#include "signature.h"
#include "error.h"
#include "fixtures.h"
#include "generator.h"
#include "prover.h"

using namespace hexnode;

namespace {
ProveOptions opts(int n, int chunks = 8) {
    ProveOptions o;
    o.max_n = n;
    o.chunks = chunks;
    o.threads = 2;
    return o;
}
nlohmann::json strip_times(nlohmann::json j) {
    for (auto& r : j["rows"]) r.erase("seconds");
    j.erase("part");
    j.erase("chunk_reports");
    return j;
}
}  // namespace

TEST_CASE("prover: totals for n <= 10 and the rules", "[prover]") {
    auto j = prove(opts(10));
    const std::vector<long> totals{1, 1, 2, 5, 14, 50, 233};
    REQUIRE(j["rows"].size() == 7);
    for (size_t i = 0; i < 7; ++i) {
        auto& r = j["rows"][i];
        INFO("n = " << r["n"]);
        CHECK(r["total"].get<long>() == totals[i]);
        CHECK(r["leaf"].get<long>() + r["base"].get<long>() + r["prop1"].get<long>() + r["shrinking"].get<long>() +
                  r["exceptions"].get<long>() ==
              totals[i]);
        CHECK(r["unresolved"].get<long>() == 0);
    }
    // One exception up to n = 10: (3,0,3,1), resolved with three splits.
    REQUIRE(j["exceptions"].size() == 1);
    CHECK(j["exceptions"][0]["signature"] == "(3,0,3,1)");
    CHECK(j["exceptions"][0]["splits"] == 3);
    CHECK(j["exceptions"][0]["resolved"] == true);
    CHECK(j["rows"][3]["prop1_no_path"] == 1);  // n = 7
    CHECK(j["rows"][4]["prop1_no_path"] == 1);  // n = 8, the triakis tetrahedron
}

TEST_CASE("prover: prove_fast decides as prove_one on every type with n <= 12", "[prover]") {
    // The theorem run decides most types on the generator's map; where it
    // does, the verdict (rule, Proposition 1's status, the cycle) must be
    // prove_one's on the triangulation, and where it does not, Proposition
    // 1 must have found no shrinking cycle.
    GeneratorOptions g;
    g.max_n = 12;
    std::map<std::string, long> decided, left;
    long mismatches = 0;
    ProveVerdict fast;
    generate(g, [&](const GeneratedMap& m) {
        const Triangulation t = m.to_triangulation();
        const ProveVerdict slow = prove_one(t);
        if (prove_fast(m, fast)) {
            ++decided[name(fast.rule)];
            mismatches += fast.rule != slow.rule || fast.prop1 != slow.prop1 || fast.cycle != slow.cycle;
        } else {
            ++left[name(slow.prop1)];
            mismatches += slow.prop1 == Prop1Status::found;
        }
    });
    CHECK(mismatches == 0);
    // n <= 12: 9,150 types, as prove -N 12 counts them: 8 leaves, 8 base
    // types, 9,132 by Proposition 1; the 2 without a path (one shrinking
    // split, one exception) are left to prove_one.
    CHECK(decided == std::map<std::string, long>{{"base", 8}, {"leaf", 8}, {"prop1", 9132}});
    CHECK(left == std::map<std::string, long>{{"no_path", 2}});
}

TEST_CASE("prover: exceptions equal brute force over all cycles (n <= 9)", "[prover]") {
    std::set<std::string> brute;
    GeneratorOptions g;
    g.max_n = 9;
    generate(g, [&](const GeneratedMap& m) {
        auto t = m.to_triangulation();
        if (is_leaf(t) || t.max_degree() <= 5) return;
        bool shrinking = false;
        for_each_simple_cycle(t, 3, t.n(), [&](const std::vector<int>& c) {
            auto [l, r] = cycle_sides(t, c);
            shrinking = shrinking || (l >= 2 && r >= 2);
            return true;  // all cycles, no early stop
        });
        if (!shrinking) brute.insert(canonical_key(t));
    });
    auto j = prove(opts(9));
    std::set<std::string> streamed;
    for (auto& e : j["exceptions"]) streamed.insert(e["key"].get<std::string>());
    CHECK(streamed == brute);
    CHECK(brute.size() == 1);
}

TEST_CASE("prover: checkpoints resume and parts merge", "[prover]") {
    auto dir = fixtures::temp_dir();
    auto whole = strip_times(prove(opts(10)));
    // Part 1 of 2 with a checkpoint, then the whole run on the same file:
    // the completed chunks are not redone, and the answer is the same.
    auto o = opts(10);
    o.checkpoint = dir + "/ck.json";
    o.part = 0;
    o.parts = 2;
    auto half = prove(o);
    CHECK(half["chunks_done"].size() == 4);
    o.part = 0;
    o.parts = 1;
    auto resumed = prove(o);
    CHECK(resumed["chunks_done"].size() == 8);
    CHECK(strip_times(resumed) == whole);
    // Merge of three parts.
    std::vector<nlohmann::json> parts;
    for (int i = 0; i < 3; ++i) {
        auto p = opts(10);
        p.part = i;
        p.parts = 3;
        parts.push_back(prove(p));
    }
    CHECK(strip_times(merge_prove_reports(parts)) == whole);
    CHECK_THROWS_WITH(merge_prove_reports({parts[0], parts[1]}), Catch::Contains("merging part reports: chunk 2 of 8 is missing"));
    CHECK_THROWS_WITH(merge_prove_reports({parts[0], parts[0], parts[1], parts[2]}), Catch::Contains("appears in more than one part"));
    // One part that is the whole run (a one-part cluster run): the identity.
    const auto one = prove(opts(10));
    CHECK(strip_times(merge_prove_reports({one})) == whole);
    auto short_run = one;
    short_run["rows"].back()["total"] = 232;
    CHECK_THROWS_WITH(merge_prove_reports({short_run}), Catch::Contains("(OEIS A000109)"));
    // A checkpoint of another run is refused.
    auto other = opts(9);
    other.checkpoint = dir + "/ck.json";
    CHECK_THROWS_WITH(prove(other), Catch::Contains("belongs to another run"));
    std::filesystem::remove_all(dir);
}

TEST_CASE("prover: altered checkpoints and parts are refused, not trusted", "[prover][errors]") {
    auto dir = fixtures::temp_dir();
    const std::string ck = dir + "/ck.json";
    auto o = opts(8, 4);
    o.checkpoint = ck;
    prove(o);
    auto read = [&] { return nlohmann::json::parse(std::ifstream(ck)); };
    auto write = [&](const nlohmann::json& j) { std::ofstream(ck) << j.dump(); };
    const nlohmann::json good = read();
    REQUIRE(good["completed"].size() == 4);
    // A chunk's counts zeroed: n = 7 would total 4 of its 5 types.
    auto j = good;
    for (auto& r : j["completed"][0]["rows"])
        for (const char* f : {"total", "leaf", "base", "prop1", "shrinking", "exceptions"}) r[f] = 0;
    write(j);
    CHECK_THROWS_WITH(prove(o), Catch::Contains("checkpoint " + ck + ": chunk 0: checksum mismatch"));
    // ... and with the checksum forged too: the totals against OEIS A000109.
    j = good;
    int forged = -1;
    for (size_t i = 0; i < j["completed"].size() && forged < 0; ++i)
        for (auto& r : j["completed"][i]["rows"])
            if (r["n"] == 7 && r["leaf"].get<long>() + r["base"].get<long>() > 0) {
                const char* f = r["leaf"].get<long>() > 0 ? "leaf" : "base";
                r[f] = r[f].get<long>() - 1;
                r["total"] = r["total"].get<long>() - 1;
                forged = static_cast<int>(i);
                break;
            }
    REQUIRE(forged >= 0);
    j["completed"][forged]["checksum"] = prove_chunk_checksum(j["completed"][forged], o);
    write(j);
    CHECK_THROWS_WITH(prove(o), Catch::Contains("the chunks count 4 types with n = 7, but there are 5 (OEIS A000109)"));
    // A chunk outside --chunks 4, and a chunk twice.
    j = good;
    auto extra = j["completed"][0];
    extra["chunk"] = 99;
    j["completed"].push_back(extra);
    write(j);
    CHECK_THROWS_WITH(prove(o), Catch::Contains("chunk 99: outside 0..3 (--chunks 4)"));
    j = good;
    j["completed"].push_back(j["completed"][1]);
    write(j);
    CHECK_THROWS_WITH(prove(o), Catch::Contains("appears twice"));
    // A record without a key it needs: a message, not an internal error.
    j = good;
    j["completed"][2].erase("rows");
    write(j);
    CHECK_THROWS_WITH(prove(o), Catch::Contains("checksum mismatch"));
    j = good;
    j.erase("completed");
    write(j);
    CHECK_THROWS_WITH(prove(o), Catch::Contains("no \"completed\" list"));
    // Merging: the same checks on part files.
    std::vector<nlohmann::json> parts;
    for (int i = 0; i < 2; ++i) {
        auto p = opts(8, 4);
        p.part = i;
        p.parts = 2;
        parts.push_back(prove(p));
    }
    CHECK(merge_prove_reports(parts)["rows"].back()["total"] == 14);
    auto bad = parts;
    bad[1]["chunk_reports"][0]["rows"][4]["total"] = bad[1]["chunk_reports"][0]["rows"][4]["total"].get<long>() + 1;
    CHECK_THROWS_WITH(merge_prove_reports(bad), Catch::Contains("merging part reports: part 2: chunk"));
    bad = parts;
    bad[1]["slack"] = 3;
    CHECK_THROWS_WITH(merge_prove_reports(bad), Catch::Contains("other parameters"));
    bad = parts;
    bad[0].erase("chunks");
    CHECK_THROWS_WITH(merge_prove_reports(bad), Catch::Contains("no integer \"chunks\""));
    std::filesystem::remove_all(dir);
}
