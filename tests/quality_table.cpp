#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

#include "certificate_db.h"
#include "fixtures.h"
#include "local_mesh.h"
#include "paper_tables.h"
#include "quality_table.h"

using namespace hexnode;

namespace {
const std::string db_path = std::string(HEXNODE_SOURCE_DIR) + "/results/certificates-n12.sqlite";
}

TEST_CASE("quality_table: upper bounds from the singular structure", "[quality_table]") {
    std::string why;
    CHECK(min_sj_upper_bound(local_mesh(fixtures::from(fixtures::tetrahedron())), &why) == Approx(4 / (3 * std::sqrt(3.0))));
    CHECK(why == "a (4,0,0) node");
    CHECK(min_sj_upper_bound(local_mesh(fixtures::from(fixtures::gyroelongated_bipyramid(5))), &why) == Approx(0.76084521));
    CHECK(why == "a (0,0,12) node");
    CHECK(min_sj_upper_bound(local_mesh(fixtures::from(fixtures::snub_disphenoid())), &why) == Approx(std::sin(2 * std::acos(-1.0) / 5)));
    CHECK(why == "valence-5 edges");  // (0,4,4): no bound of its own, its valence-5 edges
    CHECK(min_sj_upper_bound(local_mesh(fixtures::from(fixtures::bipyramid(6))), &why) == Approx(std::sqrt(3.0) / 2));
    CHECK(why == "valence-6 edges");
    CHECK(min_sj_upper_bound(fixtures::grid(2, 2, 2), &why) == 1.0);
    CHECK(why == "none");
}

TEST_CASE("quality_table: the local rows of Table 1 reach the bounds, never above", "[quality_table]") {
    CertificateDb db(db_path, DbAccess::read_only);
    const std::string none = fixtures::temp_dir();  // no whole meshes here
    const auto rows = measure_table1(&db, none, nullptr, 2);
    REQUIRE(rows.size() == 13);
    for (auto& r : rows) {
        INFO(r.name);
        if (r.source.rfind("local-mesh", 0) != 0) {
            CHECK_FALSE(r.measured);
            CHECK(r.missing == none + "/" + r.source + " is absent");
            continue;
        }
        REQUIRE(r.measured);
        CHECK(r.nodes == 1);
        CHECK(r.original.after <= r.original_bound + 1e-9);
        CHECK(r.decomposed.after <= r.bound + 1e-9);
        CHECK(r.decomposed.after >= r.original.after - 1e-9);
        CHECK(r.original.shortest_edge_ratio >= 0.05);  // the collapse guard holds
    }
    // The paper proves these two bounds and attains them; so must we.
    CHECK(rows[0].original.after == Approx(0.7698).margin(0.001));
    CHECK(rows[7].original.after == Approx(0.7608).margin(0.001));
    // Decomposed local meshes that reach their bound (to 3 decimals).
    for (int i : {0, 1, 2, 3}) {
        INFO(rows[i].name);
        CHECK(rows[i].nodes_left == 0);
        CHECK(rows[i].decomposed.after == Approx(rows[i].bound).margin(0.001));
    }
    const Table t = table1_scaled_jacobian(rows, none);
    CHECK(t.id == "table1_scaled_jacobian");
    REQUIRE(t.rows.size() == 13);
    CHECK(t.rows[0] == std::vector<std::string>{"(4,0,0)", "4", "1", "1", "8", "0", "0.7698", "0.8660", "0.8660", "0.769", "0.86", "0.866"});
    CHECK(t.rows[8] == std::vector<std::string>{"Sphere", "-", "-", "-", "-", "-", "not measured", "not measured", "-", "0.768", "0.849", "0.866"});
    // Every local row decomposes completely and matches or beats the paper's
    // decomposed figure (at its printed precision): no row gets a note.
    for (size_t i = 0; i < 8; ++i) {
        INFO(rows[i].name);
        CHECK(rows[i].nodes_left == 0);
        CHECK(std::round(rows[i].decomposed.after * 1000) >= std::round(std::stod(rows[i].paper_decomposed) * 1000));
    }
    bool sphere_note = false, local_note = false;
    for (auto& n : t.notes) {
        sphere_note |= n == "Sphere: not measured, " + none + "/hex_sphere.vtk is absent.";
        local_note |= n.rfind("(", 0) == 0;
    }
    CHECK(sphere_note);
    CHECK_FALSE(local_note);
    // A shortfall is explained: an incomplete row says so.
    auto short_rows = rows;
    short_rows[7].nodes_left = 6;
    short_rows[7].decomposed.after = 0.7737;
    bool ico_note = false;
    for (auto& n : table1_scaled_jacobian(short_rows, none).notes)
        ico_note |= n == "(0,0,12): decomposed 0.774 < the paper's 0.926: the decomposition is incomplete, 6 nodes are left (1 at the start; "
                         "decompose's log says why).";
    CHECK(ico_note);
    const auto j = to_json(rows);
    CHECK(j[0]["original"]["evaluations"].get<long>() > 0);
    CHECK(j[8]["measured"] == false);
    CHECK_THROWS_WITH(measure_table1(&db, none, nullptr, 0), Catch::Contains("threads must be 1..256, not 0"));
    std::filesystem::remove_all(none);
}
