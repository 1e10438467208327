// hexnode compare: how far two hex meshes' boundaries are apart, both ways,
// whether their feature edges match, and their quality side by side
// (shape_comparison.h).
#include <cstdio>
#include <iostream>
#include <memory>

#include "commands.h"
#include "error.h"
#include "mesh_format.h"
#include "mesh_quality.h"
#include "mesh_scan.h"
#include "shape_comparison.h"

namespace hexnode::cli {

void add_compare(CLI::App& app) {
    auto* cmd = app.add_subcommand("compare", "Two hex meshes' shapes (two-sided boundary distance, feature edges kept) and quality side by side");
    struct Opt {
        std::string a, b;
        double angle = 30, tolerance = 0.005;
        bool json = false, strict = false, drop_cells = false;
    };
    auto o = std::make_shared<Opt>();
    cmd->add_option("reference", o->a, "the reference mesh (the input of a decomposition)")->required();
    cmd->add_option("mesh", o->b, "the mesh compared with it")->required();
    cmd->add_option("--feature-angle", o->angle, "feature edges: boundary edges whose quads meet at this angle or more (degrees)")
        ->capture_default_str()
        ->check(CLI::Range(0.001, 179.999));
    cmd->add_option("--tolerance", o->tolerance, "a feature sample is kept within this fraction of the reference's diagonal of a feature edge")
        ->capture_default_str()
        ->check(CLI::Range(0.0, 1.0));
    cmd->add_flag("--strict", o->strict, "reject cells that are not hexahedra");
    cmd->add_flag("--drop-cells", o->drop_cells, "read the hexahedra alone, dropping the other volume cells (tetrahedra, prisms, ...), which are refused by default: the part then changes");
    cmd->add_flag("--json", o->json, "JSON output");
    cmd->callback([o] {
        const HexMesh a = read_hex_mesh(o->a, o->strict, o->drop_cells), b = read_hex_mesh(o->b, o->strict, o->drop_cells);
        for (const HexMesh* m : {&a, &b})
            for (auto& w : m->warnings) std::cerr << "hexnode: warning: " << w << "\n";
        if (a.hexes.empty() || b.hexes.empty()) throw InputError((a.hexes.empty() ? o->a : o->b) + ": the mesh has no hexes");
        const ShapeComparison c = compare_shapes(a, b, o->angle, o->tolerance);
        auto side = [](const HexMesh& m, const std::string& path) {
            auto s = scan_hex_mesh(m, path, nullptr);
            return nlohmann::json{{"mesh", path},
                                  {"hexes", m.hexes.size()},
                                  {"nodes", s["nodes"].size()},
                                  {"inverted", inverted_hexes(m).size()},
                                  {"min_scaled_jacobian", min_scaled_jacobian(m)}};
        };
        const nlohmann::json ja = side(a, o->a), jb = side(b, o->b);
        if (o->json) {
            std::cout << nlohmann::json{{"reference", ja},
                                        {"mesh", jb},
                                        {"diagonal", c.diagonal},
                                        {"mesh_to_reference", c.b_to_a},
                                        {"reference_to_mesh", c.a_to_b},
                                        {"hausdorff", c.hausdorff()},
                                        {"feature_angle", c.feature_angle},
                                        {"tolerance", c.tolerance},
                                        {"reference_features", c.a_features},
                                        {"reference_features_kept", c.a_features_kept},
                                        {"mesh_features", c.b_features},
                                        {"mesh_features_matched", c.b_features_kept}}
                             .dump(2)
                      << "\n";
            return;
        }
        for (const auto* j : {&ja, &jb})
            std::cout << format("%s: %ld hexes, %ld nodes, %ld inverted, minimum scaled Jacobian %.4f\n", (*j)["mesh"].get<std::string>().c_str(),
                          (*j)["hexes"].get<long>(), (*j)["nodes"].get<long>(), (*j)["inverted"].get<long>(), (*j)["min_scaled_jacobian"].get<double>());
        std::cout << format(
                      "boundary distance (over the reference's diagonal %.4g): mesh to reference %.3f%%, reference to mesh %.3f%% (two-sided %.3f%%)\n"
                      "feature edges (%.0f degrees): %ld of the reference's %ld kept within %.2f%%; %ld of the mesh's %ld on a reference feature\n",
                      c.diagonal, 100 * c.b_to_a, 100 * c.a_to_b, 100 * c.hausdorff(), c.feature_angle, c.a_features_kept, c.a_features,
                      100 * c.tolerance, c.b_features_kept, c.b_features);
    });
}

}  // namespace hexnode::cli
