// hexnode query: a stored type's decomposition recipe, and what the
// database claims of it.
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "canonical.h"
#include "certificate_db.h"
#include "commands.h"
#include "error.h"
#include "minimal_tree.h"
#include "recipe_tree.h"
#include "signature.h"
#include "tree_order.h"

namespace hexnode::cli {

namespace {

/// N of a class text "n<=12 ..." (0 when absent).
int class_max_n(const std::string& cls) {
    if (cls.rfind("n<=", 0) != 0) return 0;
    try {
        return std::stoi(cls.substr(3));
    } catch (const std::exception&) {
        return 0;
    }
}

/// Why a signature has no stored type: Euler's formula, or the database's
/// class holds every type of that size and none has it, or it is outside
/// the class (and how to get its recipe anyway).
std::string no_type_message(const Signature& sig, const std::string& db_path, const std::string& cls) {
    if (!sig.euler_consistent()) {
        long sum = 0;
        for (size_t i = 0; i < sig.counts.size(); ++i) sum += (6 - static_cast<long>(i + 3)) * sig.counts[i];
        return "no triangulation has signature " + sig.str() + ": the sum over the degrees d of (6 - d) x count must be 12 "
               "(Euler's formula), and here it is " + std::to_string(sum);
    }
    const int max_n = class_max_n(cls);
    if (sig.n() <= max_n)
        return "no triangulation has signature " + sig.str() + ": " + db_path + " holds every type with n <= " +
               std::to_string(max_n) + " (class " + cls + ") and none has it";
    return "signature " + sig.str() + " has n = " + std::to_string(sig.n()) + ", outside " + db_path + " (class " + cls +
           "); decompose it on the fly: hexnode minimal \"" + sig.str() + "\" --order best, or hexnode draw-recipe \"" +
           sig.str() + "\" -o tree.svg";
}

std::string default_db() {
    for (const char* p : {kDefaultDb, "results/certificates-n10.sqlite"})
        if (std::error_code ec; std::filesystem::exists(p, ec)) return p;
    return kDefaultDb;
}

/// "(2,3,0) curve, valence 3": a leaf's line in a recipe.
std::string leaf_line(const RecipeTree::Node& x) { return x.signature + " " + x.leaf; }

/// The JSON of the database tree below node i: the type's stored facts, and
/// its leaf line or its split with both children.
nlohmann::json tree_json(const RecipeTree& tree, int i) {
    const auto& x = tree.nodes[i];
    const TypeRow& r = *x.row;
    nlohmann::json j{{"key", r.key}, {"signature", r.signature}, {"n", r.n}, {"class", name(r.cls)},
                     {"status", name(r.status)}, {"tree_size", r.tree_size}, {"depth", r.depth}};
    if (x.is_leaf()) {
        j["leaf"] = leaf_line(x);
        return j;
    }
    j["split"] = {{"k", x.k}, {"cycle", x.cycle}, {"rule", name(r.rule)}, {"left", tree_json(tree, x.left)},
                  {"right", tree_json(tree, x.right)}};
    return j;
}

/// The JSON of a type with no certificate in the database.
nlohmann::json uncertified_json(const TypeRow& r) {
    return {{"key", r.key}, {"signature", r.signature}, {"n", r.n}, {"class", name(r.cls)},
            {"status", name(r.status)}, {"tree_size", r.tree_size}, {"depth", r.depth}};
}

/// "among trees whose types have at most 12 vertices (14 where needed)"
/// from a class text "n<=12 slack=2 order=best [explore_slack=1]".
std::string universe_text(const std::string& cls) {
    auto num = [&](const std::string& word, int dflt) {
        auto p = cls.find(word);
        if (p == std::string::npos) return dflt;
        try {
            return std::stoi(cls.substr(p + word.size()));
        } catch (const std::exception&) {
            return dflt;
        }
    };
    const int n = class_max_n(cls), slack = num(" slack=", 0), explore = num("explore_slack=", 0);
    std::string s = "among trees whose types have at most " + std::to_string(n + explore) + " vertices";
    if (slack > explore) s += " (" + std::to_string(n + slack) + " for types with no tree there)";
    return s;
}

/// What the stored tree is, in words, and the same facts into j.
std::string tree_claim(CertificateDb& db, const TypeRow& r, const RecipeTree& tree, const std::string& cls, nlohmann::json& j) {
    const double q = tree.quality_bound();
    const auto ann = db.annotation(r.key);
    const bool ordered = cls.find("order=best") != std::string::npos || cls.find("order=splits") != std::string::npos ||
                         cls.find(" minimal") != std::string::npos;
    std::ostringstream s;
    s << std::fixed << std::setprecision(3) << "quality bound " << q << " (leaves:";
    for (int v : tree.leaf_valences()) s << " " << v;
    s << "); ";
    j["quality_bound"] = q;
    j["class"] = cls;
    if (!ordered || !ann) {
        s << "the first decomposition found (database class " << cls << "), not optimised";
        j["order"] = "first";
        j["exact"] = false;
        return s.str();
    }
    const bool best = cls.find("order=best") != std::string::npos;
    const long gap = r.tree_size - ann->optimum;
    j["order"] = best ? "best" : "splits";
    j["optimum"] = ann->optimum;
    j["gap"] = gap;
    j["exact"] = gap == 0;
    s << (best ? "best by quality bound, then splits, then largest valence" : "fewest splits") << " " << universe_text(cls) << "; ";
    if (gap == 0)
        s << "exact: no tree" << (best ? " with this quality bound" : "") << " has fewer splits";
    else
        s << "best found in the stored trees: the optimum" << (best ? " at this bound" : "") << " has " << ann->optimum
          << " splits (gap " << gap << ")";
    return s.str();
}

}  // namespace

void add_query(CLI::App& app) {
    auto* cmd = app.add_subcommand("query", "The decomposition recipe of a signature or of the triangulations in a file");
    struct Opt {
        std::string what, db;
        bool json = false, all = false;
        double time_limit = 60;
    };
    auto o = std::make_shared<Opt>();
    cmd->add_option("type", o->what, "a signature such as \"(0,0,12)\", or a file (graph6, planar code, face list)")->required();
    cmd->add_option("--db", o->db, "the certificate database (default: results/certificates-n12.sqlite)");
    cmd->add_flag("--all", o->all, "also the Pareto-optimal trees (quality bound against splits), searched on the fly");
    cmd->add_option("--time-limit", o->time_limit, "seconds per --all search")->capture_default_str();
    cmd->add_flag("--json", o->json, "JSON output");
    cmd->callback([o] {
        const std::string path = o->db.empty() ? default_db() : o->db;
        if (!database_exists(path)) throw InputError("database " + path + " does not exist (run hexnode certify or hexnode run)");
        CertificateDb db(path, DbAccess::read_only);
        std::vector<TypeRow> rows;
        if (looks_like_signature(o->what)) {
            auto sig = signature_arg(o->what);
            rows = db.types_with_signature(sig.str());
            if (rows.empty()) throw InputError(no_type_message(sig, path, db.meta("class").value_or("?")));
        } else {
            for (auto& t : read_types(o->what)) {
                auto key = canonical_key(t);
                auto r = db.type(key);
                if (!r) throw InputError("type " + key + " (" + signature_of(t).str() + ") is not in " + path);
                rows.push_back(*r);
            }
        }
        nlohmann::json all = nlohmann::json::array();
        const std::string cls = db.meta("class").value_or("?");
        for (auto& r : rows) {
            const RecipeTree tree = database_tree(db, r.key);
            nlohmann::json j = tree.found() ? tree_json(tree, 0) : uncertified_json(r);
            const std::string claim = tree.found() ? tree_claim(db, r, tree, cls, j) : "";
            std::vector<ParetoPoint> pareto;
            if (o->all && r.status != TypeStatus::leaf) {
                MinimalOptions mo;
                mo.max_vertices = std::max(r.n, class_max_n(cls));
                mo.time_limit = o->time_limit;
                pareto = pareto_trees(CertificateDb::decode(r), mo);
                j["pareto"] = nlohmann::json::array();
                for (auto& p : pareto)
                    j["pareto"].push_back({{"quality_bound", p.quality}, {"splits", p.tree.cost}, {"exact", true},
                                           {"universe_max_vertices", mo.max_vertices}, {"recipe", p.tree.recipe_lines()},
                                           {"limit", p.tree.limit}});
            }
            all.push_back(j);
            if (o->json) continue;
            std::cout << r.signature << "  key=" << r.key << "  n=" << r.n << "  aut=" << r.aut << "  class=" << name(r.cls);
            if (r.status == TypeStatus::leaf) {
                std::cout << "  (a leaf: " << leaf_line(tree.nodes.at(0)) << ")\n";
                continue;
            }
            std::cout << "  splits=" << r.tree_size << "  depth=" << r.depth << "  rule=" << name(r.rule) << "\n";
            if (!tree.found()) std::cout << "  " << r.signature << " has no certificate (status " << name(r.status) << ")\n";
            if (!claim.empty()) std::cout << "  " << claim << "\n";
            for (auto& l : tree.lines()) std::cout << "  " << l << "\n";
            if (o->all) {
                std::cout << "  Pareto-optimal trees within n <= " << std::max(r.n, class_max_n(cls))
                          << " (exact fewest splits per quality bound, searched now):\n";
                for (auto& p : pareto) {
                    std::cout << "    quality bound " << std::fixed << std::setprecision(3) << p.quality << std::defaultfloat
                              << ": " << p.tree.cost << " splits\n";
                    for (auto& l : p.tree.recipe_lines()) std::cout << "      " << l << "\n";
                }
                if (pareto.empty() || !pareto.back().tree.limit.empty())
                    std::cout << "    (search stopped: " << (pareto.empty() ? std::string("nothing found") : pareto.back().tree.limit)
                              << ")\n";
            }
        }
        if (o->json) std::cout << all.dump(2) << "\n";
    });
}

}  // namespace hexnode::cli
