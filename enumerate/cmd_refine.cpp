// hexnode refine: split every hex into 2 x 2 x 2 (hex_refinement.h).
#include <climits>
#include <filesystem>
#include <iostream>
#include <memory>

#include "atomic_file.h"
#include "commands.h"
#include "error.h"
#include "hex_refinement.h"
#include "memory_budget.h"
#include "mesh_format.h"

namespace hexnode::cli {

namespace {

std::string gigabytes(double bytes) { return format("%.2f GB", bytes / 1e9); }

/// Refuses, before the work, a refinement whose result will not fit: its
/// indices in 32 bits, its peak in the memory this process may allocate,
/// its file on the output's file system.
void check_refinement_fits(const HexMesh& m, int levels, const std::string& in, const std::string& out) {
    const RefinementSize size = refinement_size(m, levels);
    const std::string what = "refine --levels " + std::to_string(levels) + " of " + in + ": " + std::to_string(m.hexes.size()) +
                             " hexes become " + std::to_string(size.hexes) + " hexes and " + std::to_string(size.points) + " points";
    if (size.hexes > INT_MAX || size.points > INT_MAX) throw InputError(what + ", more than the 2^31 - 1 a mesh can index: refine fewer levels");
    if (const double room = allocatable_bytes(); size.memory_bytes > room)
        throw InputError(what + ", about " + gigabytes(size.memory_bytes) + " of memory, and this process may allocate " + gigabytes(room) +
                         " (the machine's available memory, ulimit -v and -d): refine fewer levels, or refine the refined mesh "
                         "on a larger machine");
    std::error_code ec;
    const auto folder = std::filesystem::absolute(out, ec).parent_path();
    const auto space = std::filesystem::space(folder, ec);
    if (!ec && size.file_bytes > double(space.available))
        throw InputError(what + ", a file of about " + gigabytes(size.file_bytes) + ", and " + folder.string() + " has " +
                         gigabytes(double(space.available)) + " free: refine fewer levels or write elsewhere");
}

}  // namespace

void add_refine(CLI::App& app) {
    auto* cmd = app.add_subcommand("refine", "Refine a hex mesh uniformly (every hex into 2 x 2 x 2 per level; the singular structure stays)");
    struct Opt {
        std::string in, out;
        int levels = 1;
        bool strict = false, drop_cells = false, json = false;
    };
    auto o = std::make_shared<Opt>();
    cmd->add_option("mesh", o->in, "a hex mesh (" + mesh_extensions() + ")")->required();
    cmd->add_option("-o,--output", o->out, "the refined mesh (" + mesh_extensions() + " by extension), written atomically")->required();
    cmd->add_option("--levels", o->levels, "refinement levels, 0..4 (8^levels times the hexes; refused up front when the result will not fit in memory or on disk)")->capture_default_str();
    cmd->add_flag("--strict", o->strict, "reject cells that are not hexahedra");
    cmd->add_flag("--drop-cells", o->drop_cells, "read the hexahedra alone, dropping the other volume cells (tetrahedra, prisms, ...), which are refused by default: the part then changes");
    cmd->add_flag("--json", o->json, "JSON output");
    cmd->callback([o] {
        check_mesh_output(o->out);
        refinement_size(HexMesh{}, o->levels);  // the range, before the mesh is read
        const HexMesh m = read_hex_mesh(o->in, o->strict, o->drop_cells);
        check_refinement_fits(m, o->levels, o->in, o->out);
        const HexMesh r = refine_hex_mesh(m, o->levels);
        AtomicFile f(o->out);
        write_hex_mesh(r, o->out, f.stream(), "hexnode refine --levels " + std::to_string(o->levels) + " of " + o->in);
        f.commit();
        if (o->json) {
            std::cout << nlohmann::json{{"input", o->in},        {"output", o->out},          {"levels", o->levels},
                                        {"hexes_before", m.hexes.size()}, {"hexes_after", r.hexes.size()}, {"points_after", r.points.size()}}
                             .dump(2)
                      << "\n";
            return;
        }
        std::cout << o->in << ": " << m.hexes.size() << " hexes -> " << r.hexes.size() << " hexes, " << r.points.size() << " points -> " << o->out
                  << "\n";
    });
}

}  // namespace hexnode::cli
