// mesh_format.h - the hex mesh formats hexnode reads and writes, by file
// extension: the one registry every command uses.
//
//   name   extension  first vertex  reader              writer
//   VTK    .vtk       0             read_vtk (legacy    write_vtk (legacy ASCII,
//                                   ASCII, cell 12)     cell type 12)
//   MEDIT  .mesh      1             read_medit          write_medit
//   Gmsh   .msh       1             read_gmsh (MSH 4.1  write_gmsh (MSH 4.1
//                                   ASCII, type 5)      ASCII; gmsh_mesh.h)
//
// Adding a format means one row in mesh_format.cpp and its reader and
// writer (hex_mesh.h, or a header of its own as gmsh_mesh.h).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "hex_mesh.h"

namespace hexnode {

struct MeshFormat {
    const char* name;       ///< "VTK"
    const char* extension;  ///< ".vtk" (lower case, with the dot)
    int first_vertex_number;  ///< what the file calls its first vertex (HexMesh::first_index)
    HexMesh (*read)(const std::string& path, bool strict);
    void (*write)(const HexMesh& m, std::ostream& out, const std::string& title);
};

/// Every format, in the table's order.
const std::vector<MeshFormat>& mesh_formats();

/// The format of a path by its extension (case-insensitive), or null.
/// Cost O(number of formats).
const MeshFormat* mesh_format_of(const std::string& path);

/// ".vtk, .mesh or .msh": the extensions, for help texts.
std::string mesh_extensions();
/// "expected .vtk, .mesh or .msh": the extensions, for messages.
std::string mesh_extensions_text();

/// Read a hex mesh in the format its extension names. Throws InputError
/// naming the path for an unknown extension, and the reader's errors.
HexMesh read_hex_mesh(const std::string& path, bool strict = false);

/// Write m in the format the extension of `path` names (the stream is the
/// caller's, e.g. an AtomicFile's). Throws InputError for an unknown
/// extension.
void write_hex_mesh(const HexMesh& m, const std::string& path, std::ostream& out, const std::string& title);

}  // namespace hexnode
