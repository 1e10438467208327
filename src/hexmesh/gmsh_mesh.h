// gmsh_mesh.h - Gmsh's MSH 4.1 ASCII format, hexahedral meshes.
//
// The sections read: $MeshFormat (version 4.1, file type 0 = ASCII),
// $Nodes (entity blocks of node tags, then their coordinates, parametric
// coordinates skipped) and $Elements (entity blocks; element type 5 is the
// 8-node hexahedron, whose corner order is VTK's, hex_mesh.h). Every other
// section ($Entities, $PhysicalNames, $NodeData, ...) is skipped to its
// $End line. Points, lines, triangles and quadrangles (element types 15, 1,
// 2, 3: boundary entities) are dropped silently; any other element is
// counted in ignored_cells with a warning, or refused when strict.
//
// Node tags may be any positive numbers: the mesh numbers its vertices in
// the order of the $Nodes section, and HexMesh::first_index is 1, so that
// reports name vertex k as tag k when the tags are 1..N in order (the file
// writes them so; otherwise a warning says reports use the file's order).
#pragma once

#include <iosfwd>
#include <string>

#include "hex_mesh.h"

namespace hexnode {

/// Read a MSH 4.1 ASCII file. Throws InputError naming the file, line and
/// problem: another version or a binary file (by name), a missing or
/// repeated section, counts that disagree or exceed the file, a node tag
/// repeated or an element naming an unknown one, a repeated corner, no
/// hexahedra. Cost O(file size + nodes log nodes).
HexMesh read_gmsh(const std::string& path, bool strict = false);

/// Write m as MSH 4.1 ASCII: one volume entity (its bounding box), node
/// tags 1..N, hexahedra (type 5) tagged 1..H. The title is not written
/// (the format has no comment line). Throws std::logic_error for a
/// non-finite coordinate. Cost O(size of m).
void write_gmsh(const HexMesh& m, std::ostream& out, const std::string& title);

}  // namespace hexnode
