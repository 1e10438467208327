// hex_mesh.h - hexahedral meshes: reading, writing, checking.
//
// Corner order (VTK_HEXAHEDRON, cell type 12; MEDIT's Hexahedra use the
// same order, 1-based) - the only place it is written down:
//
//          7--------6          corner | its three edges, as a right-handed
//         /|       /|                 | frame (a, b, c) when the hex is not
//        4--------5 |                 | inverted
//        | |      | |          0      | 1 3 4      4 | 7 5 0
//        | 3------|-2          1      | 2 0 5      5 | 4 6 1
//        |/       |/           2      | 3 1 6      6 | 5 7 2
//        0--------1            3      | 0 2 7      7 | 6 4 3
//
// Bottom face 0 1 2 3 is counter-clockwise seen from above (from 4 5 6 7).
// The six faces, each listed outward (its right-hand normal points out of
// the hex): 0: 0 3 2 1 (bottom), 1: 4 5 6 7 (top), 2: 0 1 5 4, 3: 1 2 6 5,
// 4: 2 3 7 6, 5: 3 0 4 7. The twelve edges, in kHexEdge's order: 0-1 1-2
// 2-3 3-0 (bottom), 4-5 5-6 6-7 7-4 (top), 0-4 1-5 2-6 3-7 (sides).
// Around a mesh vertex v, the corner of each hex at v contributes the triangle
// (a, b, c) of its frame to v's link T(v), counter-clockwise seen from outside
// the small sphere around v.
#pragma once

#include <array>
#include <iosfwd>
#include <string>
#include <vector>

namespace hexnode {

struct HexMesh {
    std::vector<std::array<double, 3>> points;
    std::vector<std::array<int, 8>> hexes;  ///< 0-based corner indices, VTK order
    long ignored_cells = 0;                 ///< volume cells that are not hexahedra, dropped (warned about)
    /// The number the file gives its first vertex: 0 in VTK and in meshes
    /// built in code, 1 in MEDIT. `points` and `hexes` are always 0-based;
    /// reports and messages add this to a vertex index, so that they name
    /// vertices as the file does.
    int first_index = 0;
    std::vector<std::string> warnings;
    /// The boundary patch of each hex's faces (by local face, kHexFace's
    /// order; -1 for an interior face), or empty: the labels through which
    /// a decomposition keeps the input's shape (boundary_features.h). Set
    /// by BoundaryFeatures::label, extended by inflate_sheet; no reader or
    /// writer touches it.
    std::vector<std::array<int, 6>> face_patch;
};

/// The frame table above: kCornerFrame[i] = the corners joined to corner i.
extern const int kCornerFrame[8][3];
/// The face table above: kHexFace[f] = the corners of face f, outward.
extern const int kHexFace[6][4];
/// The edge table above: kHexEdge[e] = the two corners of edge e.
extern const int kHexEdge[12][2];

/// MEDIT .mesh: one Vertices section, then Hexahedra sections (1-based,
/// reference tag last); other element sections are ignored (with a
/// warning) or rejected. Both readers refuse a coordinate that is not a
/// finite number, naming the line and the vertex.
HexMesh read_medit(const std::string& path, bool strict = false);

/// MEDIT .mesh (version 2, 1-based, reference 0) of the hexes; `title`
/// becomes a comment line. Throws std::logic_error, before writing
/// anything, for a non-finite coordinate (never written); cost O(size).
/// (The VTK formats: vtk_mesh.h.)
void write_medit(const HexMesh& m, std::ostream& out, const std::string& title);

/// Scaled Jacobian sign check: the hexes with a corner whose frame has
/// determinant <= 0 (inverted or degenerate), by index.
std::vector<int> inverted_hexes(const HexMesh& m);

/// Throws InputError naming the faces shared by more than two hexes.
void check_faces(const HexMesh& m);

/// Points and vectors of a mesh as 3-arrays, and the products the
/// optimisers' gradients are written in.
namespace vec3 {
using V3 = std::array<double, 3>;
inline V3 sub(const V3& a, const V3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline V3 cross(const V3& a, const V3& b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
inline double dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline V3 add(const V3& a, const V3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline V3 scale(const V3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
}  // namespace vec3

/// The coordinates of `vertices` (indices into m.points, assumed in range)
/// as one flat vector, x[3 i + j] = coordinate j of vertices[i]: the
/// variables of the optimisers. Cost O(vertices).
std::vector<double> gather_positions(const HexMesh& m, const std::vector<int>& vertices);
/// The inverse: put x (3 x vertices.size() values) back. Cost O(vertices).
void scatter_positions(HexMesh& m, const std::vector<int>& vertices, const std::vector<double>& x);

}  // namespace hexnode
