// hexnode convert: a hex mesh from one format into another (mesh_format.h).
#include <iostream>
#include <memory>

#include "atomic_file.h"
#include "commands.h"
#include "mesh_format.h"

namespace hexnode::cli {

void add_convert(CLI::App& app) {
    auto* cmd = app.add_subcommand("convert", "Write a hex mesh in another format (by extension: " + mesh_extensions() + ")");
    struct Opt {
        std::string in, out, encoding = "auto";
        bool strict = false, drop_cells = false, json = false;
    };
    auto o = std::make_shared<Opt>();
    cmd->add_option("mesh", o->in, "a hex mesh (" + mesh_extensions() + ")")->required();
    cmd->add_option("-o,--output", o->out, "the mesh in the format its extension names, written atomically")->required();
    cmd->add_option("--encoding", o->encoding,
                    "auto (the format's default: ASCII .vtk, zlib-compressed .vtu), ascii, binary (.vtk, .vtu) or zlib (.vtu)")
        ->capture_default_str();
    cmd->add_flag("--strict", o->strict, "reject cells that are not hexahedra");
    cmd->add_flag("--drop-cells", o->drop_cells, "read the hexahedra alone, dropping the other volume cells (tetrahedra, prisms, ...), which are refused by default: the part then changes");
    cmd->add_flag("--json", o->json, "JSON output");
    cmd->callback([o] {
        check_mesh_output(o->out);
        const MeshEncoding encoding = parse_mesh_encoding(o->encoding);
        const HexMesh m = read_hex_mesh(o->in, o->strict, o->drop_cells);
        AtomicFile f(o->out);
        write_hex_mesh(m, o->out, f.stream(), MeshWriteOptions{"hexnode convert of " + o->in, encoding, nullptr});
        f.commit();
        const std::string from = mesh_format_of(o->in)->name, to = mesh_format_of(o->out)->name;
        if (o->json) {
            std::cout << nlohmann::json{{"input", o->in}, {"output", o->out}, {"from", from}, {"to", to}, {"points", m.points.size()},
                                        {"hexes", m.hexes.size()}, {"ignored_cells", m.ignored_cells}}
                             .dump(2)
                      << "\n";
            return;
        }
        std::cout << o->in << " (" << from << "): " << m.points.size() << " points, " << m.hexes.size() << " hexes -> " << o->out << " (" << to
                  << ")\n";
    });
}

}  // namespace hexnode::cli
