// hexnode draw: a planar drawing (SVG) of a type, a split cycle highlighted.
#include <iostream>

#include "atomic_file.h"
#include "certificate_db.h"
#include "commands.h"
#include "drawing.h"
#include "signature.h"
#include "split.h"

namespace hexnode::cli {

void add_draw(CLI::App& app) {
    auto* cmd = app.add_subcommand("draw", "A planar drawing (SVG) of a type, vertices coloured by degree; optionally a split cycle highlighted");
    struct Opt {
        std::string what, out, key, cycle;
    };
    auto o = std::make_shared<Opt>();
    cmd->add_option("type", o->what, "a signature or a file with one triangulation")->required();
    cmd->add_option("-o,--output", o->out, "the SVG file to write")->required();
    cmd->add_option("--key", o->key, "with a signature shared by several types: the type's key");
    cmd->add_option("--cycle", o->cycle, "highlight this cycle (vertex indices of the type's canonical labelling)");
    cmd->callback([o] {
        const Triangulation t = resolve_one_type(o->what, o->key);
        DrawOptions d;
        if (!o->cycle.empty()) {
            d.cycle = split_ints(o->cycle);
            split(t, d.cycle);  // throws unless a simple cycle of the type
        }
        AtomicFile f(o->out);
        f.stream() << svg_drawing(t, d);
        f.commit();
        std::cout << "drawing of " << signature_of(t).str() << " -> " << o->out << "\n";
    });
}

}  // namespace hexnode::cli
