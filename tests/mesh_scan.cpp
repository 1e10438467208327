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
    // MEDIT numbers vertices from 1, and so does the report (issue 18): the
    // node is the file's vertex 1, index 0 in memory.
    CHECK(j.at("first_vertex_number") == 1);
    CHECK(n.at("vertex") == 1);
    CHECK(n.at("signature") == "(0,3,6)");
    CHECK(n.at("recipe_source") == "on the fly");
    CHECK(j.at("curves").size() == 6);  // one per degree-5 vertex of T, node to boundary
    CHECK(j.at("summary").at("curves_per_valence").dump() == R"({"5":6})");
    CHECK(j.at("summary").at("curve_ends").dump() == R"({"boundary-node":6})");
    CHECK(j.at("summary").at("base_complex_blocks") == 14);  // every hex: each touches the node
    const auto& ends = j.at("curves").at(0).at("ends");
    CHECK(ends.at(0).at("kind") != ends.at(1).at("kind"));
    for (auto& e : ends) CHECK((e.at("kind") == "node") == (e.at("vertex") == 1));
    std::ostringstream text;
    write_scan_text(j, text);
    CHECK(text.str().rfind(path + ": 14 hexes, 45 vertices, ", 0) == 0);
    CHECK(text.str().find("nodes per signature:  (0,3,6): 1\n") != std::string::npos);
    CHECK(text.str().find("curves by their ends:  boundary-node: 6\nbase complex: 14 blocks (cut by the separatrices of the singular structure)\n"
                          "vertices numbered as in the file, from 1 (MEDIT)\n") != std::string::npos);
    CHECK(text.str().find("\n       1  (") != std::string::npos);
    // The same mesh as VTK: numbered from 0.
    {
        std::ofstream out(dir + "/n.vtk");
        write_hex_mesh(local_mesh(fixtures::from(fixtures::triaugmented_prism())), dir + "/n.vtk", out, "(0,3,6)");
    }
    auto v = scan_mesh(dir + "/n.vtk", true, "");
    CHECK(v.at("first_vertex_number") == 0);
    CHECK(v.at("nodes").at(0).at("vertex") == 0);
    std::filesystem::remove_all(dir);
}
