// hexnode minimal: the decomposition of a type with the fewest splits.
#include <unistd.h>

#include <iomanip>
#include <iostream>

#include "canonical.h"
#include "commands.h"
#include "error.h"
#include "minimal_tree.h"
#include "signature.h"
#include "tree_order.h"

namespace hexnode::cli {

namespace {

long machine_memory_mb() {
    const long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGESIZE);
    return pages > 0 && size > 0 ? pages / 1024 * size / 1024 : 4096;
}

nlohmann::json minimal_json(const Triangulation& t, const MinimalTree& m, const MinimalOptions& mo) {
    return {{"key", canonical_key(t)}, {"signature", signature_of(t).str()}, {"found", m.found},
            {"exact", m.found}, {"splits", m.cost}, {"lower_bound", m.lower_bound},
            {"quality_bound", m.found ? nlohmann::json(m.quality) : nlohmann::json(nullptr)},
            {"min_quality", mo.min_quality}, {"universe_max_vertices", mo.max_vertices}, {"max_splits", mo.max_splits},
            {"limit", m.limit}, {"types_explored", m.types_explored}, {"splits_examined", m.splits_examined},
            {"expansions", m.expansions}, {"peak_rss_kb", m.peak_rss_kb}, {"recipe", m.recipe_lines()}};
}

}  // namespace

void add_minimal(CLI::App& app) {
    auto* cmd = app.add_subcommand("minimal",
                                   "The decomposition with the fewest splits of a type (exact within a universe; no database)");
    struct Opt {
        std::string what, order = "splits";
        int slack = 2, universe = 0, max_splits = 12;
        double time_limit = 0, min_quality = 0;
        long max_memory = 0;
        bool json = false, all = false, quiet = false;
    };
    auto o = std::make_shared<Opt>();
    cmd->add_option("type", o->what, "a signature or a file")->required();
    cmd->add_option("--slack", o->slack, "universe: types with at most n + slack vertices")->capture_default_str();
    cmd->add_option("--universe", o->universe, "universe: types with at most this many vertices (overrides --slack)");
    cmd->add_option("--max-splits", o->max_splits, "give up beyond this many splits (0..64)")->capture_default_str();
    cmd->add_option("--order", o->order, "splits: fewest splits; best: the highest quality bound first, then fewest splits")
        ->capture_default_str();
    cmd->add_option("--min-quality", o->min_quality, "leaves must have a quality bound >= this (0.951: only valence-5 curves)");
    cmd->add_flag("--all", o->all, "every Pareto-optimal tree: quality bound against splits");
    cmd->add_option("--time-limit", o->time_limit, "seconds per search (0: none)");
    cmd->add_option("--max-memory", o->max_memory, "MB of resident memory (default: half of the machine)");
    cmd->add_flag("--json", o->json, "JSON output");
    cmd->add_flag("--quiet", o->quiet, "no progress lines on stderr (elsewhere than on a terminal: one every 10 s)");
    cmd->callback([o] {
        const TreeOrder order = parse_tree_order(o->order);
        if (order == TreeOrder::first) throw InputError("minimal: --order first is not an order (use splits or best)");
        auto types = looks_like_signature(o->what) ? types_with_signature(signature_arg(o->what), default_threads()) : read_types(o->what);
        if (types.empty()) throw InputError("no type with signature " + o->what);
        nlohmann::json all = nlohmann::json::array();
        bool all_found = true, any_limit = false;
        Progress progress(o->quiet);
        for (auto& t : types) {
            MinimalOptions mo;
            mo.max_vertices = o->universe > 0 ? o->universe : t.n() + o->slack;
            mo.max_splits = o->max_splits;
            mo.min_quality = o->min_quality;
            mo.time_limit = o->time_limit;
            mo.max_memory_mb = o->max_memory > 0 ? o->max_memory : machine_memory_mb() / 2;
            mo.progress = progress.callback();
            std::vector<ParetoPoint> points;
            MinimalTree m;
            if (o->all || order == TreeOrder::best) {
                points = pareto_trees(t, mo);
                if (!points.empty()) m = points.front().tree;
                else m = minimal_tree(t, mo);  // none at any threshold: the plain search says why
            } else {
                m = minimal_tree(t, mo);
            }
            progress.done();
            nlohmann::json j = minimal_json(t, m, mo);
            j["order"] = name(order);
            // On a limit, the best tree at hand: the quick one (Proposition 1, then any shrinking split).
            const MinimalTree q = !m.found && !m.limit.empty() ? quick_tree(t) : MinimalTree{};
            if (q.found) j["best_found"] = {{"splits", q.cost}, {"proven_minimal", false}, {"recipe", q.recipe_lines()}};
            if (o->all) {
                j["pareto"] = nlohmann::json::array();
                for (auto& p : points) j["pareto"].push_back(minimal_json(t, p.tree, mo));
            }
            all.push_back(j);
            all_found = all_found && m.found;
            any_limit = any_limit || !m.limit.empty();
            if (o->json) continue;
            std::cout << j["signature"].get<std::string>() << "  key=" << j["key"].get<std::string>() << "  ";
            const std::string universe = "universe n <= " + std::to_string(mo.max_vertices);
            if (!m.found) {
                if (!m.limit.empty()) {
                    std::cout << "stopped by the " << m.limit << ": at least " << m.lower_bound << " splits proven (" << universe
                              << ", " << m.expansions << " expansions)\n";
                    if (q.found) {
                        std::cout << "  best tree found (quick, not proven minimal): " << q.cost << " splits, gap <= "
                                  << q.cost - m.lower_bound << "\n";
                        for (auto& l : q.recipe_lines()) std::cout << "    " << l << "\n";
                    }
                }
                else
                    std::cout << "no decomposition with <= " << o->max_splits << " splits within n <= " << mo.max_vertices << "\n";
                continue;
            }
            auto show = [&](const MinimalTree& x) {
                std::cout << "fewest splits: " << x.cost << " (exact: every tree with fewer was refuted), quality bound "
                          << std::fixed << std::setprecision(3) << x.quality << std::defaultfloat << "  (" << universe << ", "
                          << x.types_explored << " types listed, " << x.expansions << " expansions, peak "
                          << x.peak_rss_kb / 1024 << " MB)\n";
                for (auto& l : x.recipe_lines()) std::cout << "  " << l << "\n";
            };
            if (order == TreeOrder::best && !o->all) std::cout << "best (quality bound first): ";
            if (!o->all) {
                show(m);
                continue;
            }
            std::cout << points.size() << " Pareto-optimal trees (quality bound against splits)\n";
            for (auto& p : points) {
                std::cout << "  quality >= " << std::fixed << std::setprecision(3) << p.quality << std::defaultfloat << ": ";
                show(p.tree);
            }
            if (!points.empty() && !points.back().tree.limit.empty())
                std::cout << "  (lower qualities not searched: " << points.back().tree.limit << ")\n";
        }
        if (o->json) std::cout << all.dump(2) << "\n";
        if (!all_found || any_limit) throw ExitCode{kExitOpen};
    });
}

}  // namespace hexnode::cli
