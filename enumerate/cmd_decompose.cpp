// hexnode decompose: remove every singular node of a hex mesh by sheet
// inflations (decomposition.h).
#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "atomic_file.h"
#include "certificate_db.h"
#include "commands.h"
#include "decompose_report.h"
#include "error.h"
#include "mesh_format.h"
#include "mesh_quality.h"
#include "mesh_scan.h"
#include "quality_plot.h"

namespace hexnode::cli {

namespace {

/// With --partial, SIGINT and SIGTERM ask the search to stop (it then
/// writes the mesh as far as it got, and the log); a second signal ends the
/// process as before (temporaries removed, atomic_file.h). A second signal
/// within 2 s of the first is the same request delivered twice: `timeout`
/// signals its command and then the command's process group, and a batch
/// system may signal every process of a job.
std::atomic<bool> g_stop{false};
std::atomic<long> g_first_signal{0};  // CLOCK_MONOTONIC seconds of the first signal

extern "C" void stop_on_signal(int sig) {
    timespec now{};
    ::clock_gettime(CLOCK_MONOTONIC, &now);  // async-signal-safe
    if (!g_stop.exchange(true)) {
        g_first_signal.store(static_cast<long>(now.tv_sec));
        return;
    }
    if (now.tv_sec - g_first_signal.load() <= 2) return;
    remove_temporaries_on_signals();  // the first signal's handlers again: clean up and end
    std::raise(sig);
}

/// The input's fingerprint in a checkpoint: FNV-1a over its points' and
/// hexes' bytes (a checkpoint of another mesh is refused).
std::string fingerprint(const HexMesh& m) {
    uint64_t h = 1469598103934665603ull;
    auto add = [&](const void* p, size_t n) {
        const auto* b = static_cast<const unsigned char*>(p);
        for (size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
    };
    for (auto& p : m.points) add(p.data(), sizeof p);
    for (auto& x : m.hexes) add(x.data(), sizeof x);
    return format("%016llx", static_cast<unsigned long long>(h));
}

/// A checkpoint (decompose --checkpoint): the run's mesh after its last
/// step, with the boundary patch labels, and its steps as the report gives
/// them. Written atomically after every step; removed when a run completes.
struct Checkpoint {
    HexMesh mesh;
    nlohmann::json inflations = nlohmann::json::array();
};

void write_checkpoint(const std::string& path, const std::string& input, const std::string& print, bool free_boundary, const HexMesh& m,
                      const nlohmann::json& inflations) {
    nlohmann::json j{{"hexnode_checkpoint", 1}, {"input", input}, {"input_fingerprint", print}, {"free_boundary", free_boundary},
                     {"inflations", inflations}};
    auto& mesh = j["mesh"];
    mesh["points"] = m.points;
    mesh["hexes"] = m.hexes;
    mesh["face_patch"] = m.face_patch;
    AtomicFile f(path);
    f.stream() << j.dump() << "\n";
    f.commit();
}

/// Reads a checkpoint of a run on `input` (fingerprint `print`). InputError
/// naming the file and what is wrong: not JSON, not a checkpoint, another
/// input or boundary mode, a malformed mesh.
Checkpoint read_checkpoint(const std::string& path, const std::string& print, bool free_boundary) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError("checkpoint " + path + ": cannot be read");
    Checkpoint c;
    try {
        const nlohmann::json j = nlohmann::json::parse(in);
        if (j.value("hexnode_checkpoint", 0) != 1) throw InputError("checkpoint " + path + ": not a hexnode decompose checkpoint");
        if (j.at("input_fingerprint").get<std::string>() != print)
            throw InputError("checkpoint " + path + ": written for another input (" + j.at("input").get<std::string>() + ", fingerprint " +
                             j.at("input_fingerprint").get<std::string>() + ", not " + print + ")");
        if (j.at("free_boundary").get<bool>() != free_boundary)
            throw InputError("checkpoint " + path + ": written " + (free_boundary ? "with the shape kept" : "with --free-boundary") + ": resume it the same way");
        c.inflations = j.at("inflations");
        if (!c.inflations.is_array()) throw InputError("checkpoint " + path + ": \"inflations\" is not a list");
        const auto& mesh = j.at("mesh");
        c.mesh.points = mesh.at("points").get<std::vector<vec3::V3>>();
        c.mesh.hexes = mesh.at("hexes").get<std::vector<std::array<int, 8>>>();
        c.mesh.face_patch = mesh.at("face_patch").get<std::vector<std::array<int, 6>>>();
    } catch (const nlohmann::json::exception& e) {
        throw InputError("checkpoint " + path + ": malformed (" + e.what() + ")");
    }
    const int n = static_cast<int>(c.mesh.points.size());
    for (size_t h = 0; h < c.mesh.hexes.size(); ++h)
        for (int x : c.mesh.hexes[h])
            if (x < 0 || x >= n) throw InputError("checkpoint " + path + ": hex " + std::to_string(h) + " has corner " + std::to_string(x) + ", not a point");
    if (!c.mesh.face_patch.empty() && c.mesh.face_patch.size() != c.mesh.hexes.size())
        throw InputError("checkpoint " + path + ": " + std::to_string(c.mesh.face_patch.size()) + " patch label rows for " + std::to_string(c.mesh.hexes.size()) + " hexes");
    return c;
}

}  // namespace

void add_decompose(CLI::App& app) {
    auto* cmd = app.add_subcommand("decompose", "Remove every singular node of a hex mesh by sheet inflations (the paper's Algorithms 1 and 2)");
    struct Opt {
        std::string in, out, db = default_database(), json_log, plot, checkpoint;
        DecomposeOptions d;  // the library's defaults, set by the options below
        bool json = false, partial = false, resume = false, strict = false, drop_cells = false, no_crossing = false, first_fit = false, free_boundary = false, no_optimize = false, quiet = false;
    };
    auto o = std::make_shared<Opt>();
    cmd->add_option("mesh", o->in, "the hex mesh (" + mesh_extensions() + ")")->required();
    cmd->add_option("-o,--output", o->out, "the decomposed mesh (" + mesh_extensions() + " by extension), written atomically")->required();
    cmd->add_option("--db", o->db, "certificate database for recipes and costs (else found on the fly)")->capture_default_str();
    cmd->add_option("--seed", o->d.seed, "0: nodes in vertex order; else a shuffled order")->capture_default_str();
    cmd->add_option("--max-inflations", o->d.max_inflations, "stop after this many inflations")->capture_default_str()->check(in_range(kDecomposeMaxInflations));
    cmd->add_option("--max-candidates", o->d.max_candidates, "splits tried per node and step")->capture_default_str()->check(in_range(kDecomposeMaxCandidates));
    cmd->add_option("--variants", o->d.variants, "sheet growths tried per split (ties between closures broken at random)")->capture_default_str()->check(in_range(kDecomposeVariants));
    cmd->add_option("--backtracks", o->d.backtracks, "per sheet growth: after a failure, other closures tried at the latest closure near it (0: greedy)")->capture_default_str()->check(in_range(kDecomposeBacktracks));
    cmd->add_option("--restarts", o->d.restarts, "restarts at dead ends, each from the input with the first step's next candidate")->capture_default_str()->check(in_range(kDecomposeRestarts));
    cmd->add_option("--escapes", o->d.escapes, "at a dead end after the restarts, take the valid inflation that raised the potential least (at most this many)")->capture_default_str()->check(in_range(kDecomposeEscapes));
    cmd->add_flag("--relax", o->d.relax, "at a dead end after the restarts, optimise the mesh (free boundary: it moves) and try again, before any escape");
    cmd->add_flag("--first-fit", o->first_fit, "take the nodes in order, not ranked by what their first sheet achieves (the most nodes split first)");
    cmd->add_flag("--no-crossing", o->no_crossing, "never grow sheets that cross themselves (tried last, when no other sheet works)");
    cmd->add_flag("--minimise", o->d.minimise, "where the pattern search leaves a sheet's placement inverted, run the elliptic untangler (Garanzha et al. 2021; slower)");
    cmd->add_option("--relax-placements", o->d.relax_placements,
                    "at a dead end after the restarts, optimise (free boundary: it moves) up to this many inflations that would lower the potential but invert a hex, and take the first that untangles")
        ->capture_default_str()
        ->check(in_range(kDecomposeRelaxPlacements));
    cmd->add_option("--max-boundary-distance", o->d.max_boundary_distance,
                    "take a relaxed placement only where the boundary stays this close to the input's surface (a fraction of its diagonal)")
        ->capture_default_str()
        ->check(in_range(kDecomposeMaxBoundaryDistance));
    cmd->add_option("--rings", o->d.rings, "where a sheet's copies cannot be untangled, let this many rings of vertices around it move (1: the sheet's hexes only)")->capture_default_str()->check(in_range(kDecomposeRings));
    cmd->add_flag("--free-boundary", o->free_boundary,
                  "let the boundary move: sheets' boundary copies placed freely, relaxations with a free boundary, no shape optimisation (the paper's protocol)");
    cmd->add_flag("--no-optimize", o->no_optimize, "skip the last stage, the optimisation with the boundary kept on the input's shape");
    cmd->add_option("--feature-angle", o->d.feature_angle, "feature curves: boundary edges whose quads meet at this angle or more (degrees), kept as curves")
        ->capture_default_str()
        ->check(CLI::Range(0.001, 179.999));
    cmd->add_flag("--untangle", o->d.untangle, "an input with inverted hexes: untangle it first (its shape kept, unless --free-boundary) instead of refusing it");
    cmd->add_flag("--keep-inverted", o->d.keep_inverted, "decompose an input with inverted hexes as it is (they stay inverted: for studying the search, not for a solver)")
        ->excludes("--untangle");
    cmd->add_option("--plot", o->plot, "draw the histograms of the scaled Jacobian of the input and of the result on the same axes (SVG)");
    cmd->add_flag("--partial", o->partial,
                  "when nodes are left, write the mesh as far as it got (exit code 3 all the same); SIGINT or SIGTERM (Ctrl-C, timeout, a batch "
                  "system's limit) then stop the search within one candidate and write the mesh and the log as far as they got");
    cmd->add_flag("--quiet", o->quiet, "no progress lines on stderr (elsewhere than on a terminal: one every 10 s)");
    cmd->add_option("--checkpoint", o->checkpoint,
                    "after every inflation, write the run's state to this file (atomically; removed when the run completes)");
    cmd->add_flag("--resume", o->resume, "with --checkpoint: where the file exists, go on from it (the same input and options); else start afresh")
        ->needs("--checkpoint");
    cmd->add_flag("--strict", o->strict, "reject cells that are not hexahedra");
    cmd->add_flag("--drop-cells", o->drop_cells, "read the hexahedra alone, dropping the other volume cells (tetrahedra, prisms, ...), which are refused by default: the part then changes");
    cmd->add_flag("--json", o->json, "the log as JSON");
    cmd->add_option("--json-log", o->json_log, "also write the JSON log to this file (atomically), the report staying text");
    cmd->callback([o] {
        check_mesh_output(o->out);
        HexMesh m = read_hex_mesh(o->in, o->strict, o->drop_cells);
        for (auto& w : m.warnings) std::cerr << "hexnode: warning: " << w << "\n";
        std::unique_ptr<CertificateDb> db;
        if (database_exists(o->db)) db = std::make_unique<CertificateDb>(o->db, DbAccess::read_only);
        else std::cerr << "hexnode: warning: database " << o->db << " not found: recipes are found on the fly (" << database_advice() << ")\n";
        // The log's file is created before the run: a bad --json-log path
        // fails at once and leaves nothing behind (not even the mesh).
        std::unique_ptr<AtomicFile> log;
        if (!o->json_log.empty()) log = std::make_unique<AtomicFile>(o->json_log);
        DecomposeOptions d = o->d;
        d.crossing = !o->no_crossing;
        d.rank = !o->first_fit;
        d.keep_shape = !o->free_boundary;
        d.optimize = !o->no_optimize;
        std::optional<Checkpoint> resumed;
        const std::string print = fingerprint(m);
        if (o->resume && std::filesystem::exists(o->checkpoint)) {
            resumed = read_checkpoint(o->checkpoint, print, o->free_boundary);
            d.resume = &resumed->mesh;
        }
        const nlohmann::json before = resumed ? resumed->inflations : nlohmann::json::array();
        if (!o->checkpoint.empty()) {
            check_output_path(o->checkpoint);
            d.checkpoint = [&](const HexMesh& mesh, const std::vector<DecomposeStep>& steps) {
                nlohmann::json all = before;
                for (auto& s : steps) all.push_back(step_report(s));
                write_checkpoint(o->checkpoint, o->in, print, o->free_boundary, mesh, all);
            };
        }
        Progress progress(o->quiet);
        d.progress = progress.callback();
        if (o->partial) {
            d.stop = &g_stop;
            std::signal(SIGINT, stop_on_signal);
            std::signal(SIGTERM, stop_on_signal);
        }
        auto r = decompose(m, db.get(), d);
        if (o->partial) remove_temporaries_on_signals();
        const long earlier = static_cast<long>(before.size());  // inflations before the checkpoint resumed
        progress.done();
        const bool write = r.complete || o->partial;
        if (write) {
            AtomicFile f(o->out);
            write_hex_mesh(r.mesh, o->out, f.stream(), "hexnode decompose of " + o->in + ": " + std::to_string(earlier + static_cast<long>(r.steps.size())) + " inflations");
            f.commit();
        }
        if (!o->plot.empty()) {
            HexMesh input = m, output = r.mesh;
            const std::vector<QualitySeries> series{{"input " + o->in, quality_report(input, QualityMetric::corners, 0).per_hex},
                                                    {"decomposed (" + std::to_string(r.steps.size()) + " inflations)",
                                                     quality_report(output, QualityMetric::corners, 0).per_hex}};
            AtomicFile f(o->plot);
            write_quality_histogram_svg(f.stream(), series, "scaled Jacobian before and after decompose");
            f.commit();
        }
        // The summary names vertices as the written file does.
        r.mesh.first_index = mesh_format_of(o->out)->first_vertex_number;
        auto result = scan_hex_mesh(r.mesh, write ? o->out : "(not written)", db.get());
        if (o->json || !o->json_log.empty()) {
            nlohmann::json j = decompose_report(r, o->in, write ? o->out : "", result, d.keep_shape);
            if (resumed) {
                nlohmann::json all = before;
                for (auto& s : j["inflations"]) all.push_back(s);
                j["inflations"] = all;
                j["resumed_from"] = {{"checkpoint", o->checkpoint}, {"inflations", earlier}};
            }
            if (o->json) std::cout << j.dump(2) << "\n";
            if (log) {
                log->stream() << j.dump(2) << "\n";
                log->commit();
            }
        }
        if (!o->json) {
            std::cout << "decompose " << o->in << ": " << r.nodes_before << " nodes (potential " << r.potential_before << " splits)";
            if (resumed) std::cout << ", resumed from " << o->checkpoint << " after " << earlier << " inflations";
            std::cout << "\n";
            long i = earlier;
            for (auto& s : r.steps) {
                if (s.relaxed) {
                    std::cout << format("  (the mesh relaxed at a dead end: minimum scaled Jacobian %.4f -> %.4f, the boundary moved up to %.2f%% of the diagonal)\n",
                                  s.relax_min_before, s.relax_min_after, 100 * s.relax_boundary_drift);
                }
                std::cout << "  " << ++i << ". node " << s.node << " " << s.signature << ": " << s.split << " [" << s.split_source << "]; sheet of "
                          << s.sheet_faces << " faces";
                if (!s.closed_at.empty()) std::cout << ", closed at " << s.closed_at.size() << " singular vertices";
                if (s.backtracks) std::cout << " (after " << s.backtracks << " backtracks)";
                if (s.rings > 1) std::cout << " (untangled over " << s.rings << " rings)";
                if (s.placed_by_relaxation) {
                    std::cout << format(" [placed by relaxing the mesh: minimum scaled Jacobian %.4f -> %.4f, the boundary moved up to %.2f%% of the diagonal, "
                                  "%.2f%% off the input's surface]",
                                  s.placement_min_before, s.placement_min_after, 100 * s.placement_boundary_drift, 100 * s.placement_boundary_distance);
                }
                if (s.escape) std::cout << " [an escape from a dead end: the potential is now " << s.potential_after << "]";
                if (s.crossing_edges)
                    std::cout << ", crossing itself along " << s.crossing_edges << " edges" << (s.triple_points ? " with " + std::to_string(s.triple_points) + " triple points" : "");
                std::cout << "; through " << s.passed.size() << " node" << (s.passed.size() == 1 ? "" : "s") << ":";
                for (auto& p : s.passed) {
                    std::cout << " " << p.vertex << " " << p.before << " ->";
                    for (size_t k = 0; k < p.after.size(); ++k) std::cout << (k ? " + " : " ") << p.after[k];
                    std::cout << ";";
                }
                std::cout << " " << s.nodes_after << " nodes left";
                if (!s.rejected.empty()) std::cout << " (" << s.rejected.size() << " candidates rejected first)";
                std::cout << "\n";
            }
            if (r.restarts) std::cout << "  (" << r.restarts << " restarts at dead ends; " << r.candidates_tried << " candidates tried in all)\n";
            if (r.boundary_distance > 0) {
                std::cout << format("  (relaxing moved the boundary: its farthest vertex is %.2f%% of the diagonal off the input's surface; optimize --onto %s "
                              "pulls it back)\n",
                              100 * r.boundary_distance, o->in.c_str());
            }
            for (auto& s : r.stages) {
                std::cout << format("  stage %-18s %ld nodes, %ld hexes, %ld inverted, min SJ %.4f, boundary %.3f%% / %.3f%% off (to / from the input), "
                              "features %ld of %ld kept, %ld base-complex blocks, %.1f s\n",
                              (s.name + ":").c_str(), s.nodes, s.hexes, s.inverted, s.min_sj, 100 * s.to_input, 100 * s.from_input, s.features_kept,
                              s.features, s.blocks, s.seconds);
            }
            std::cout << "result: " << result["hexes"] << " hexes, " << result["nodes"].size() << " nodes, " << result["curves"].size()
                      << " curves (" << result["summary"]["closed_curves"] << " closed); curves per valence:";
            for (auto& [k, v] : result["summary"]["curves_per_valence"].items()) std::cout << "  " << k << ": " << v;
            std::cout << (write ? "\n  -> " + o->out : std::string("\n  (nothing written)")) << "\n";
        }
        // Only once the mesh and the log are written: a failed write keeps the checkpoint.
        if (r.complete && !o->checkpoint.empty()) std::filesystem::remove(o->checkpoint);
        if (!r.complete) {
            std::string left;
            for (int v : r.nodes_left) left += " " + std::to_string(v);
            std::cerr << "hexnode: " << r.nodes_left.size() << " nodes left (vertices" << left << "): " << r.stop_reason << "\n";
            throw ExitCode{kExitOpen};
        }
    });
}

}  // namespace hexnode::cli
