#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "fixtures.h"
#include "local_mesh.h"
#include "mesh_format.h"
#include "mesh_scan.h"

using namespace hexnode;

TEST_CASE("mesh_scan: the local mesh of (0,3,6), scanned and reported", "[mesh_scan]") {
    const std::string dir = fixtures::temp_dir();
    const std::string path = dir + "/n.mesh";
    {
        std::ofstream out(path);
        write_hex_mesh(local_mesh(fixtures::from(fixtures::triaugmented_prism())), path, out, "(0,3,6)");
    }
    auto j = scan_mesh(path, true, "");
    CHECK(j.at("hexes") == 14);
    CHECK(j.at("vertices") == 45);  // 1 + 9 + 21 + 14: the node, T's vertices, edges and faces
    REQUIRE(j.at("nodes").size() == 1);
    const auto& n = j.at("nodes").at(0);
    CHECK(n.at("vertex") == 0);
    CHECK(n.at("signature") == "(0,3,6)");
    CHECK(n.at("recipe_source") == "on the fly");
    CHECK(j.at("curves").size() == 6);  // one per degree-5 vertex of T, node to boundary
    CHECK(j.at("summary").at("curves_per_valence").dump() == R"({"5":6})");
    std::ostringstream text;
    write_scan_text(j, text);
    CHECK(text.str().rfind(path + ": 14 hexes, 45 vertices, ", 0) == 0);
    CHECK(text.str().find("nodes per signature:  (0,3,6): 1\n") != std::string::npos);
    std::filesystem::remove_all(dir);
}
