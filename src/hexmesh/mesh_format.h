// mesh_format.h - the hex mesh formats hexnode reads and writes, by file
// extension: the one registry every command uses.
//
//   name     extension  first   reader, writer          encodings written     point and
//                       vertex                                                  cell data
//   VTK      .vtk       0       read_vtk, write_vtk     ascii (default),      yes
//                               (legacy; vtk_mesh.h)    binary
//   VTK XML  .vtu       0       read_vtu, write_vtu     zlib (default),       yes
//                               (vtk_mesh.h)            binary, ascii
//   MEDIT    .mesh      1       read_medit, write_medit ascii                 no
//                               (hex_mesh.h)
//   Gmsh     .msh       1       read_gmsh, write_gmsh   ascii                 no
//                               (MSH 4.1; gmsh_mesh.h)
//   OpenVolumeMesh .ovm 0       read_ovm, write_ovm     ascii                 no
//                               (OVM ASCII; ovm_mesh.h)
//
// Every reader reads every encoding its format has (vtk_mesh.h). Adding a
// format means one row in mesh_format.cpp and its reader and writer (a
// header of its own, as gmsh_mesh.h).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "hex_mesh.h"
#include "vtk_mesh.h"

namespace hexnode {

/// What a writer is asked for besides the mesh.
struct MeshWriteOptions {
    std::string title;                                 ///< the file's title or comment line
    MeshEncoding encoding = MeshEncoding::automatic;   ///< the format's default unless set
    const MeshFields* fields = nullptr;                ///< point and cell data (VTK formats only)
};

struct MeshFormat {
    const char* name;       ///< "VTK"
    const char* extension;  ///< ".vtk" (lower case, with the dot)
    int first_vertex_number;  ///< what the file calls its first vertex (HexMesh::first_index)
    HexMesh (*read)(const std::string& path, bool strict);
    /// Writes m; the encoding is one of `encodings` (or automatic), the
    /// fields only where `fields` says the format carries them.
    void (*write)(const HexMesh& m, std::ostream& out, const MeshWriteOptions& o);
    const char* encodings;  ///< "ascii, binary": the encodings written, the default first
    bool fields;            ///< point and cell data written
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

/// Read a hex mesh in the format its extension names. A mesh with volume
/// cells that are not hexahedra (tetrahedra, prisms, ...) is refused
/// unless drop_cells: dropping them changes the part (InputError naming the
/// path, the count and the first cells); with strict, any cell that is not
/// a hexahedron is refused by its reader. Throws InputError naming the
/// path for an unknown extension, and the reader's errors.
HexMesh read_hex_mesh(const std::string& path, bool strict = false, bool drop_cells = false);

/// Write m in the format the extension of `path` names (the stream is the
/// caller's, e.g. an AtomicFile's). Throws InputError, before writing
/// anything, for an unknown extension, an encoding the format does not
/// have, or fields given to a format that carries none.
void write_hex_mesh(const HexMesh& m, const std::string& path, std::ostream& out, const std::string& title);
void write_hex_mesh(const HexMesh& m, const std::string& path, std::ostream& out, const MeshWriteOptions& o);

}  // namespace hexnode
