// hexnode scan / local-mesh: node types of real hex meshes, and the local
// mesh of a node type.
#include <filesystem>
#include <iostream>

#include "atomic_file.h"
#include "canonical.h"
#include "certificate_db.h"
#include "commands.h"
#include "error.h"
#include "generator.h"
#include "hex_mesh.h"
#include "local_mesh.h"
#include "mesh_format.h"
#include "mesh_scan.h"
#include "reader.h"
#include "recipe_tree.h"
#include "signature.h"
#include "singular_graph.h"
#include "split.h"

namespace hexnode::cli {

void add_scan(CLI::App& app) {
    auto* cmd = app.add_subcommand("scan", "Find the singular nodes of a hex mesh (VTK or MEDIT), their types and recipes");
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

namespace {

/// The one type named by a signature (with --key when several share it) or
/// by a file holding one triangulation, in its canonical labelling. Throws
/// InputError listing the keys when the choice is ambiguous.
Triangulation resolve_one_type(const std::string& what, const std::string& key) {
    std::vector<Triangulation> types;
    if (!what.empty() && what[0] == '(') {
        types = types_with_signature(parse_signature(what), 1);
    } else {
        auto in = open_input(what);
        TriangulationReader r(*in);
        while (auto t = r.next()) types.push_back(t->relabelled(canonical_form(*t).canon));
    }
    if (!key.empty()) {
        std::vector<Triangulation> k;
        for (auto& t : types)
            if (canonical_key(t) == key) k.push_back(t);
        types = k;
    }
    if (types.empty()) throw InputError("no such type: " + what + (key.empty() ? "" : " with key " + key));
    if (types.size() > 1) {
        std::string keys;
        for (auto& t : types) {
            keys += ' ';
            keys += canonical_key(t);
        }
        throw InputError(std::to_string(types.size()) + " types have signature " + what + "; choose one with --key:" + keys);
    }
    return types[0];
}

}  // namespace

void add_local_mesh(CLI::App& app) {
    auto* cmd = app.add_subcommand("local-mesh", "The hex mesh of the star of a node of a type (one hex per triangle of T)");
    struct Opt {
        std::string what, out, key;
        bool placed = false;
    };
    auto o = std::make_shared<Opt>();
    cmd->add_option("type", o->what, "a signature or a file with one triangulation")->required();
    cmd->add_flag("--placed", o->placed, "the points as placed on the sphere (radii 1, sqrt 2, sqrt 3), not optimised afterwards");
    cmd->add_option("-o,--output", o->out, "the mesh file to write (.vtk or .mesh)")->required();
    cmd->add_option("--key", o->key, "with a signature shared by several types: the type's key");
    cmd->callback([o] {
        const Triangulation t = resolve_one_type(o->what, o->key);
        auto m = local_mesh(t, !o->placed);
        AtomicFile f(o->out);
        write_hex_mesh(m, o->out, f.stream(), "hexnode local mesh of " + signature_of(t).str() + " key " + canonical_key(t));
        f.commit();
        std::cout << "local mesh of " << signature_of(t).str() << ": " << m.hexes.size() << " hexes, " << m.points.size()
                  << " points -> " << o->out << "\n";
    });
}

}  // namespace hexnode::cli

#include "drawing.h"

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

#include "recipe_drawing.h"

namespace hexnode::cli {

void add_draw_recipe(CLI::App& app) {
    auto* cmd = app.add_subcommand("draw-recipe", "The decomposition tree of a type as one SVG: each split a box with the parent's drawing and cycle, arrows to the children");
    struct Opt {
        std::string what, out, key, db = kDefaultDb;
        double box = 200;
    };
    auto o = std::make_shared<Opt>();
    cmd->add_option("type", o->what, "a signature or a file with one triangulation")->required();
    cmd->add_option("-o,--output", o->out, "the SVG file to write")->required();
    cmd->add_option("--key", o->key, "with a signature shared by several types: the type's key");
    cmd->add_option("--db", o->db, "certificate database (else the tree is found on the fly)")->capture_default_str();
    cmd->add_option("--box", o->box, "size of each drawing in px")->capture_default_str()->check(CLI::Range(80.0, 2000.0));
    cmd->callback([o] {
        const Triangulation t = resolve_one_type(o->what, o->key);
        std::unique_ptr<CertificateDb> db;
        if (database_exists(o->db)) db = std::make_unique<CertificateDb>(o->db, DbAccess::read_only);
        else std::cerr << "hexnode: warning: database " << o->db << " not found: the tree is found on the fly\n";
        auto tree = recipe_tree(db.get(), t);
        if (!tree.found()) throw InputError("no decomposition of " + signature_of(t).str() + " found");
        RecipeDrawOptions d;
        d.box = o->box;
        AtomicFile f(o->out);
        f.stream() << svg_recipe_tree(tree, d);
        f.commit();
        std::cout << "decomposition of " << signature_of(t).str() << ": " << tree.splits() << " splits, depth " << tree.depth() << " ("
                  << tree.source << ") -> " << o->out << "\n";
    });
}

}  // namespace hexnode::cli
