#include <catch2/catch.hpp>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>

#include <nlohmann/json.hpp>

#include "certificate_db.h"
#include "certification.h"
#include "fixtures.h"

using namespace hexnode;

TEST_CASE("certification: certify() leaves the database's meta alone, certify_database records the run", "[certification]") {
    auto dir = fixtures::temp_dir();
    CertificateDb db(dir + "/c.sqlite", DbAccess::create);
    CertifyOptions o;
    o.max_n = 6;
    o.order = TreeOrder::first;
    auto rep = certify(o, {}, [&](const CertificateBatch& b) { db.store(b); });
    CHECK_FALSE(db.meta("class"));
    CHECK(db.claims().size() == 3);
    CHECK(rep.extra_types == 18);  // met by the fixpoint, n <= 6 + slack
    CHECK(db.count_types() == 4 + 18);
    o.max_n = 7;
    o.order = TreeOrder::splits;
    rep = certify_database(db, o, true, "hexnode certify test");
    CHECK(db.meta("class") == std::optional<std::string>("n<=7 slack=2 order=splits"));
    CHECK(db.claims().size() == 4);
    CHECK(rep.rows.size() == 4);
    CHECK(rep.rows.back().total == 5);
    CHECK(db.count_types() == 22);  // the five types with n = 7 were met by the first run's fixpoint already
    std::filesystem::remove_all(dir);
}

TEST_CASE("certification: the report's JSON and the exception words", "[certification]") {
    CertifyReport rep;
    rep.rows.push_back({4, 1, 0, 0, 0, 1, 0, 0, 0, 0.5});
    rep.exceptions.push_back({"C~", "(4,0,0)", Rule::fixpoint, 1});
    rep.exceptions.push_back({"X", "(9,9,9)", Rule::none, -1});
    CertifyOptions o;
    o.max_n = 4;
    auto j = certify_report_json(rep, o, "x.sqlite");
    CHECK(j.at("db") == "x.sqlite");
    CHECK(j.at("rows").at(0).at("fixpoint") == 1);
    CHECK(j.at("exceptions").at(0).at("resolved_by") == "fixpoint");
    CHECK(j.at("exceptions").at(1).at("resolved_by") == "open");
    CHECK(class_bounds(o) == "n<=4 slack=2 order=best");
    o.max_valence = 6;
    o.max_leaf_valence = 5;
    o.order = TreeOrder::first;
    CHECK(class_bounds(o) == "n<=4 valence<=6 slack=2 order=first leaves<=5");
    o.order = TreeOrder::splits;
    o.explore_slack = 1;
    CHECK(class_bounds(o) == "n<=4 valence<=6 slack=2 order=splits explore_slack=1 leaves<=5");
}

namespace {

/// Start `cmd` in the background, send it `sig` after `seconds`, wait for it.
void kill_after(const std::string& cmd, double seconds, const char* sig) {
    std::string out;
    fixtures::run("sh -c '" + cmd + " >/dev/null 2>&1 & p=$!; sleep " + std::to_string(seconds) + "; kill -" + sig +
                      " $p 2>/dev/null; wait $p' 2>/dev/null",
                  out);
}

double wall_seconds(const std::string& cmd) {
    const auto t0 = std::chrono::steady_clock::now();
    std::string out;
    REQUIRE(fixtures::run(cmd + " >/dev/null 2>&1", out) == 0);
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// The rows of every content table of a database (runs, which records
/// times, aside), as text.
std::string content(const std::string& db) {
    std::string all, out;
    for (const char* t : {"meta", "types", "splits", "annotations", "complete"}) {
        REQUIRE(fixtures::run("sqlite3 " + db + " 'SELECT * FROM " + t + " ORDER BY 1'", out) == 0);
        all += std::string("[") + t + "]\n" + out;
    }
    return all;
}

/// A report without its timing fields.
nlohmann::json untimed(nlohmann::json j) {
    if (j.is_object()) {
        for (const char* k : {"seconds", "wall_seconds", "threads", "cpu_seconds", "peak_memory_bytes"}) j.erase(k);
        for (auto& [k, v] : j.items()) v = untimed(v);
    } else if (j.is_array()) {
        for (auto& v : j) v = untimed(v);
    }
    return j;
}

bool leftovers(const std::string& dir) {
    for (auto& e : std::filesystem::directory_iterator(dir)) {
        const auto name = e.path().filename().string();
        if (name.find(".tmp-") != std::string::npos || name.find("-journal") != std::string::npos) return true;
    }
    return false;
}

}  // namespace

TEST_CASE("certification: certify and prove, killed at random moments, resume to the same results (issue 20)", "[certification][cli]") {
    const auto dir = fixtures::temp_dir();
    const std::string bin = HEXNODE_BINARY, verifier = HEXNODE_VERIFY;
    std::mt19937 rng(20);
    std::string out;
    // certify: saves within a level every 0.02 s of work.
    const std::string whole = dir + "/whole.sqlite", cut = dir + "/cut.sqlite";
    const double t = wall_seconds(bin + " certify -N 12 --order first --db " + whole);
    const std::string certify = bin + " certify -N 12 --order first --commit-every 0.02 --db " + cut + " --resume";
    int saved = 0;
    for (int i = 0; i < 4; ++i) {
        const double at = std::uniform_real_distribution<double>(0.2, 0.9)(rng) * t;
        kill_after(certify, at, i % 2 ? "INT" : "KILL");
        INFO("kill " << i << " (" << (i % 2 ? "SIGINT" : "SIGKILL") << ") after " << at << " s of " << t << " s");
        if (!std::filesystem::exists(cut)) continue;  // killed before the database was made
        REQUIRE(fixtures::run("sqlite3 " + cut + " 'PRAGMA integrity_check'", out) == 0);
        CHECK(out == "ok\n");
        const int rc = fixtures::run(verifier + " " + cut + " 2>&1", out);
        CHECK((rc == 0 || out.find("the database holds no types") != std::string::npos));
        saved += rc == 0;
    }
    CHECK(saved > 0);  // some kill came after a save within a level
    REQUIRE(fixtures::run(certify + " 2>&1", out) == 0);
    CHECK(content(cut) == content(whole));
    CHECK(fixtures::run(verifier + " " + cut, out) == 0);
    // prove: a checkpoint after every chunk.
    const std::string base = " --db " + std::string(HEXNODE_SOURCE_DIR) + "/results/certificates-n12.sqlite";
    const double tp = wall_seconds(bin + " prove -N 13 --chunks 16" + base + " -o " + dir + "/whole.json");
    const std::string prove = bin + " prove -N 13 --chunks 16" + base + " --checkpoint " + dir + "/p.ck -o " + dir + "/cut.json";
    for (int i = 0; i < 4; ++i) {
        kill_after(prove, std::uniform_real_distribution<double>(0.1, 0.9)(rng) * tp, i % 2 ? "KILL" : "INT");
        // The report appears whole or not at all (a resumed run may finish).
        if (std::filesystem::exists(dir + "/cut.json")) {
            std::ifstream in(dir + "/cut.json");
            CHECK_NOTHROW(nlohmann::json::parse(in));
        }
    }
    REQUIRE(fixtures::run(prove + " 2>&1", out) == 0);
    std::ifstream a(dir + "/whole.json"), b(dir + "/cut.json");
    auto ja = untimed(nlohmann::json::parse(a)), jb = untimed(nlohmann::json::parse(b));
    ja.erase("command"), jb.erase("command");
    CHECK(ja == jb);
    CHECK(!leftovers(dir));
    std::filesystem::remove_all(dir);
}
