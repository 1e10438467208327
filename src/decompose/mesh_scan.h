// mesh_scan.h - the scan report of a hex mesh: its singular structure, the
// type of every node and the first split of its decomposition.
#pragma once

#include <iosfwd>
#include <string>

#include <nlohmann/json.hpp>

#include "vtk_mesh.h"

namespace hexnode {

/// Scan the hex mesh at `path` (any format of mesh_format.h). Recipes come
/// from the database at db_path when it exists, else they are found on the
/// fly (and a warning says so; db_path "" means on the fly, silently).
/// Returns the report (hexnode scan --json): {file, hexes, vertices,
/// ignored_cells, first_vertex_number, warnings, inverted_hexes,
/// singular_edges, nodes: [{vertex, position, signature, key, recipe,
/// splits, recipe_source} or {vertex, position, signature: "", error}],
/// curves: [{valence, closed, edges, ends: [{vertex, kind}, {vertex,
/// kind}]}], summary: {nodes_per_signature, closed_curves,
/// curves_per_valence, curve_ends}}. Vertex numbers are the file's own
/// (first_vertex_number: 1 for MEDIT, 0 for VTK). An end's kind is "node",
/// "boundary", "closed" (both ends of a closed curve, at the vertex where
/// it was cut open) or "interior" (an open end at an interior vertex with
/// one singular edge: a broken mesh); curve_ends counts the curves by the
/// pair of kinds ("boundary-node", "node-node", "closed", ...). Throws InputError for
/// an unreadable mesh or a face shared by more than two hexes. Cost: the
/// mesh's size, plus one canonical form and one recipe per node.
nlohmann::json scan_mesh(const std::string& path, bool strict, const std::string& db_path, bool drop_cells = false);

class CertificateDb;

/// The same report for a mesh in memory; `name` fills "file", db may be null.
nlohmann::json scan_hex_mesh(const HexMesh& m, const std::string& name, CertificateDb* db);

/// What a viewer colours a scanned mesh by, with no filter (scan
/// --annotate, Python's annotate): point data node_type (0 at a vertex that
/// is not a node, else k >= 1 for legend[k - 1], its signature, or
/// "invalid" where its link is no sphere) and curve_valence (at a vertex
/// on one singular curve, away from nodes, the valence of its singular
/// edges; 0 elsewhere), cell data scaled_jacobian (8 corners,
/// mesh_quality.h). `report` is scan_hex_mesh's report of m. Cost O(size).
struct ScanFields {
    MeshFields fields;
    std::vector<std::string> legend;  ///< node signatures, as in the summary's nodes_per_signature
};
ScanFields scan_fields(const HexMesh& m, const nlohmann::json& report);

/// The report as the text hexnode scan prints: a summary line, nodes per
/// signature, curves per valence, and a table of the nodes.
void write_scan_text(const nlohmann::json& report, std::ostream& out);

}  // namespace hexnode
