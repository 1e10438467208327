// hexnode optimize: maximise a hex mesh's minimum scaled Jacobian
// (mesh_optimizer.h).
#include <cstdio>
#include <iostream>
#include <memory>

#include "atomic_file.h"
#include "commands.h"
#include "error.h"
#include "mesh_format.h"
#include "boundary_pullback.h"
#include "mesh_optimizer.h"
#include "shape_comparison.h"
#include "shape_optimizer.h"

namespace hexnode::cli {

namespace {

struct Opt {
    std::string in, out, onto, reference;
    bool fixed = false, sliding = false, keep_shape = false, json = false, strict = false, drop_cells = false, quiet = false;
    double feature_angle = 30;
    int max_iterations = 2000, stages = 10;
};

/// optimize --onto: the pull-back (boundary_pullback.h), its report, exit 3
/// when it stopped early.
void pull_back(const Opt& o, HexMesh& m) {
    const HexMesh target = read_hex_mesh(o.onto, o.strict, o.drop_cells);
    const BoundarySurface surface(target);
    PullbackOptions p;
    p.stages = o.stages;
    p.max_iterations = o.max_iterations;
    Progress progress(o.quiet);
    p.progress = progress.callback();
    const PullbackResult r = pull_back_boundary(m, surface, p);
    progress.done();
    AtomicFile f(o.out);
    write_hex_mesh(m, o.out, f.stream(), "hexnode optimize of " + o.in + " onto " + o.onto);
    f.commit();
    // Measured from the --onto mesh (the original part), unless --reference names another.
    const ShapeFigures shape = shape_figures(o.onto, target, o.reference, m, o.feature_angle, o.strict, o.drop_cells);
    if (o.json) {
        nlohmann::json j{{"input", o.in},          {"output", o.out},
                         {"onto", o.onto},         {"hexes", m.hexes.size()},
                         {"stages", o.stages},     {"stages_done", r.stages_done},
                         {"complete", r.complete}, {"distance_before", r.distance_before},
                         {"distance_after", r.distance_after}, {"min_sj_before", r.min_before},
                         {"min_sj_after", r.min_after}, {"evaluations", r.evaluations},
                         {"seconds", r.seconds}};
        if (!r.complete) j["stopped"] = r.stopped;
        add_shape_json(j, shape);
        std::cout << j.dump(2) << "\n";
    } else {
        const std::string how = r.complete ? "onto " + o.onto + "'s surface in " + std::to_string(o.stages) + " stages"
                                           : "toward " + o.onto + "'s surface, " + std::to_string(r.stages_done) + " of " + std::to_string(o.stages) +
                                                 " stages done (stopped: " + r.stopped + ")";
        std::cout << format(
                      "%s: %zu hexes, the boundary pulled %s: farthest boundary vertex %.3f%% -> %.3f%% of the diagonal, "
                      "minimum scaled Jacobian %.4f -> %.4f (%ld evaluations, %.1f s; %s) -> %s\n",
                      o.in.c_str(), m.hexes.size(), how.c_str(), 100 * r.distance_before, 100 * r.distance_after, r.min_before, r.min_after, r.evaluations,
                      r.seconds, shape_text(shape).c_str(), o.out.c_str());
    }
    if (!r.complete) {
        std::cerr << "hexnode: optimize --onto stopped: " << r.stopped << "\n";
        throw ExitCode{kExitOpen};
    }
}

/// optimize --keep-shape: the mesh's own features kept (shape_optimizer.h).
void keep_shape(const Opt& o, HexMesh& m) {
    if (m.hexes.empty()) throw InputError(o.in + ": the mesh has no hexes");
    const HexMesh input = m;
    const BoundaryFeatures features(m, o.feature_angle);
    features.label(m);
    ShapeOptimizeOptions so;
    Progress progress(o.quiet);
    so.progress = progress.callback();
    const ShapeOptimizeResult r = optimize_keeping_shape(m, features, so);
    progress.done();
    const ShapeFigures shape = shape_figures(o.in, input, o.reference, m, o.feature_angle, o.strict, o.drop_cells);
    AtomicFile f(o.out);
    write_hex_mesh(m, o.out, f.stream(), "hexnode optimize --keep-shape of " + o.in);
    f.commit();
    if (o.json) {
        nlohmann::json j{{"input", o.in},
                                    {"output", o.out},
                                    {"hexes", m.hexes.size()},
                                    {"keep_shape", true},
                                    {"min_sj_before", r.before},
                                    {"min_sj_after", r.after},
                                    {"rounds", r.rounds},
                                    {"corners", r.corners_fixed},
                                    {"curve_vertices", r.curve_vertices},
                                    {"surface_vertices", r.surface_vertices},
                                    {"curve_edges_reopened", r.edges_restored},
                                    {"steps_towards_reference_samples", r.cover_steps},
                                    {"seconds", r.seconds}};
        add_shape_json(j, shape);
        std::cout << j.dump(2) << "\n";
        return;
    }
    std::cout << format(
                  "%s: %zu hexes, minimum scaled Jacobian %.4f -> %.4f with its shape kept (%d rounds, %.2f s; %ld corners fixed, %ld vertices on "
                  "curves, %ld on patches, %ld feature-curve edges reopened; %s) -> %s\n",
                  o.in.c_str(), m.hexes.size(), r.before, r.after, r.rounds, r.seconds, r.corners_fixed, r.curve_vertices, r.surface_vertices,
                  r.edges_restored, shape_text(shape).c_str(), o.out.c_str());
}

}  // namespace

void add_optimize(CLI::App& app) {
    auto* cmd = app.add_subcommand("optimize", "Maximise the minimum scaled Jacobian over the vertex positions (free boundary by default)");
    auto o = std::make_shared<Opt>();
    cmd->add_option("mesh", o->in, "a hex mesh (" + mesh_extensions() + ")")->required();
    cmd->add_option("-o,--output", o->out, "the optimised mesh (" + mesh_extensions() + " by extension), written atomically")->required();
    cmd->add_flag("--fixed-boundary", o->fixed, "keep the boundary vertices in place");
    cmd->add_flag("--sliding-boundary", o->sliding, "boundary vertices slide in their tangent planes; corners and sharp edges (30 degrees) stay")->excludes("--fixed-boundary");
    cmd->add_option("--onto", o->onto,
                    "pull the boundary back onto this mesh's boundary surface (the input's, after decompose moved it), in stages, each optimised "
                    "with a sliding boundary; exit 3 when a stage cannot keep every hex valid (the mesh is written as far as it got)")
        ->excludes("--fixed-boundary")
        ->excludes("--sliding-boundary");
    cmd->add_flag("--keep-shape", o->keep_shape,
                  "keep the mesh's own shape: boundary vertices slide on its patches and feature curves, corners stay (shape_optimizer.h; the "
                  "baseline decompose is measured against)")
        ->excludes("--fixed-boundary")
        ->excludes("--sliding-boundary")
        ->excludes("--onto");
    cmd->add_option("--reference", o->reference,
                    "measure the boundary, both ways, from this mesh (the original part, before decompose; default: the input, or with --onto "
                    "the --onto mesh)");
    cmd->add_option("--feature-angle", o->feature_angle, "feature edges meet at this angle or more (degrees; --keep-shape's features, and the report's)")
        ->capture_default_str()
        ->check(CLI::Range(0.001, 179.999));
    cmd->add_option("--stages", o->stages, "with --onto: the stages")->capture_default_str()->check(in_range(kPullbackStages));
    cmd->add_option("--max-iterations", o->max_iterations, "L-BFGS evaluations per continuation step")->capture_default_str()->check(in_range(kOptimizeMaxIterations));
    cmd->add_flag("--strict", o->strict, "reject cells that are not hexahedra");
    cmd->add_flag("--drop-cells", o->drop_cells, "read the hexahedra alone, dropping the other volume cells (tetrahedra, prisms, ...), which are refused by default: the part then changes");
    cmd->add_flag("--quiet", o->quiet, "no progress lines on stderr (elsewhere than on a terminal: one every 10 s)");
    cmd->add_flag("--json", o->json, "JSON output");
    cmd->callback([o] {
        check_mesh_output(o->out);
        HexMesh m = read_hex_mesh(o->in, o->strict, o->drop_cells);
        if (!o->onto.empty()) return pull_back(*o, m);
        if (o->keep_shape) return keep_shape(*o, m);
        OptimizeOptions p;
        p.fixed_boundary = o->fixed;
        p.sliding_boundary = o->sliding;
        p.max_iterations = o->max_iterations;
        Progress progress(o->quiet);
        p.progress = progress.callback();
        const HexMesh input = m;
        auto r = optimize_mesh(m, p);
        progress.done();
        const ShapeFigures shape = shape_figures(o->in, input, o->reference, m, o->feature_angle, o->strict, o->drop_cells);
        AtomicFile f(o->out);
        write_hex_mesh(m, o->out, f.stream(), "hexnode optimize of " + o->in);
        f.commit();
        if (o->json) {
            nlohmann::json j{{"input", o->in},
                             {"output", o->out},
                             {"hexes", m.hexes.size()},
                             {"fixed_boundary", o->fixed},
                             {"min_sj_before", r.before},
                             {"min_sj_after", r.after},
                             {"evaluations", r.evaluations},
                             {"steps", r.steps},
                             {"shortest_edge_ratio", r.shortest_edge_ratio},
                             {"boundary_drift", r.boundary_drift},
                             {"seconds", r.seconds}};
            if (o->sliding) j["sliding_boundary"] = true, j["surface_distance"] = r.surface_distance, j["fixed_features"] = r.fixed_features;
            add_shape_json(j, shape);
            std::cout << j.dump(2) << "\n";
            return;
        }
        std::string moved;
        if (o->sliding)
            moved = format("; the boundary slid up to %.2f%% of the diagonal, %.3f%% off this mesh's surface (%ld corner and edge vertices fixed)",
                          100 * r.boundary_drift, 100 * r.surface_distance, r.fixed_features);
        else if (!o->fixed)
            moved = format("; the boundary moved up to %.2f%% of the diagonal", 100 * r.boundary_drift);
        std::cout << format("%s: %zu hexes, minimum scaled Jacobian %.4f -> %.4f (%ld evaluations, %.2f s; shortest edge %.3g of its length%s; %s) -> %s\n",
                      o->in.c_str(), m.hexes.size(), r.before, r.after, r.evaluations, r.seconds, r.shortest_edge_ratio, moved.c_str(),
                      shape_text(shape).c_str(), o->out.c_str());
    });
}

}  // namespace hexnode::cli
