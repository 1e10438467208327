// vtk_mesh.h - VTK's hex mesh formats, with point and cell data that a
// viewer colours with no filter:
//
//   format            extension  encodings (read and written)
//   legacy VTK        .vtk       ASCII; BINARY (big-endian, as the format
//                                says); file versions 2.0-4.2 (CELLS as
//                                counts and corners) and 5.1 (OFFSETS and
//                                CONNECTIVITY), read; 3.0 written
//   VTK XML           .vtu       ascii; binary (base64 inline); zlib-
//   UnstructuredGrid             compressed binary (vtkZLibDataCompressor);
//                                appended data, raw or base64, read; either
//                                byte order and header type read, little-
//                                endian UInt64 headers written
//
// Cells: hexahedra (VTK_HEXAHEDRON = 12) are kept; voxels (11) are read as
// hexahedra in the voxel's corner order; other cells with 8 corners are read
// as hexahedra (a warning says so) unless strict; cells of lower dimension
// (points, lines, triangles, quads: boundary annotations) are dropped; any
// other cell (a tetrahedron, a prism) is counted in HexMesh::ignored_cells
// with a warning naming the first ones, or refused when strict. Point,
// cell and field data are skipped on reading. Every failure is an InputError
// naming the file and the line (legacy, XML markup) or the byte offset
// (binary data).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "hex_mesh.h"

namespace hexnode {

/// One value per point or per cell, written as VTK point or cell data
/// (SCALARS in legacy files, a DataArray in .vtu): Float64, or Int32 when
/// `integer` (the values must then be integers).
struct MeshField {
    std::string name;            ///< no whitespace, quotes or '<', '>' and '&'
    std::vector<double> values;  ///< one per point, or one per hex
    bool integer = false;
};

struct MeshFields {
    std::vector<MeshField> point, cell;
    bool empty() const { return point.empty() && cell.empty(); }
};

/// How a writer encodes its data. automatic: the format's default (ASCII
/// for .vtk, so that files stay diffable; zlib-compressed binary for .vtu,
/// as VTK and meshio write it).
enum class MeshEncoding { automatic, ascii, binary, compressed };

/// "ascii", "binary", "zlib" (and "auto") -> MeshEncoding; InputError
/// listing the names otherwise.
MeshEncoding parse_mesh_encoding(const std::string& name);

/// Legacy VTK of any version and encoding above. Throws InputError naming
/// the file and line (or byte) for a bad header, counts, indices out of
/// range, a repeated corner, truncation or binary data cut short.
HexMesh read_vtk(const std::string& path, bool strict = false);

/// Legacy VTK (version 3.0) of the hexes, ASCII or BINARY (compressed is
/// refused: the legacy format has none), with the fields as POINT_DATA and
/// CELL_DATA. `title` is the title line (newlines become spaces). Throws
/// std::logic_error, before writing anything, for a non-finite coordinate
/// or a field of the wrong length. Cost O(size).
void write_vtk(const HexMesh& m, std::ostream& out, const std::string& title, MeshEncoding encoding = MeshEncoding::ascii,
               const MeshFields* fields = nullptr);

/// VTK XML UnstructuredGrid (.vtu), every encoding above, any number of
/// pieces (concatenated). Throws InputError as read_vtk, naming the file
/// and line of the element at fault, or the byte offset in the data.
HexMesh read_vtu(const std::string& path, bool strict = false);

/// .vtu of the hexes (`title` in a comment), ASCII, base64 binary or
/// zlib-compressed base64 binary (automatic: compressed), with the fields
/// as PointData and CellData. Throws as write_vtk. Cost O(size).
void write_vtu(const HexMesh& m, std::ostream& out, const std::string& title, MeshEncoding encoding = MeshEncoding::compressed,
               const MeshFields* fields = nullptr);

}  // namespace hexnode
