// hexnode quality: the scaled Jacobian of every hex of a mesh.
#include <cstdio>
#include <iostream>
#include <memory>

#include "atomic_file.h"
#include "commands.h"
#include "error.h"
#include "mesh_format.h"
#include "mesh_quality.h"
#include "quality_plot.h"
#include "vtk_mesh.h"

namespace hexnode::cli {

void add_quality(CLI::App& app) {
    auto* cmd = app.add_subcommand("quality", "The scaled Jacobian of every hex of a mesh: min, mean, histogram, the worst hexes");
    struct Opt {
        std::string mesh, per_hex, metric = "corners", plot, against, encoding = "auto";
        int worst = 10;
        bool json = false, strict = false, drop_cells = false;
    };
    auto o = std::make_shared<Opt>();
    cmd->add_option("mesh", o->mesh, "a hex mesh (" + mesh_extensions() + ")")->required();
    cmd->add_option("--metric", o->metric, "corners (8 corners: the paper's and HexaLab's) or verdict (corners and centre)")
        ->capture_default_str()
        ->check(CLI::IsMember({"corners", "verdict"}));
    cmd->add_option("--worst", o->worst, "how many of the worst hexes to list")->capture_default_str()->check(CLI::Range(0, 100000));
    cmd->add_option("--per-hex", o->per_hex, "write the mesh (.vtk or .vtu) with each hex's scaled Jacobian as cell data (for ParaView)");
    cmd->add_option("--encoding", o->encoding, "with --per-hex: auto, ascii, binary or zlib (.vtu)")->capture_default_str();
    cmd->add_option("--plot", o->plot, "draw the histogram of the scaled Jacobian as an SVG picture");
    cmd->add_option("--against", o->against, "with --plot: a second mesh (e.g. the decomposed one) whose histogram shares the axes");
    cmd->add_flag("--strict", o->strict, "reject cells that are not hexahedra");
    cmd->add_flag("--drop-cells", o->drop_cells, "read the hexahedra alone, dropping the other volume cells (tetrahedra, prisms, ...), which are refused by default: the part then changes");
    cmd->add_flag("--json", o->json, "JSON output");
    cmd->callback([o] {
        if (!o->per_hex.empty()) check_mesh_output(o->per_hex);
        if (!o->against.empty() && o->plot.empty()) throw InputError("--against draws a second histogram: it needs --plot FILE.svg");
        const MeshEncoding encoding = parse_mesh_encoding(o->encoding);
        HexMesh m = read_hex_mesh(o->mesh, o->strict, o->drop_cells);
        for (auto& w : m.warnings) std::cerr << "hexnode: warning: " << w << "\n";
        const QualityMetric metric = o->metric == "verdict" ? QualityMetric::verdict : QualityMetric::corners;
        auto r = quality_report(m, metric, o->worst);
        if (r.flipped) std::cerr << "hexnode: warning: every hex of " << o->mesh << " is inverted: the mesh was flipped as a whole (bottom and top swapped)\n";
        if (!o->per_hex.empty()) {
            MeshFields fields;
            fields.cell.push_back({"scaled_jacobian", r.per_hex, false});
            AtomicFile f(o->per_hex);
            write_hex_mesh(m, o->per_hex, f.stream(), MeshWriteOptions{"hexnode quality of " + o->mesh + " (" + o->metric + ")", encoding, &fields});
            f.commit();
        }
        if (!o->plot.empty()) {
            std::vector<QualitySeries> series{{o->mesh, r.per_hex}};
            if (!o->against.empty()) {
                HexMesh other = read_hex_mesh(o->against, o->strict, o->drop_cells);
                series.push_back({o->against, quality_report(other, metric, 0).per_hex});
            }
            AtomicFile f(o->plot);
            write_quality_histogram_svg(f.stream(), series, "scaled Jacobian (" + o->metric + ")");
            f.commit();
        }
        if (o->json) {
            nlohmann::json j{{"mesh", o->mesh}, {"metric", o->metric}, {"hexes", r.hexes}, {"min", r.min}, {"mean", r.mean},
                             {"inverted", r.inverted}, {"flipped", r.flipped}, {"histogram", r.histogram}, {"worst", nlohmann::json::array()}};
            for (auto& w : r.worst) j["worst"].push_back({{"hex", w.hex}, {"scaled_jacobian", w.quality}, {"centroid", w.centroid}});
            std::cout << j.dump(2) << "\n";
            return;
        }
        std::cout << format("%s: %ld hexes, scaled Jacobian (%s) min %.4f, mean %.4f, %ld inverted\n", o->mesh.c_str(), r.hexes, o->metric.c_str(), r.min,
                            r.mean, r.inverted)
                  << "histogram (hexes per tenth of (0, 1]):";
        for (long c : r.histogram) std::cout << " " << c;
        std::cout << "\n";
        if (!r.worst.empty()) std::cout << "  worst hexes: hex  scaled Jacobian  centroid\n";
        for (auto& w : r.worst)
            std::cout << format("  %10d  %15.4f  (%.3f, %.3f, %.3f)\n", w.hex, w.quality, w.centroid[0], w.centroid[1], w.centroid[2]);
    });
}

}  // namespace hexnode::cli
