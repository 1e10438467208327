// Hex meshes: reading, singular structure, node types, local meshes.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <map>

#include "canonical.h"
#include "error.h"
#include "fixtures.h"
#include "generator.h"
#include "hex_mesh.h"
#include "mesh_format.h"
#include "local_mesh.h"
#include "signature.h"
#include "singular_graph.h"
#include "vtk_mesh.h"

using namespace hexnode;

namespace {
using fixtures::pad;

std::map<std::string, int> node_signatures(const HexMesh& m) {
    auto g = singular_graph(m);
    std::map<std::string, int> c;
    for (int v : g.nodes) ++c[signature_of(vertex_link(m, g, v)).str()];
    return c;
}

std::string write(const std::string& dir, const std::string& name, const std::string& text) {
    std::ofstream(dir + "/" + name) << text;
    return dir + "/" + name;
}
}  // namespace

TEST_CASE("scan: the local mesh of every type with n <= 9 scans back to its type", "[scan]") {
    GeneratorOptions o;
    o.max_n = 9;
    int nodes = 0, leaves = 0;
    generate(o, [&](const GeneratedMap& gm) {
        auto t = gm.to_triangulation();
        auto m = local_mesh(t);
        INFO(signature_of(t).str());
        CHECK(m.hexes.size() == static_cast<size_t>(t.num_faces()));
        CHECK(inverted_hexes(m).empty());
        check_faces(m);
        auto g = singular_graph(m);
        auto cls = classify(t).kind;
        if (cls == TypeClass::node) {
            ++nodes;
            REQUIRE(g.nodes == std::vector<int>{0});
            CHECK(canonical_key(vertex_link(m, g, 0)) == canonical_key(t));
            // The same link from the hexes at the vertex alone (in reverse
            // order: any order will do).
            std::vector<int> hexes(g.vertex_hexes[0].rbegin(), g.vertex_hexes[0].rend());
            std::vector<int> ends, ends_from_graph;
            CHECK(canonical_key(vertex_link(m, hexes, 0, &ends)) == canonical_key(t));
            vertex_link(m, g, 0, &ends_from_graph);
            CHECK(ends == ends_from_graph);
        } else {
            ++leaves;
            CHECK(g.nodes.empty());
        }
    });
    CHECK(nodes == 73 - 5);
    CHECK(leaves == 5);  // the octahedron and the bipyramids of valence 3, 5, 6, 7
}

TEST_CASE("scan: a padded tetrahedron built in code", "[scan]") {
    auto m = pad(local_mesh(fixtures::from(fixtures::tetrahedron())));
    CHECK(m.hexes.size() == 16);
    CHECK(inverted_hexes(m).empty());
    CHECK(node_signatures(m) == std::map<std::string, int>{{"(4,0,0)", 5}});
    auto g = singular_graph(m);
    std::map<int, int> per_valence;
    for (auto& c : g.curves) ++per_valence[c.valence];
    CHECK(per_valence == std::map<int, int>{{3, 14}});
    // The local mesh of the icosahedron, padded: one (0,0,12) node and twelve
    // nodes where the valence-5 curves meet the old boundary.
    auto ico = pad(local_mesh(fixtures::from(fixtures::gyroelongated_bipyramid(5))));
    auto sigs = node_signatures(ico);
    CHECK(sigs["(0,0,12)"] == 1);
}

TEST_CASE("scan: the meshes of ../shared/meshes have the listed nodes", "[scan][meshes]") {
    const std::string dir = fixtures::shared_meshes_or_skip();
    if (dir.empty()) return;
    using M = std::map<std::string, int>;
    const std::map<std::string, M> expected{
        {"unit.vtk", {}}, {"sing1.vtk", {{"(4,0,0)", 1}}}, {"sing2.vtk", {}}, {"sing3.vtk", {{"(2,2,2)", 1}}},
        {"tetpadded.vtk", {{"(4,0,0)", 5}}}, {"hex_ellipsoid_coarse.vtk", {{"(4,0,0)", 8}}}, {"hex_sphere.vtk", {{"(4,0,0)", 8}}},
        {"Lpadded.vtk", {{"(4,0,0)", 10}, {"(2,2,2)", 2}}}, {"Cpadded.vtk", {{"(4,0,0)", 12}, {"(2,2,2)", 4}}},
        {"cactus.mesh", {{"(4,0,0)", 16}, {"(2,2,2)", 8}}}, {"cube_minus_sphere.mesh", {{"(1,3,3)", 1}}},
        {"bone.mesh", {{"(4,0,0)", 14}, {"(2,2,2)", 4}}}, {"knob.mesh", {{"(4,0,0)", 6}, {"(2,2,2)", 8}, {"(1,3,3)", 8}}},
        {"lever_arm.mesh", {{"(4,0,0)", 6}, {"(2,2,2)", 14}, {"(1,3,3)", 2}, {"(0,4,4)", 2}}}};
    for (auto& [file, sigs] : expected) {
        INFO(file);
        auto m = read_hex_mesh(dir + "/" + file);
        CHECK(node_signatures(m) == sigs);
    }
}

TEST_CASE("scan: bad meshes are named and rejected", "[scan][errors]") {
    auto dir = fixtures::temp_dir();
    const std::string head = "# vtk DataFile Version 3.0\nt\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 8 double\n"
                             "0 0 0 1 0 0 1 1 0 0 1 0 0 0 1 1 0 1 1 1 1 0 1 1\n";
    CHECK_THROWS_WITH(read_vtk(write(dir, "a.vtk", head + "CELLS 1 9\n8 0 1 2 3 4 5 6 9\nCELL_TYPES 1\n12\n")),
                      Catch::Contains("hex 0: corner index 9 is outside 0..7"));
    CHECK_THROWS_WITH(read_vtk(write(dir, "b.vtk", head + "CELLS 1 9\n8 0 1 2 3 4 5 6 6\nCELL_TYPES 1\n12\n")),
                      Catch::Contains("hex 0: corner 6 is repeated"));
    CHECK_THROWS_WITH(read_vtk(write(dir, "c.vtk", head + "CELLS 1 9\n8 0 1 2 3\n")),
                      Catch::Contains("the cell list size is 9, but only 10 bytes are left in the file"));
    CHECK_THROWS_WITH(read_vtk(write(dir, "d.vtk", "hello\n")), Catch::Contains("not a legacy VTK file"));
    CHECK_THROWS_WITH(read_vtk(write(dir, "e.vtk", head + "CELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n9\n"), true),
                      Catch::Contains("cell 0 has type 9, not 12 (hexahedron), and --strict is on"));
    auto three = read_vtk(write(dir, "f.vtk", head + "CELLS 3 27\n8 0 1 2 3 4 5 6 7\n8 0 1 2 3 4 5 6 7\n8 0 1 2 3 4 5 6 7\nCELL_TYPES 3\n12\n12\n12\n"));
    CHECK_THROWS_WITH(check_faces(three), Catch::Contains("is shared by more than two hexes (0, 1, 2)"));
    auto inv = read_vtk(write(dir, "g.vtk", head + "CELLS 1 9\n8 0 3 2 1 4 7 6 5\nCELL_TYPES 1\n12\n"));
    CHECK(inverted_hexes(inv) == std::vector<int>{0});
    CHECK_THROWS_WITH(read_medit(write(dir, "h.mesh", "MeshVersionFormatted 1\nDimension 3\nVertices\n2\n0 0 0 0\n")),
                      Catch::Contains("unexpected end of file"));
    CHECK_THROWS_WITH(read_hex_mesh(dir + "/x.stl"), Catch::Contains("unknown mesh format"));
    std::filesystem::remove_all(dir);
}
