// hexnode scan / local-mesh: node types of real hex meshes, and the local
// mesh of a node type.
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>

#include "atomic_file.h"
#include "canonical.h"
#include "certificate_db.h"
#include "decomposer.h"
#include "commands.h"
#include "error.h"
#include "hex_mesh.h"
#include "local_mesh.h"
#include "recipe_tree.h"
#include "reader.h"
#include "signature.h"
#include "singular_graph.h"
#include "split.h"

namespace hexnode::cli {

namespace {

struct Recipe1 {
    std::string recipe, source;
    long splits = -1;
};

/// The first split of a type's decomposition and its size: from the
/// database, else found on the fly (recipe_tree).
Recipe1 recipe_of(CertificateDb* db, const Triangulation& t) {
    auto tree = recipe_tree(db, t);
    Recipe1 r;
    r.source = tree.source.rfind("database", 0) == 0 ? "database" : "on the fly";
    if (!tree.found()) {
        r.recipe = "none found";
        return r;
    }
    r.splits = tree.splits();
    r.recipe = tree.lines().front();  // "(0,4,4) = (0,5,2) +4 (0,5,2)", or the leaf's class
    return r;
}

}  // namespace

nlohmann::json scan_mesh(const std::string& path, bool strict, const std::string& db_path) {
    HexMesh m = read_hex_mesh(path, strict);
    check_faces(m);
    auto g = singular_graph(m);
    std::unique_ptr<CertificateDb> db;
    if (!db_path.empty() && std::filesystem::exists(db_path)) db = std::make_unique<CertificateDb>(db_path, false);
    else if (!db_path.empty()) m.warnings.push_back("database " + db_path + " not found: every recipe is certified on the fly");
    nlohmann::json j;
    j["file"] = path;
    j["hexes"] = m.hexes.size();
    j["vertices"] = m.points.size();
    j["ignored_cells"] = m.ignored_cells;
    j["warnings"] = m.warnings;
    auto inv = inverted_hexes(m);
    j["inverted_hexes"] = inv.size();
    long sing_edges = 0;
    for (auto& e : g.edges) sing_edges += e.singular();
    j["singular_edges"] = sing_edges;
    j["nodes"] = nlohmann::json::array();
    std::map<std::string, long> per_sig;
    for (int v : g.nodes) {
        nlohmann::json n{{"vertex", v}, {"position", m.points[v]}};
        try {
            auto t = vertex_link(m, g, v);
            auto key = canonical_key(t);
            auto r = recipe_of(db.get(), t);
            n["signature"] = signature_of(t).str();
            n["key"] = key;
            n["recipe"] = r.recipe;
            n["splits"] = r.splits;
            n["recipe_source"] = r.source;
            ++per_sig[n["signature"].get<std::string>()];
        } catch (const InputError& e) {
            n["signature"] = "";
            n["error"] = e.what();
            ++per_sig["non-manifold"];
        }
        j["nodes"].push_back(n);
    }
    j["curves"] = nlohmann::json::array();
    std::map<int, long> per_val;
    long closed = 0;
    for (auto& c : g.curves) {
        j["curves"].push_back({{"valence", c.valence}, {"closed", c.closed}, {"edges", c.vertices.size() - 1},
                               {"ends", {c.vertices.front(), c.vertices.back()}}});
        ++per_val[c.valence];
        closed += c.closed;
    }
    j["summary"] = {{"nodes_per_signature", per_sig}, {"closed_curves", closed}};
    nlohmann::json pv = nlohmann::json::object();
    for (auto& [k, c] : per_val) pv[std::to_string(k)] = c;
    j["summary"]["curves_per_valence"] = pv;
    return j;
}

void add_scan(CLI::App& app) {
    auto* cmd = app.add_subcommand("scan", "Find the singular nodes of a hex mesh (VTK or MEDIT), their types and recipes");
    struct Opt {
        std::string file, db = "results/certificates-n12.sqlite", vtk;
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
            auto g = singular_graph(m);
            AtomicFile f(o->vtk);
            auto& out = f.stream();
            std::vector<const SingularGraph::Edge*> se;
            for (auto& e : g.edges)
                if (e.singular()) se.push_back(&e);
            out << "# vtk DataFile Version 3.0\nsingular graph of " << o->file << "\nASCII\nDATASET POLYDATA\nPOINTS " << m.points.size()
                << " double\n";
            out.precision(17);
            for (auto& p : m.points) out << p[0] << " " << p[1] << " " << p[2] << "\n";
            out << "VERTICES " << g.nodes.size() << " " << 2 * g.nodes.size() << "\n";
            for (int v : g.nodes) out << "1 " << v << "\n";
            out << "LINES " << se.size() << " " << 3 * se.size() << "\n";
            for (auto* e : se) out << "2 " << e->a << " " << e->b << "\n";
            out << "CELL_DATA " << g.nodes.size() + se.size() << "\nSCALARS valence int 1\nLOOKUP_TABLE default\n";
            for (size_t i = 0; i < g.nodes.size(); ++i) out << "0\n";
            for (auto* e : se) out << e->valence << "\n";
            f.commit();
        }
        if (o->json) {
            std::cout << j.dump(2) << "\n";
            return;
        }
        std::cout << o->file << ": " << j["hexes"] << " hexes, " << j["vertices"] << " vertices, " << j["singular_edges"]
                  << " singular edges, " << j["nodes"].size() << " nodes, " << j["curves"].size() << " curves ("
                  << j["summary"]["closed_curves"] << " closed)";
        if (j["inverted_hexes"].get<long>()) std::cout << ", " << j["inverted_hexes"] << " INVERTED hexes";
        std::cout << "\nnodes per signature:";
        for (auto& [k, v] : j["summary"]["nodes_per_signature"].items()) std::cout << "  " << k << ": " << v;
        std::cout << "\ncurves per valence:";
        for (auto& [k, v] : j["summary"]["curves_per_valence"].items()) std::cout << "  " << k << ": " << v;
        std::cout << "\n";
        if (!j["nodes"].empty()) std::cout << "  vertex  position                      signature      splits  recipe (source)  key\n";
        for (auto& n : j["nodes"]) {
            char pos[96];
            std::snprintf(pos, sizeof pos, "(%.3f, %.3f, %.3f)", n["position"][0].get<double>(), n["position"][1].get<double>(),
                          n["position"][2].get<double>());
            std::cout << std::setw(8) << n["vertex"].get<int>() << "  " << std::left << std::setw(28) << pos << std::right << "  ";
            if (n.contains("error")) {
                std::cout << "non-manifold: " << n["error"].get<std::string>() << "\n";
                continue;
            }
            std::cout << std::left << std::setw(14) << n["signature"].get<std::string>() << std::right << std::setw(7)
                      << n["splits"].get<long>() << "  " << n["recipe"].get<std::string>() << " (" << n["recipe_source"].get<std::string>()
                      << ")  " << n["key"].get<std::string>() << "\n";
        }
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
    };
    auto o = std::make_shared<Opt>();
    cmd->add_option("type", o->what, "a signature or a file with one triangulation")->required();
    cmd->add_option("-o,--output", o->out, "the VTK file to write")->required();
    cmd->add_option("--key", o->key, "with a signature shared by several types: the type's key");
    cmd->callback([o] {
        const Triangulation t = resolve_one_type(o->what, o->key);
        auto m = local_mesh(t);
        AtomicFile f(o->out);
        write_vtk(m, f.stream(), "hexnode local mesh of " + signature_of(t).str() + " key " + canonical_key(t));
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
        std::string what, out, key, db = "results/certificates-n12.sqlite";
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
        if (std::filesystem::exists(o->db)) db = std::make_unique<CertificateDb>(o->db, false);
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
