// hexnode scan: the node types of a real hex mesh, their recipes, and its
// singular graph for ParaView.
#include <iostream>

#include "atomic_file.h"
#include "commands.h"
#include "hex_mesh.h"
#include "mesh_format.h"
#include "mesh_scan.h"
#include "singular_graph.h"

namespace hexnode::cli {

void add_scan(CLI::App& app) {
    auto* cmd = app.add_subcommand("scan", "Find the singular nodes of a hex mesh (" + mesh_extensions() + "), their types and recipes");
    struct Opt {
        std::string file, db = kDefaultDb, vtk;
        bool json = false, strict = false;
    };
    auto o = std::make_shared<Opt>();
    cmd->add_option("mesh", o->file, "a legacy VTK (.vtk) or MEDIT (.mesh) hex mesh")->required();
    cmd->add_option("--db", o->db, "certificate database for the recipes")->capture_default_str();
    cmd->add_option("--vtk", o->vtk, "write the singular graph (edges with their valence, nodes marked) for ParaView");
    cmd->add_flag("--strict", o->strict, "reject cells that are not hexahedra");
    cmd->add_flag("--json", o->json, "JSON output");
    cmd->callback([o] {
        auto j = scan_mesh(o->file, o->strict, o->db);
        for (auto& w : j["warnings"]) std::cerr << "hexnode: warning: " << w.get<std::string>() << "\n";
        if (!o->vtk.empty()) {
            HexMesh m = read_hex_mesh(o->file, o->strict);
            AtomicFile f(o->vtk);
            write_singular_graph_vtk(m, singular_graph(m), f.stream(), "singular graph of " + o->file);
            f.commit();
        }
        if (o->json) std::cout << j.dump(2) << "\n";
        else write_scan_text(j, std::cout);
    });
}

}  // namespace hexnode::cli
