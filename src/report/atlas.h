// atlas.h - a static HTML site of node types and their decompositions.
//
// The atlas holds every type with n <= max_n (from the database, which must
// claim them complete), the paper's types, the node types met in the given
// hex meshes, and every type in the decomposition trees of those (so every
// link resolves). Layout of the output directory:
//
//   index.html            all types, sortable by n and by signature
//   atlas.css, atlas.js   style and the sorting script (no network needed)
//   atlas.json            manifest: one record per type, files included
//   types/<id>.html       a type's page: drawing, facts, recipe and its tree
//                         (inline SVG), where the type is met, commands
//   types/<id>.svg        its drawing (drawing.h)
//   types/<id>.vtk        its local hex mesh (local_mesh.h), when one was found
//   types/<id>-mesh.svg   that mesh rendered (mesh_picture.h), on the page
//
// <id> = n<n, two digits>-<signature counts joined by '.'>-<i>, e.g.
// n07-1.3.3-1, where i numbers the types of one signature by key (keys are
// graph6 and may hold characters unsafe in file names).
//
// Deterministic: the same database, options and meshes give byte-identical
// files (no dates or timings are written).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "option_range.h"

namespace hexnode {

class CertificateDb;

/// The accepted range of AtlasOptions::max_n (write_atlas() throws
/// InputError naming the field outside it; option_range.h).
inline constexpr OptionRange<int> kAtlasMaxN{"AtlasOptions::max_n", 4, 12};

struct AtlasOptions {
    int max_n = 9;                    ///< every type with n <= max_n (kAtlasMaxN)
    bool paper = true;                ///< the paper's types (paper_signatures())
    std::vector<std::string> meshes;  ///< hex meshes (any format of mesh_format.h) whose node types are added
    std::function<void(const std::string&)> progress;  ///< may be empty
};

struct AtlasReport {
    long types = 0;                 ///< pages written
    long enumerated = 0;            ///< types with n <= max_n
    long paper = 0, from_meshes = 0, from_recipes = 0;  ///< types with each reason to be there (a type may have several)
    long on_the_fly = 0;            ///< trees not taken from the database
    long local_meshes = 0;          ///< VTK files written
    std::vector<std::string> no_local_mesh;  ///< ids of types without one
    std::vector<std::string> warnings;       ///< e.g. non-manifold nodes in a mesh
};

/// Write the atlas into `dir` (created; an existing atlas there is replaced
/// as a whole: everything is written to a sibling temporary directory that
/// is renamed into place, so an interrupted run leaves the old atlas).
/// Throws InputError when max_n is outside 4..12, the database does not
/// claim every type with n <= max_n, a mesh cannot be read, or `dir` exists
/// and is not an atlas (no atlas.json), naming the problem. Cost: one tree,
/// two drawings and one local mesh per type; seconds for n <= 9.
AtlasReport write_atlas(CertificateDb& db, const std::string& dir, const AtlasOptions& o);

}  // namespace hexnode
