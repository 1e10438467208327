// hexnode local-mesh: the hex mesh of the star of a node of a type.
#include <iostream>
#include <vector>

#include "atomic_file.h"
#include "canonical.h"
#include "commands.h"
#include "error.h"
#include "generator.h"
#include "local_mesh.h"
#include "mesh_picture.h"
#include "mesh_format.h"
#include "reader.h"
#include "signature.h"

namespace hexnode::cli {

void add_local_mesh(CLI::App& app) {
    auto* cmd = app.add_subcommand("local-mesh", "The hex mesh of the star of a node of a type (one hex per triangle of T)");
    struct Opt {
        std::string what, out, key, picture;
        bool placed = false;
    };
    auto o = std::make_shared<Opt>();
    cmd->add_option("type", o->what, "a signature or a file with one triangulation")->required();
    cmd->add_flag("--placed", o->placed, "the points as placed on the sphere (radii 1, sqrt 2, sqrt 3), not optimised afterwards");
    cmd->add_option("-o,--output", o->out, "the mesh file to write (" + mesh_extensions() + ")")->required();
    cmd->add_option("--key", o->key, "with a signature shared by several types: the type's key");
    cmd->add_option("--picture", o->picture, "also draw the mesh as an SVG picture (shaded boundary, singular edges coloured by valence)");
    cmd->callback([o] {
        const Triangulation t = resolve_one_type(o->what, o->key);
        auto m = local_mesh(t, !o->placed);
        AtomicFile f(o->out);
        write_hex_mesh(m, o->out, f.stream(), "hexnode local mesh of " + signature_of(t).str() + " key " + canonical_key(t));
        f.commit();
        if (!o->picture.empty()) {
            MeshPictureOptions po;
            po.caption = "local mesh of " + signature_of(t).str() + ", " + std::to_string(m.hexes.size()) + " hexes";
            AtomicFile p(o->picture);
            p.stream() << svg_mesh_picture(m, po);
            p.commit();
        }
        std::cout << "local mesh of " << signature_of(t).str() << ": " << m.hexes.size() << " hexes, " << m.points.size()
                  << " points -> " << o->out << "\n";
    });
}

}  // namespace hexnode::cli
