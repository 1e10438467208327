// The shape figures every mesh command's report ends with (commands.h).
#include "commands.h"
#include "mesh_format.h"

namespace hexnode::cli {

ShapeFigures shape_figures(const std::string& input_path, const HexMesh& input, const std::string& reference_path, const HexMesh& result,
                           double feature_angle, bool strict, bool drop_cells) {
    if (reference_path.empty()) return {input_path, compare_shapes(input, result, feature_angle)};
    return {reference_path, compare_shapes(read_hex_mesh(reference_path, strict, drop_cells), result, feature_angle)};
}

std::string shape_text(const ShapeFigures& f) {
    return format("boundary %.3f%% / %.3f%% off (to / from %s), features %ld of %ld kept", 100 * f.c.b_to_a, 100 * f.c.a_to_b, f.reference.c_str(),
                  f.c.a_features_kept, f.c.a_features);
}

void add_shape_json(nlohmann::json& j, const ShapeFigures& f) {
    j["reference"] = f.reference;
    j["boundary_to_input"] = f.c.b_to_a;
    j["input_to_boundary"] = f.c.a_to_b;
    j["input_features"] = f.c.a_features;
    j["input_features_kept"] = f.c.a_features_kept;
}

}  // namespace hexnode::cli
