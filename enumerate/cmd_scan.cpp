// hexnode scan: the node types of a real hex mesh, their recipes, and its
// singular graph for ParaView.
#include <iostream>

#include "atomic_file.h"
#include "commands.h"
#include "hex_mesh.h"
#include "mesh_format.h"
#include "mesh_scan.h"
#include "singular_graph.h"
#include "vtk_mesh.h"

namespace hexnode::cli {

void add_scan(CLI::App& app) {
    auto* cmd = app.add_subcommand("scan", "Find the singular nodes of a hex mesh (" + mesh_extensions() + "), their types and recipes");
    struct Opt {
        std::string file, db = default_database(), vtk, annotate;
        std::string encoding = "auto";
        bool json = false, strict = false, drop_cells = false;
    };
    auto o = std::make_shared<Opt>();
    cmd->add_option("mesh", o->file, "a hex mesh (" + mesh_extensions() + ")")->required();
    cmd->add_option("--db", o->db, "certificate database for the recipes")->capture_default_str();
    cmd->add_option("--vtk", o->vtk, "write the singular graph (edges with their valence, nodes marked) for ParaView");
    cmd->add_option("--annotate", o->annotate,
                    "write the mesh (.vtk or .vtu) with what ParaView colours it by: point data node_type (0, or the node's signature's number "
                    "in the legend printed) and curve_valence, cell data scaled_jacobian");
    cmd->add_option("--encoding", o->encoding, "with --annotate: auto, ascii, binary or zlib (.vtu)")->capture_default_str();
    cmd->add_flag("--strict", o->strict, "reject cells that are not hexahedra");
    cmd->add_flag("--drop-cells", o->drop_cells, "read the hexahedra alone, dropping the other volume cells (tetrahedra, prisms, ...), which are refused by default: the part then changes");
    cmd->add_flag("--json", o->json, "JSON output");
    cmd->callback([o] {
        auto j = scan_mesh(o->file, o->strict, o->db, o->drop_cells);
        for (auto& w : j["warnings"]) std::cerr << "hexnode: warning: " << w.get<std::string>() << "\n";
        if (!o->vtk.empty()) {
            HexMesh m = read_hex_mesh(o->file, o->strict, o->drop_cells);
            AtomicFile f(o->vtk);
            write_singular_graph_vtk(m, singular_graph(m), f.stream(), "singular graph of " + o->file);
            f.commit();
        }
        std::string legend;  // "0 none, 1 (2,2,2), 2 (4,0,0)"
        if (!o->annotate.empty()) {
            check_mesh_output(o->annotate);
            const MeshEncoding encoding = parse_mesh_encoding(o->encoding);
            HexMesh m = read_hex_mesh(o->file, o->strict, o->drop_cells);
            const ScanFields sf = scan_fields(m, j);
            legend = "0 none";
            for (size_t i = 0; i < sf.legend.size(); ++i) legend += ", " + std::to_string(i + 1) + " " + sf.legend[i];
            AtomicFile f(o->annotate);
            write_hex_mesh(m, o->annotate, f.stream(), MeshWriteOptions{"hexnode scan of " + o->file + "; node_type " + legend, encoding, &sf.fields});
            f.commit();
            j["annotated"] = {{"file", o->annotate}, {"node_type_legend", sf.legend}};
        }
        if (o->json) std::cout << j.dump(2) << "\n";
        else write_scan_text(j, std::cout);
        if (!o->json && !o->annotate.empty()) std::cout << "annotated mesh -> " << o->annotate << " (node_type " << legend << ")\n";
    });
}

}  // namespace hexnode::cli
