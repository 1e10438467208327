// decompose_report.cpp - see decompose_report.h.
#include "decompose_report.h"

namespace hexnode {

nlohmann::json step_report(const DecomposeStep& s) {
    nlohmann::json passed = nlohmann::json::array();
    for (auto& p : s.passed) passed.push_back({{"vertex", p.vertex}, {"before", p.before}, {"after", p.after}});
    nlohmann::json j{{"node", s.node},           {"signature", s.signature}, {"key", s.key},
                     {"split", s.split},         {"split_source", s.split_source}, {"sheet_faces", s.sheet_faces},
                     {"closed_at", s.closed_at}, {"nodes_passed", passed},   {"nodes_after", s.nodes_after},
                     {"potential_after", s.potential_after}, {"offset", s.offset}, {"backtracks", s.backtracks}, {"rejected", s.rejected}};
    if (s.crossing_edges) {  // only for sheets that cross themselves: the other logs stay as they were
        j["crossing_edges"] = s.crossing_edges;
        j["triple_points"] = s.triple_points;
    }
    if (s.escape) j["escape"] = true;  // only for escapes from dead ends (--escapes)
    if (s.rings > 1) j["untangled_rings"] = s.rings;  // only where a wider untangling placed it (--rings)
    if (s.placed_by_relaxation)  // only for placements by relaxation (--relax-placements)
        j["placed_by_relaxation"] = {{"min_scaled_jacobian_before", s.placement_min_before},
                                     {"min_scaled_jacobian_after", s.placement_min_after},
                                     {"boundary_drift", s.placement_boundary_drift},
                                     {"boundary_distance", s.placement_boundary_distance}};
    if (s.relaxed)                     // only after a relaxation (--relax)
        j["relaxed_before"] = {{"min_scaled_jacobian_before", s.relax_min_before},
                               {"min_scaled_jacobian_after", s.relax_min_after},
                               {"boundary_drift", s.relax_boundary_drift}};
    return j;
}

nlohmann::json decompose_report(const DecomposeResult& r, const std::string& input, const std::string& output, const nlohmann::json& result_scan,
                                bool keep_shape) {
    nlohmann::json j{{"input", input},
                     {"output", output.empty() ? nlohmann::json(nullptr) : nlohmann::json(output)},
                     {"nodes_before", r.nodes_before},
                     {"potential_before", r.potential_before},
                     {"inflations", nlohmann::json::array()},
                     {"complete", r.complete},
                     {"nodes_left", r.nodes_left},
                     {"stop_reason", r.stop_reason},
                     {"rejected", r.rejected},
                     {"candidates_tried", r.candidates_tried},
                     {"restarts", r.restarts},
                     {"result", {{"hexes", result_scan["hexes"]}, {"vertices", result_scan["vertices"]}, {"nodes", result_scan["nodes"].size()},
                                 {"curves", result_scan["curves"].size()}, {"summary", result_scan["summary"]}}}};
    for (auto& s : r.steps) j["inflations"].push_back(step_report(s));
    j["stages"] = nlohmann::json::array();
    for (auto& s : r.stages)
        j["stages"].push_back({{"stage", s.name},
                               {"nodes", s.nodes},
                               {"hexes", s.hexes},
                               {"inverted", s.inverted},
                               {"min_scaled_jacobian", s.min_sj},
                               {"boundary_to_input", s.to_input},
                               {"input_to_boundary", s.from_input},
                               {"input_features", s.features},
                               {"input_features_kept", s.features_kept},
                               {"base_complex_blocks", s.blocks},
                               {"seconds", s.seconds}});
    j["keep_shape"] = keep_shape;
    if (r.interrupted) j["interrupted"] = true;  // only where DecomposeOptions::stop ended it
    if (r.relaxations) j["relaxations"] = r.relaxations;  // only with --relax: the other logs stay as they were
    if (r.placement_relaxations) j["placement_relaxations"] = r.placement_relaxations;  // only where a dead end tried them
    if (r.boundary_distance > 0) j["boundary_distance"] = r.boundary_distance;            // only where the boundary moved
    if (r.placements_too_far) j["placements_too_far"] = r.placements_too_far;
    return j;
}

}  // namespace hexnode
