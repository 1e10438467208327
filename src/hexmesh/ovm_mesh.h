// ovm_mesh.h - OpenVolumeMesh's text format (.ovm, "OVM ASCII"), hexahedral
// meshes: what AlgoHex and other OpenVolumeMesh tools write.
//
// The file lists vertices, edges (two vertices each), faces (their half-
// edges: edge e gives half-edges 2e, from its first vertex to its second,
// and 2e + 1 back) and polyhedra (their half-faces: face f gives half-face
// 2f, its half-edges in order, and 2f + 1 the other way round). The
// half-faces of a polyhedron are oriented with their right-hand normals
// into it (OpenVolumeMesh's convention). Hexahedra as OpenVolumeMesh's
// HexahedralMesh orders their half-faces, in hexnode's corners (hex_mesh.h):
//
//   half-face  XF       XB       YF       YB       ZF       ZB
//   corners    1 2 3 0  7 6 5 4  3 2 6 7  4 5 1 0  3 7 4 0  2 1 5 6
//
// (each the face of kHexFace taken the other way round, so pointing in).
// The reader recovers a hexahedron from any order of its half-faces: the
// first gives corners 0 1 2 3 (from its last vertex: a hex whose XF face
// was first written by itself comes back as written; a hex that shares the
// face with one written before comes back turned about its axis, the same
// hex), the edges leaving them give 4 5 6 7.
// Anything after the Polyhedra section (properties) is skipped.
#pragma once

#include <iosfwd>
#include <string>

#include "hex_mesh.h"

namespace hexnode {

/// Read an OVM ASCII file. Polyhedra that are not hexahedra (not six
/// quadrilateral half-faces closing into a cube's topology) are counted in
/// ignored_cells with a warning, or refused when strict. Throws InputError
/// naming the file, line and problem: no "OVM ASCII" header, a missing
/// section, counts against the file's size, an index out of range, a face
/// whose half-edges do not form a loop, a polyhedron whose half-faces do
/// not close, no hexahedra. Cost O(file size).
HexMesh read_ovm(const std::string& path, bool strict = false);

/// Write m as OVM ASCII: its vertices, every edge and face once (in the
/// order first met, hex by hex), each hexahedron's half-faces in the order
/// XF, XB, YF, YB, ZF, ZB above. The title is not written (the format has
/// no comment). Throws std::logic_error for a non-finite coordinate. Cost
/// O(size of m x log).
void write_ovm(const HexMesh& m, std::ostream& out, const std::string& title);

}  // namespace hexnode
