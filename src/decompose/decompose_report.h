// decompose_report.h - the JSON report of a decomposition (decompose
// --json, and the Python module's decompose()).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "decomposition.h"

namespace hexnode {

/// The report of r: {input, output (null when not written), nodes_before,
/// potential_before, inflations: [{node, signature, key, split,
/// split_source, sheet_faces, closed_at, nodes_passed: [{vertex, before,
/// after}], nodes_after, potential_after, offset, backtracks, rejected} and,
/// where they apply, crossing_edges, triple_points, escape,
/// untangled_rings, placed_by_relaxation, relaxed_before], complete,
/// nodes_left, stop_reason, rejected, candidates_tried, restarts, result:
/// {hexes, vertices, nodes, curves, summary}, stages: [{stage, nodes,
/// hexes, inverted, min_scaled_jacobian, boundary_to_input,
/// input_to_boundary, input_features, input_features_kept,
/// base_complex_blocks, seconds}], keep_shape} and, only where nonzero,
/// relaxations, placement_relaxations, boundary_distance,
/// placements_too_far, interrupted. `result_scan` is scan_hex_mesh's report of r.mesh
/// (mesh_scan.h). Cost O(size of r).
/// One step as the report's "inflations" list gives it.
nlohmann::json step_report(const DecomposeStep& s);

nlohmann::json decompose_report(const DecomposeResult& r, const std::string& input, const std::string& output, const nlohmann::json& result_scan,
                                bool keep_shape);

}  // namespace hexnode
