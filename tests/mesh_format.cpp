#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "error.h"
#include "fixtures.h"
#include "local_mesh.h"
#include "mesh_format.h"

using namespace hexnode;

TEST_CASE("mesh_format: the registry by extension", "[mesh_format]") {
    REQUIRE(mesh_formats().size() == 5);
    CHECK(std::string(mesh_format_of("e.ovm")->name) == "OpenVolumeMesh");
    CHECK(std::string(mesh_format_of("d.VTU")->name) == "VTK XML");
    CHECK(std::string(mesh_format_of("a/b.vtk")->name) == "VTK");
    CHECK(std::string(mesh_format_of("B.MESH")->name) == "MEDIT");
    CHECK(std::string(mesh_format_of("c.msh")->name) == "Gmsh");
    CHECK(mesh_format_of("x.stl") == nullptr);
    CHECK(mesh_format_of("vtk") == nullptr);
    CHECK(mesh_extensions_text() == "expected .vtk, .vtu, .mesh, .msh or .ovm");
    CHECK_THROWS_WITH(read_hex_mesh("x.stl"), Catch::Contains("x.stl: unknown mesh format (expected .vtk, .vtu, .mesh, .msh or .ovm)"));
    std::ostringstream out;
    CHECK_THROWS_AS(write_hex_mesh(HexMesh{}, "x.obj", out, "t"), InputError);
}

TEST_CASE("mesh_format: every writer reads back what it wrote", "[mesh_format]") {
    const HexMesh m = local_mesh(fixtures::from(fixtures::triaugmented_prism()));
    const std::string dir = fixtures::temp_dir();
    for (const auto& f : mesh_formats()) {
        INFO(f.name);
        const std::string path = dir + "/m" + f.extension;
        {
            std::ofstream out(path);
            write_hex_mesh(m, path, out, "round trip\nof (0,3,6)");
        }
        HexMesh back = read_hex_mesh(path, true);
        if (std::string(f.extension) == ".ovm") CHECK(fixtures::same_hexes_up_to_turn(m.hexes, back.hexes));  // the format keeps no first corner
        else CHECK(back.hexes == m.hexes);
        REQUIRE(back.points.size() == m.points.size());
        for (size_t i = 0; i < m.points.size(); ++i)
            for (int c = 0; c < 3; ++c) CHECK(back.points[i][c] == m.points[i][c]);  // 17 digits: exact
        CHECK(back.hexes.size() == 14);  // one hex per triangle of (0,3,6)
    }
    std::filesystem::remove_all(dir);
}
