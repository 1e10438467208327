#include "hex_mesh.h"

#include <filesystem>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "error.h"
#include "mesh_tokens.h"

namespace hexnode {

const int kHexFace[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
const int kHexEdge[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
const int kCornerFrame[8][3] = {{1, 3, 4}, {2, 0, 5}, {3, 1, 6}, {0, 2, 7},
                                {7, 5, 0}, {4, 6, 1}, {5, 7, 2}, {6, 4, 3}};

namespace {
using mesh_text::Tokens;
using mesh_text::check_corners;
using mesh_text::corner_index;
}  // namespace

HexMesh read_medit(const std::string& path, bool strict) {
    Tokens tk(path);
    tk.medit_comments_ = true;
    HexMesh m;
    m.first_index = 1;
    std::string t;
    long vertices_line = 0;  // the line of the Vertices section, once read
    while (tk.next(t)) {
        if (t == "MeshVersionFormatted" || t == "Dimension") {
            long v = tk.integer(t + "'s value");
            if (t == "Dimension" && v != 3) tk.fail("Dimension " + std::to_string(v) + ", expected 3");
        } else if (t == "Vertices") {
            // One Vertices section: a second would change the points that
            // the hexahedra read so far were checked against.
            if (vertices_line) tk.fail("a second Vertices section (the first is at line " + std::to_string(vertices_line) + ")");
            vertices_line = tk.line();
            long n = tk.count("the vertex count", 8);  // "0 0 0 0\n"
            if (n > 100000000) tk.fail("absurd vertex count " + std::to_string(n));
            m.points.resize(n);
            for (long i = 0; i < n; ++i) {
                for (int k = 0; k < 3; ++k) m.points[i][k] = tk.real("a coordinate of vertex " + std::to_string(i + 1));
                tk.integer("the reference of vertex " + std::to_string(i + 1));
            }
        } else if (t == "Hexahedra") {
            if (!vertices_line) tk.fail("Hexahedra before Vertices");
            long n = tk.count("the hexahedron count", 18);  // "1 2 3 4 5 6 7 8 0\n"
            if (n > 100000000) tk.fail("absurd hexahedron count " + std::to_string(n));
            for (long i = 0; i < n; ++i) {
                std::array<int, 8> h{};
                const std::string who = "hexahedron " + std::to_string(i + 1);
                for (int k = 0; k < 8; ++k)
                    h[k] = corner_index(tk, tk.integer("a corner of " + who), static_cast<long>(m.points.size()), true, who);
                tk.integer("the reference of hexahedron " + std::to_string(i + 1));
                check_corners(tk, h, static_cast<long>(m.points.size()), i + 1);
                m.hexes.push_back(h);
            }
        } else if (t == "End") {
            break;
        } else {
            // Another section: a count, then rows we skip by the known widths.
            static const std::map<std::string, int> width{{"Edges", 3}, {"Triangles", 4}, {"Quadrilaterals", 5}, {"Quads", 5},
                                                          {"Tetrahedra", 5}, {"Prisms", 7}, {"Pyramids", 6},
                                                          {"Corners", 1}, {"Ridges", 1}, {"RequiredVertices", 1}};
            auto w = width.find(t);
            if (w == width.end()) tk.fail("unknown MEDIT section \"" + t + "\"");
            long n = tk.count(t + " count", 2L * w->second);  // entries of a number and a space
            if (n > 0 && strict && (t == "Tetrahedra" || t == "Prisms" || t == "Pyramids"))
                tk.fail(std::to_string(n) + " " + t + " and --strict is on");
            for (long i = 0; i < n * w->second; ++i) tk.integer("an entry of " + t);
            if (n > 0 && (t == "Tetrahedra" || t == "Prisms" || t == "Pyramids")) {
                m.ignored_cells += n;
                m.warnings.push_back(path + ": ignored " + std::to_string(n) + " " + t);
            }
        }
    }
    if (m.hexes.empty()) tk.fail("no Hexahedra");
    return m;
}

namespace {
/// Writers refuse a non-finite coordinate (an optimiser's failure must not
/// reach a file): std::logic_error naming the vertex.
void check_finite(const HexMesh& m) {
    for (size_t v = 0; v < m.points.size(); ++v)
        for (double x : m.points[v])
            if (!std::isfinite(x)) throw std::logic_error("refusing to write vertex " + std::to_string(v + m.first_index) + ": a coordinate is not finite");
}
}  // namespace

void write_medit(const HexMesh& m, std::ostream& out, const std::string& title) {
    check_finite(m);
    std::string comment = title;
    for (char& c : comment)
        if (c == '\n' || c == '\r') c = ' ';
    out << "# " << comment << "\nMeshVersionFormatted 2\nDimension 3\nVertices\n" << m.points.size() << "\n";
    out.precision(17);
    for (auto& p : m.points) out << p[0] << " " << p[1] << " " << p[2] << " 0\n";
    out << "Hexahedra\n" << m.hexes.size() << "\n";
    for (auto& h : m.hexes) {
        for (int c : h) out << c + 1 << " ";
        out << "0\n";
    }
    out << "End\n";
}

std::vector<int> inverted_hexes(const HexMesh& m) {
    std::vector<int> bad;
    for (size_t i = 0; i < m.hexes.size(); ++i) {
        const auto& h = m.hexes[i];
        for (int c = 0; c < 8; ++c) {
            const auto& o = m.points[h[c]];
            std::array<std::array<double, 3>, 3> e{};
            for (int k = 0; k < 3; ++k)
                for (int j = 0; j < 3; ++j) e[k][j] = m.points[h[kCornerFrame[c][k]]][j] - o[j];
            double det = e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) - e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
                         e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
            if (!(det > 0)) {
                bad.push_back(static_cast<int>(i));
                break;
            }
        }
    }
    return bad;
}

void check_faces(const HexMesh& m) {
    const auto& F = kHexFace;
    std::map<std::array<int, 4>, std::vector<int>> faces;
    for (size_t i = 0; i < m.hexes.size(); ++i)
        for (auto& f : F) {
            std::array<int, 4> q{m.hexes[i][f[0]], m.hexes[i][f[1]], m.hexes[i][f[2]], m.hexes[i][f[3]]};
            std::sort(q.begin(), q.end());
            auto& v = faces[q];
            v.push_back(static_cast<int>(i));
            if (v.size() > 2)
                throw InputError("the face (" + std::to_string(q[0]) + "," + std::to_string(q[1]) + "," + std::to_string(q[2]) + "," +
                                 std::to_string(q[3]) + ") is shared by more than two hexes (" + std::to_string(v[0]) + ", " +
                                 std::to_string(v[1]) + ", " + std::to_string(v[2]) + ")");
        }
}

std::vector<double> gather_positions(const HexMesh& m, const std::vector<int>& vertices) {
    std::vector<double> x(3 * vertices.size());
    for (size_t i = 0; i < vertices.size(); ++i)
        for (int j = 0; j < 3; ++j) x[3 * i + j] = m.points[vertices[i]][j];
    return x;
}

void scatter_positions(HexMesh& m, const std::vector<int>& vertices, const std::vector<double>& x) {
    for (size_t i = 0; i < vertices.size(); ++i)
        for (int j = 0; j < 3; ++j) m.points[vertices[i]][j] = x[3 * i + j];
}

}  // namespace hexnode
