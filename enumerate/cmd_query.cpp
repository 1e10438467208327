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
#include "type_query.h"
#include "signature.h"
#include "tree_order.h"

namespace hexnode::cli {

namespace {

/// The default database, or the n <= 10 one where only that is there (a
/// clone after hexnode run --out .).
std::string default_db() {
    const std::string d = default_database();
    if (std::error_code ec; !std::filesystem::exists(d, ec) && std::filesystem::exists("results/certificates-n10.sqlite", ec))
        return "results/certificates-n10.sqlite";
    return d;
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
        if (!database_exists(path)) throw InputError("database " + path + " does not exist: " + database_advice());
        CertificateDb db(path, DbAccess::read_only);
        std::vector<TypeRow> rows;
        if (looks_like_signature(o->what)) {
            rows = query_rows(db, signature_arg(o->what));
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
            auto [j, lines] = query_type(db, r);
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
            for (auto& l : lines) std::cout << l << "\n";
            if (o->all && r.status != TypeStatus::leaf) {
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
