// hexnode draw-recipe: a type's decomposition tree as one SVG.
#include <iostream>
#include <memory>

#include "atomic_file.h"
#include "certificate_db.h"
#include "commands.h"
#include "error.h"
#include "recipe_drawing.h"
#include "recipe_tree.h"
#include "signature.h"

namespace hexnode::cli {

void add_draw_recipe(CLI::App& app) {
    auto* cmd = app.add_subcommand("draw-recipe", "The decomposition tree of a type as one SVG: each split a box with the parent's drawing and cycle, arrows to the children");
    struct Opt {
        std::string what, out, key, db = default_database();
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
