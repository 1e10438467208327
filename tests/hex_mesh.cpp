#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "error.h"
#include "fixtures.h"
#include "hex_mesh.h"
#include "vtk_mesh.h"

using namespace hexnode;

namespace {
std::string write(const std::string& dir, const std::string& name, const std::string& text) {
    const std::string p = dir + "/" + name;
    std::ofstream(p) << text;
    return p;
}
const std::string kHead = "# vtk DataFile Version 3.0\ncube\nASCII\nDATASET UNSTRUCTURED_GRID\n";
const std::string kPoints = "POINTS 8 double\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n";
}  // namespace

TEST_CASE("hex_mesh: hostile counts and indices are refused before any arithmetic or allocation", "[hex_mesh][errors]") {
    // Issue 20: each of these was read silently, overflowed, or allocated
    // gigabytes before failing.
    const auto dir = fixtures::temp_dir();
    // A corner index of 2^32 + 5 was read as 5.
    auto p = write(dir, "trunc.vtk", kHead + kPoints + "CELLS 1 9\n8 4294967301 1 2 3 4 5 6 7\nCELL_TYPES 1\n12\n");
    CHECK_THROWS_WITH(read_vtk(p), Catch::Contains("trunc.vtk:17: hex 0: corner index 4294967301 is outside 0..7"));
    // POINTS 100000000 in a 100-byte file reserved 2.4 GB first.
    p = write(dir, "big.vtk", kHead + "POINTS 100000000 double\n");
    CHECK_THROWS_WITH(read_vtk(p), Catch::Contains("the point count is 100000000, but only 0 bytes are left in the file"));
    p = write(dir, "cells.vtk", kHead + kPoints + "CELLS 90000000 810000000\n8 0 1 2 3 4 5 6 7\n");
    CHECK_THROWS_WITH(read_vtk(p), Catch::Contains("the cell count is 90000000, but only"));
    // A number beyond a long is named as too large, not as a missing value.
    p = write(dir, "huge.vtk", kHead + "POINTS 99999999999999999999 double\n");
    CHECK_THROWS_WITH(read_vtk(p), Catch::Contains("the point count: \"99999999999999999999\" is too large for an integer"));
    // MEDIT: LONG_MIN - 1 was signed overflow; 2^62 * 5 too.
    const std::string mhead = "MeshVersionFormatted 2\nDimension 3\nVertices\n1\n0 0 0 0\n";
    p = write(dir, "min.mesh", mhead + "Hexahedra\n1\n-9223372036854775808 1 1 1 1 1 1 1 0\nEnd\n");
    CHECK_THROWS_WITH(read_medit(p), Catch::Contains("min.mesh:8: hexahedron 1: corner index -9223372036854775808 is outside 1..1"));
    p = write(dir, "tri.mesh", mhead + "Triangles\n4611686018427387904\nEnd\n");
    CHECK_THROWS_WITH(read_medit(p), Catch::Contains("Triangles count is 4611686018427387904, but only"));
    p = write(dir, "neg.mesh", mhead + "Hexahedra\n-3\nEnd\n");
    CHECK_THROWS_WITH(read_medit(p), Catch::Contains("the hexahedron count is negative (-3)"));
    std::filesystem::remove_all(dir);
}

TEST_CASE("hex_mesh: a second MEDIT Vertices section and non-finite coordinates are refused by line", "[hex_mesh][errors]") {
    // Issue 40: a second Vertices section after the hexahedra resized the
    // points after the corners were range-checked (an out-of-bounds read
    // in every later use); inf and nan were read as coordinates.
    const auto dir = fixtures::temp_dir();
    const std::string cube = "MeshVersionFormatted 2\nDimension 3\nVertices\n8\n0 0 0 0\n1 0 0 0\n1 1 0 0\n0 1 0 0\n0 0 1 0\n1 0 1 0\n1 1 1 0\n0 1 1 0\n"
                             "Hexahedra\n1\n1 2 3 4 5 6 7 8 0\n";
    auto p = write(dir, "again.mesh", cube + "Vertices\n1\n0 0 0 0\nEnd\n");
    CHECK_THROWS_WITH(read_medit(p), Catch::Contains("again.mesh:16: a second Vertices section (the first is at line 3)"));
    CHECK(read_medit(write(dir, "once.mesh", cube + "End\n")).points.size() == 8);
    std::string bad = cube;
    bad.replace(bad.find("1 1 1 0"), 7, "1 inf 1 0");
    p = write(dir, "inf.mesh", bad);
    CHECK_THROWS_WITH(read_medit(p), Catch::Contains("inf.mesh:11: a coordinate of vertex 7 is not a finite number (\"inf\")"));
    std::string points = kPoints;
    points.replace(points.find("1 1 1"), 5, "1 nan 1");
    p = write(dir, "nan.vtk", kHead + points + "CELLS 1 9\n8 0 1 2 3 4 5 6 7\nCELL_TYPES 1\n12\n");
    CHECK_THROWS_WITH(read_vtk(p), Catch::Contains("nan.vtk:"));
    CHECK_THROWS_WITH(read_vtk(p), Catch::Contains("is not a finite number (\"nan\")"));
    std::filesystem::remove_all(dir);
}

TEST_CASE("hex_mesh: VTK voxels in their own corner order, and files with CR-only line ends", "[hex_mesh]") {
    // Issue 40: a unit voxel (type 11: corners x fastest, then y, then z)
    // was read in hex order, "inverted" at -0.7071; a file with CR-only
    // line ends was one line ("only 0 bytes are left").
    const auto dir = fixtures::temp_dir();
    auto p = write(dir, "voxel.vtk", kHead + "POINTS 8 double\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n0 0 1\n1 0 1\n0 1 1\n1 1 1\nCELLS 1 9\n8 0 1 2 3 4 5 6 7\nCELL_TYPES 1\n11\n");
    HexMesh v = read_vtk(p, true);
    REQUIRE(v.hexes.size() == 1);
    CHECK(v.hexes[0] == std::array<int, 8>{0, 1, 3, 2, 4, 5, 7, 6});
    CHECK(inverted_hexes(v).empty());
    REQUIRE(v.warnings.size() == 1);
    CHECK(v.warnings[0] == p + ": read 1 voxels (cell type 11) as hexahedra, in the voxel's corner order");
    std::string cube = kHead + kPoints + "CELLS 1 9\n8 0 1 2 3 4 5 6 7\nCELL_TYPES 1\n12\n";
    std::string cr = cube, crlf;
    std::replace(cr.begin(), cr.end(), '\n', '\r');
    for (char c : cube) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
    CHECK(read_vtk(write(dir, "cr.vtk", cr)).hexes.size() == 1);
    CHECK(read_vtk(write(dir, "crlf.vtk", crlf)).hexes.size() == 1);
    std::string bad = cr;
    bad.replace(bad.find("1 1 1"), 5, "1 x 1");
    CHECK_THROWS_WITH(read_vtk(write(dir, "crbad.vtk", bad)), Catch::Contains("crbad.vtk:12: expected a coordinate of point 6, got \"x\""));
    std::filesystem::remove_all(dir);
}

TEST_CASE("hex_mesh: positions gathered into a flat vector and scattered back", "[hex_mesh]") {
    HexMesh g = fixtures::grid(1, 1, 1);  // the unit cube, vertex (i, j, k) at i + 2 j + 4 k
    const std::vector<int> v{7, 1};
    auto x = gather_positions(g, v);
    CHECK(x == std::vector<double>{1, 1, 1, 1, 0, 0});
    x[0] = 5;
    x[5] = -2;
    scatter_positions(g, v, x);
    CHECK(g.points[7] == std::array<double, 3>{5, 1, 1});
    CHECK(g.points[1] == std::array<double, 3>{1, 0, -2});
    CHECK(g.points[0] == std::array<double, 3>{0, 0, 0});
    CHECK(gather_positions(g, {}).empty());
}
