#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "error.h"
#include "fixtures.h"
#include "local_mesh.h"
#include "mesh_format.h"
#include "mesh_quality.h"
#include "mesh_scan.h"
#include "ovm_mesh.h"

using namespace hexnode;

namespace {

std::string write_file(const std::string& dir, const std::string& text) {
    const std::string path = dir + "/m.ovm";
    std::ofstream(path) << text;
    return path;
}

/// An OVM file of polyhedra given as half-face vertex loops (the test's own
/// encoder: edges and faces numbered as met, a face's first loop its
/// half-face 2f).
std::string ovm_text(const std::vector<std::array<double, 3>>& points, const std::vector<std::vector<std::vector<int>>>& cells) {
    std::map<std::pair<int, int>, int> edge;
    std::vector<std::pair<int, int>> edges;
    std::map<std::vector<int>, int> face;
    std::vector<std::vector<int>> faces;
    std::ostringstream polys;
    for (const auto& c : cells) {
        polys << c.size();
        for (const auto& loop : c) {
            std::vector<int> key = loop;
            std::sort(key.begin(), key.end());
            auto [it, fresh] = face.try_emplace(key, static_cast<int>(faces.size()));
            if (fresh) faces.push_back(loop);
            const auto& f = faces[static_cast<size_t>(it->second)];
            const size_t at = static_cast<size_t>(std::find(f.begin(), f.end(), loop[0]) - f.begin());
            polys << " " << 2 * it->second + (f[(at + 1) % f.size()] == loop[1] ? 0 : 1);
        }
        polys << "\n";
    }
    std::ostringstream fs;
    for (const auto& f : faces) {
        fs << f.size();
        for (size_t i = 0; i < f.size(); ++i) {
            const int a = f[i], b = f[(i + 1) % f.size()];
            auto [it, fresh] = edge.try_emplace({std::min(a, b), std::max(a, b)}, static_cast<int>(edges.size()));
            if (fresh) edges.push_back({a, b});
            fs << " " << 2 * it->second + (edges[static_cast<size_t>(it->second)].first == a ? 0 : 1);
        }
        fs << "\n";
    }
    std::ostringstream out;
    out << "OVM ASCII\nVertices\n" << points.size() << "\n";
    for (const auto& p : points) out << p[0] << " " << p[1] << " " << p[2] << "\n";
    out << "Edges\n" << edges.size() << "\n";
    for (const auto& [a, b] : edges) out << a << " " << b << "\n";
    out << "Faces\n" << faces.size() << "\n" << fs.str() << "Polyhedra\n" << cells.size() << "\n" << polys.str();
    return out.str();
}

/// A unit cube in OpenVolumeMesh's vertex order (its HexahedralMesh's
/// add_cell figure: front face 0 1 2 3 counter-clockwise seen from the
/// front, 4 behind 0, 7 behind 1, 6 behind 2, 5 behind 3) and its half-faces
/// as OpenVolumeMesh makes them from that order.
const std::vector<std::array<double, 3>> kCube = {{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}, {0, 1, 0}, {0, 1, 1}, {1, 1, 1}, {1, 1, 0}};
const std::vector<std::vector<int>> kCubeHalfFaces = {{3, 2, 1, 0}, {7, 6, 5, 4}, {1, 2, 6, 7}, {4, 5, 3, 0}, {1, 7, 4, 0}, {2, 3, 5, 6}};

}  // namespace

TEST_CASE("ovm_mesh: OpenVolumeMesh's own hexahedron reads as a positive hex", "[ovm_mesh]") {
    const std::string dir = fixtures::temp_dir();
    const HexMesh m = read_ovm(write_file(dir, ovm_text(kCube, {kCubeHalfFaces})));
    REQUIRE(m.hexes.size() == 1);
    CHECK(hex_scaled_jacobian(m, 0) == Approx(1));  // not inverted: the half-faces point in
    // Any order of the half-faces gives the same hex (up to its symmetry), still positive.
    std::vector<std::vector<int>> shuffled = {kCubeHalfFaces[4], kCubeHalfFaces[2], kCubeHalfFaces[0], kCubeHalfFaces[5], kCubeHalfFaces[1], kCubeHalfFaces[3]};
    const HexMesh s = read_ovm(write_file(dir, ovm_text(kCube, {shuffled})));
    CHECK(hex_scaled_jacobian(s, 0) == Approx(1));
    std::filesystem::remove_all(dir);
}

TEST_CASE("ovm_mesh: written and read back, with OpenVolumeMesh's half-face order", "[ovm_mesh]") {
    const std::string dir = fixtures::temp_dir();
    for (const HexMesh& m : {fixtures::grid(2, 3, 1), local_mesh(fixtures::from(fixtures::triaugmented_prism()))}) {
        std::ostringstream out;
        write_ovm(m, out, "ignored");
        const std::string text = out.str();
        CHECK(text.rfind("OVM ASCII\nVertices\n", 0) == 0);
        const HexMesh back = read_hex_mesh(write_file(dir, text), true);
        CHECK(back.points == m.points);  // 17 digits: exact
        CHECK(fixtures::same_hexes_up_to_turn(m.hexes, back.hexes));
        CHECK(back.hexes[0] == m.hexes[0]);  // the first hex owns its faces' loops: exactly as written
        CHECK(min_scaled_jacobian(back) == min_scaled_jacobian(m));
        CHECK(back.warnings.empty());
    }
    // One hex: 8 vertices, 12 edges, 6 faces, its half-faces XF..ZB as in ovm_mesh.h's table.
    std::ostringstream out;
    write_ovm(fixtures::grid(1, 1, 1), out, "");
    CHECK(out.str().find("Edges\n12\n") != std::string::npos);
    CHECK(out.str().find("Faces\n6\n") != std::string::npos);
    CHECK(out.str().find("Polyhedra\n1\n6 0 2 4 6 8 10\n") != std::string::npos);
    std::filesystem::remove_all(dir);
}

TEST_CASE("ovm_mesh: bad files are named with the line and refused", "[ovm_mesh]") {
    const std::string dir = fixtures::temp_dir();
    auto error = [&](const std::string& text, bool strict = false) {
        try {
            read_ovm(write_file(dir, text), strict);
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("(accepted)");
    };
    const std::string p = dir + "/m.ovm:";
    const std::string good = ovm_text(kCube, {kCubeHalfFaces});
    CHECK(error("PLY ascii\n") == p + "1: not an OpenVolumeMesh file (it does not start with \"OVM ASCII\")");
    CHECK(error("OVM BINARY\n") == p + "1: binary OVM is not supported (write it as OVM ASCII)");
    CHECK(error("OVM ASCII\nVertices\n2\n0 0 0\n1 1 1\nEdges\n1\n0 5\n") == p + "8: a vertex of edge 0 5 is outside 0..1");
    CHECK(error("OVM ASCII\nVertices\n2\n0 0 0\n1 1 1\nEdges\n1\n1 1\n") == p + "8: edge 0 joins vertex 1 to itself");
    CHECK(error("OVM ASCII\nVertices\n3\n0 0 0\n1 0 0\n0 1 0\nEdges\n3\n0 1\n1 2\n2 0\nFaces\n1\n3 0 3 4\n") ==
          p + "14: face 0: its half-edges do not form a loop (half-edge 0 ends at vertex 1, the next starts at 2)");
    CHECK(error("OVM ASCII\nVertices\n1000000\n0 0 0\n") == p + "3: the vertex count is 1000000, but only 6 bytes are left in the file");
    // A half-face turned the other way: no longer a closed, oriented surface.
    auto flipped = kCubeHalfFaces;
    std::reverse(flipped[2].begin(), flipped[2].end());
    CHECK(error(ovm_text(kCube, {kCubeHalfFaces, flipped})) ==
          p + "37: polyhedron 1: its six quadrilateral half-faces do not close into a consistently oriented hexahedron");
    // A tetrahedron among the cells: dropped with a warning, or refused when strict.
    const std::vector<std::array<double, 3>> tet_points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    CHECK(error(ovm_text(tet_points, {{{0, 1, 2}, {0, 3, 1}, {1, 3, 2}, {0, 2, 3}}})) == p + "24: no hexahedra");
    CHECK(error(ovm_text(tet_points, {{{0, 1, 2}, {0, 3, 1}, {1, 3, 2}, {0, 2, 3}}}), true) ==
          p + "24: polyhedron 0 is not a hexahedron (4 half-faces), and --strict is on");
    auto points = kCube;
    points.insert(points.end(), tet_points.begin(), tet_points.end());
    const HexMesh mixed = read_ovm(write_file(dir, ovm_text(points, {kCubeHalfFaces, {{8, 9, 10}, {8, 11, 9}, {9, 11, 10}, {8, 10, 11}}})));
    CHECK(mixed.hexes.size() == 1);
    CHECK(mixed.ignored_cells == 1);
    CHECK(mixed.warnings == std::vector<std::string>{dir + "/m.ovm: ignored 1 polyhedra that are not hexahedra"});
    CHECK(error(good.substr(0, good.size() - 4)).find("unexpected end of file") != std::string::npos);
    std::filesystem::remove_all(dir);
}

TEST_CASE("ovm_mesh: every shared mesh is the same mesh through .ovm (each hex up to a turn about its axis)", "[ovm_mesh][shared]") {
    const auto files = fixtures::shared_mesh_files_or_skip();
    if (files.empty()) return;
    const std::string dir = fixtures::temp_dir();
    for (const std::string& path : files) {
        INFO(path);
        const HexMesh m = read_hex_mesh(path);
        std::ostringstream out;
        write_ovm(m, out, "");
        HexMesh r = read_ovm(write_file(dir, out.str()));
        CHECK(r.points == m.points);
        CHECK(fixtures::same_hexes_up_to_turn(m.hexes, r.hexes));
        HexMesh same = m;
        same.first_index = 0;
        CHECK(scan_hex_mesh(r, "", nullptr)["nodes"] == scan_hex_mesh(same, "", nullptr)["nodes"]);
    }
    CHECK(files.size() >= 14);
    std::filesystem::remove_all(dir);
}
