#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>

#include "certificate_db.h"
#include "certification.h"
#include "fixtures.h"

using namespace hexnode;

TEST_CASE("certification: certify() leaves the database's meta alone; certify_database records the run", "[certification]") {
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
