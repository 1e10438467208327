// Gmsh's MSH 4.1 ASCII format (gmsh_mesh.h): round trips, a file laid out
// as Gmsh writes one, bad files named, and every shared mesh through it.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "fixtures.h"
#include "gmsh_mesh.h"
#include "mesh_format.h"

using namespace hexnode;

namespace {

std::string written(const HexMesh& m) {
    std::ostringstream out;
    write_gmsh(m, out, "title");
    return out.str();
}

/// Writes `text` to a fresh file under dir and reads it back.
HexMesh read_text(const std::string& dir, const std::string& text, bool strict = false) {
    const std::string p = dir + "/t.msh";
    std::ofstream(p) << text;
    return read_gmsh(p, strict);
}

// Two hexes sharing a face, as Gmsh lays a file out: entities, nodes in
// blocks per entity (here a point, a surface and the volume, one block
// parametric), tags from 10 on in steps of 10, boundary quadrangles in a
// block of their own, then the hexahedra. Corner order: VTK's.
const char* const kGmshLike = R"(
$MeshFormat
4.1 0 8
$EndMeshFormat
$PhysicalNames
1
3 1 "solid"
$EndPhysicalNames
$Entities
1 0 1 1
1 0 0 0 0
1 0 0 0 2 1 0 0 0
1 0 0 0 2 1 1 1 1 0
$EndEntities
$Nodes
3 12 10 120
0 1 0 1
10
0 0 0
2 1 1 3
20
30
40
1 0 0 0.5 0.5
2 0 0 0.5 0.5
0 1 0 0.5 0.5
3 1 0 8
50
60
70
80
90
100
110
120
1 1 0
0 0 1
1 0 1
2 0 1
2 1 1
1 1 1
0 1 1
2 1 0
$EndNodes
$Elements
2 3 1 3
2 1 3 1
1 10 20 50 40
3 1 5 2
2 10 20 50 40 60 70 100 110
3 20 30 120 50 70 80 90 100
$EndElements
)";

}  // namespace

TEST_CASE("gmsh_mesh: a written mesh reads back exactly", "[gmsh_mesh]") {
    const std::string dir = fixtures::temp_dir();
    HexMesh g = fixtures::grid(3, 2, 2);
    g.points[5] = {0.1, 1.0 / 3.0, -2e-7};  // digits that must survive
    const HexMesh r = read_text(dir, written(g));
    CHECK(r.points == g.points);
    CHECK(r.hexes == g.hexes);
    CHECK(r.first_index == 1);
    CHECK(r.warnings.empty());
    CHECK(mesh_format_of(dir + "/x.MSH")->name == std::string("Gmsh"));
    std::filesystem::remove_all(dir);
}

TEST_CASE("gmsh_mesh: a file laid out as Gmsh writes one", "[gmsh_mesh]") {
    const std::string dir = fixtures::temp_dir();
    const HexMesh m = read_text(dir, kGmshLike);
    REQUIRE(m.points.size() == 12);
    CHECK(m.points[0] == std::array<double, 3>{0, 0, 0});
    CHECK(m.points[3] == std::array<double, 3>{0, 1, 0});   // tag 40, its parametric u v skipped
    CHECK(m.points[11] == std::array<double, 3>{2, 1, 0});  // tag 120
    REQUIRE(m.hexes.size() == 2);
    CHECK(m.hexes[0] == std::array<int, 8>{0, 1, 4, 3, 5, 6, 9, 10});
    CHECK(m.hexes[1] == std::array<int, 8>{1, 2, 11, 4, 6, 7, 8, 9});
    CHECK(m.ignored_cells == 0);  // the quadrangle is a boundary element: dropped silently
    REQUIRE(m.warnings.size() == 1);
    CHECK(m.warnings[0].find("node tags are not 1..N in file order") != std::string::npos);
    CHECK(inverted_hexes(m).empty());
    std::filesystem::remove_all(dir);
}

TEST_CASE("gmsh_mesh: bad files are named, with the line", "[gmsh_mesh][errors]") {
    const std::string dir = fixtures::temp_dir(), p = dir + "/t.msh";
    const std::string good = written(fixtures::grid(1, 1, 1));
    auto fails = [&](const std::string& text, const std::string& message, bool strict = false) {
        INFO(message);
        CHECK_THROWS_WITH(read_text(dir, text, strict), Catch::Contains(message));
    };
    auto with = [&](const std::string& from, const std::string& to) {
        std::string s = good;
        const auto at = s.find(from);
        REQUIRE(at != std::string::npos);
        return s.replace(at, from.size(), to);
    };
    fails(with("4.1 0 8", "2.2 0 8"), p + ":2: MSH version 2.2: only 4.1 is read");
    fails(with("4.1 0 8", "4.1 1 8"), p + ":2: a binary MSH file (file type 1): only ASCII (0) is read");
    fails("", p + ": empty file, not a Gmsh MSH file");
    fails("solid cube\n", "not a Gmsh MSH file (it does not start with $MeshFormat)");
    fails(with("$EndNodes", ""), "expected $EndNodes, got \"$Elements\"");
    fails(with("\n2\n3\n", "\n2\n2\n"), "node tag 2 repeated");
    fails(with("1 1 2 4 3 5 6 8 7", "1 1 2 4 3 5 6 8 9"), "element 1 names node 9, which $Nodes does not list");
    fails(with("1 1 2 4 3 5 6 8 7", "1 1 2 4 3 5 6 8 8"), "hex 1: corner 7 is repeated");
    fails(with("1 8 1 8\n3 1 0 8", "1 9 1 9\n3 1 0 8"), "the node blocks hold 8 nodes, the section announced 9");
    fails(with("3 1 5 1", "3 1 99 1"), "element block 1: element type 99 is not one a hex mesh file holds");
    fails(good.substr(0, good.size() / 2), "the number of nodes is 8, but only");  // a count past the file, refused before reading on
    fails(good.substr(0, good.size() - 20), "unexpected end of file");
    fails(with("$Elements\n1 1 1 1\n3 1 5 1\n1 1 2 4 3 5 6 8 7\n", "$Elements\n1 1 1 1\n2 1 3 1\n1 1 2 3 4\n"), "no hexahedra (element type 5)");
    // A tetrahedron beside the hex: counted and warned about, or refused when strict.
    const std::string tet = with("$Elements\n1 1 1 1\n3 1 5 1\n1 1 2 4 3 5 6 8 7\n",
                                 "$Elements\n2 2 1 2\n3 1 5 1\n1 1 2 4 3 5 6 8 7\n3 1 4 1\n2 1 2 4 5\n");
    const HexMesh m = read_text(dir, tet);
    CHECK(m.ignored_cells == 1);
    CHECK(m.hexes.size() == 1);
    fails(tet, "element block 2: 1 elements of type 4, not hexahedra, and strict reading is on", true);
    std::filesystem::remove_all(dir);
}

TEST_CASE("gmsh_mesh: every shared mesh reads back the same through .msh", "[gmsh_mesh]") {
    const auto files = fixtures::shared_mesh_files_or_skip();
    if (files.empty()) return;
    const std::string dir = fixtures::temp_dir();
    for (const std::string& path : files) {
        INFO(path);
        const HexMesh m = read_hex_mesh(path);
        const HexMesh r = read_text(dir, written(m));
        CHECK(r.points == m.points);  // 17 significant digits: every double exactly
        CHECK(r.hexes == m.hexes);
    }
    CHECK(files.size() >= 14);
    std::filesystem::remove_all(dir);
}
