// hexnode untangle: move vertices until no hex is inverted (untangler.h),
// the mesh's own shape kept (its boundary on its patches, feature curves
// and corners) or its boundary fixed.
#include <cstdio>
#include <iostream>
#include <memory>

#include "atomic_file.h"
#include "boundary_features.h"
#include "commands.h"
#include "error.h"
#include "mesh_format.h"
#include "shape_comparison.h"
#include "shape_optimizer.h"

namespace hexnode::cli {

void add_untangle(CLI::App& app) {
    struct Opt {
        std::string in, out, reference;
        bool fixed = false, json = false, strict = false, drop_cells = false;
        double feature_angle = 30;
    };
    auto* cmd = app.add_subcommand("untangle", "Move vertices until no hex is inverted (the elliptic untangler; the mesh's shape kept)");
    auto o = std::make_shared<Opt>();
    cmd->add_option("mesh", o->in, "a hex mesh (" + mesh_extensions() + ")")->required();
    cmd->add_option("-o,--output", o->out, "the untangled mesh (" + mesh_extensions() + " by extension), written atomically; nothing is written when it fails")->required();
    cmd->add_flag("--fixed-boundary", o->fixed, "keep every boundary vertex in place (default: they slide on the mesh's own patches and feature curves)");
    cmd->add_option("--reference", o->reference, "measure the boundary, both ways, from this mesh (the original part; default: the input)");
    cmd->add_option("--feature-angle", o->feature_angle, "feature edges meet at this angle or more (degrees)")->capture_default_str()->check(CLI::Range(0.001, 179.999));
    cmd->add_flag("--strict", o->strict, "reject cells that are not hexahedra");
    cmd->add_flag("--drop-cells", o->drop_cells, "read the hexahedra alone, dropping the other volume cells (tetrahedra, prisms, ...), which are refused by default: the part then changes");
    cmd->add_flag("--json", o->json, "JSON output");
    cmd->callback([o] {
        check_mesh_output(o->out);
        HexMesh m = read_hex_mesh(o->in, o->strict, o->drop_cells);
        for (auto& w : m.warnings) std::cerr << "hexnode: warning: " << w << "\n";
        if (m.hexes.empty()) throw InputError(o->in + ": the mesh has no hexes");
        const HexMesh input = m;
        const long inverted = static_cast<long>(inverted_hexes(m).size());
        UntangleResult r;
        if (o->fixed) {
            r = untangle_interior(m);
        } else {
            const BoundaryFeatures features(m, o->feature_angle);
            features.label(m);
            r = untangle_keeping_shape(m, features);
        }
        const long left = static_cast<long>(inverted_hexes(m).size());
        const ShapeFigures shape = shape_figures(o->in, input, o->reference, m, o->feature_angle, o->strict, o->drop_cells);
        if (r.ok) {
            AtomicFile f(o->out);
            write_hex_mesh(m, o->out, f.stream(), "hexnode untangle of " + o->in);
            f.commit();
        }
        if (o->json) {
            nlohmann::json j{{"input", o->in},          {"output", r.ok ? o->out : ""},  {"hexes", m.hexes.size()},
                                        {"fixed_boundary", o->fixed}, {"inverted_before", inverted}, {"inverted_after", left},
                                        {"min_sj_before", r.before}, {"min_sj_after", r.after},     {"steps", r.steps},
                                        {"evaluations", r.evaluations}, {"untangled", r.ok}};
            add_shape_json(j, shape);
            std::cout << j.dump(2) << "\n";
        } else {
            std::cout << format("%s: %zu hexes, %ld -> %ld inverted, minimum scaled Jacobian %.4f -> %.4f (%d steps, %ld evaluations; %s; %s)%s%s\n",
                                o->in.c_str(), m.hexes.size(), inverted, left, r.before, r.after, r.steps, r.evaluations,
                                o->fixed ? "boundary fixed" : "its shape kept", shape_text(shape).c_str(), r.ok ? " -> " : "", r.ok ? o->out.c_str() : "");
        }
        if (!r.ok) {
            std::cerr << "hexnode: untangle: " << left << " hexes are still inverted; nothing written"
                      << (o->fixed ? " (without --fixed-boundary the boundary may slide on its own shape)" : "") << "\n";
            throw ExitCode{kExitOpen};
        }
    });
}

}  // namespace hexnode::cli
