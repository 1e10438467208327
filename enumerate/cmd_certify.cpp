// hexnode certify / query / splits / check-recipe: decompositions and their
// certificates.
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <thread>

#include <unistd.h>

#include "canonical.h"
#include "certificate_db.h"
#include "certification.h"
#include "commands.h"
#include "error.h"
#include "generator.h"
#include "minimal_tree.h"
#include "reader.h"
#include "recipe.h"
#include "recipe_tree.h"
#include "signature.h"
#include "split_orbits.h"
#include "tree_order.h"

namespace hexnode::cli {

namespace {

/// "(0,0,12)", or "0,0,12" when no file has that name: a signature.
bool looks_like_signature(const std::string& s) {
    auto p = s.find_first_not_of(" \t");
    if (p != std::string::npos && s[p] == '(') return true;
    return s.find(',') != std::string::npos && s.find_first_not_of("0123456789, \t") == std::string::npos &&
           !std::filesystem::exists(s);
}

/// parse_signature, also without the parentheses.
Signature signature_arg(const std::string& s) {
    auto p = s.find_first_not_of(" \t");
    return parse_signature(p != std::string::npos && s[p] == '(' ? s : "(" + s + ")");
}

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

std::vector<Triangulation> read_types(const std::string& file) {
    auto in = open_input(file);
    TriangulationReader r(*in);
    std::vector<Triangulation> out;
    while (auto t = next_in(r, file)) out.push_back(t->relabelled(canonical_form(*t).canon));
    if (out.empty()) throw InputError("no triangulation in " + file);
    return out;
}

int default_threads() { return std::max(1u, std::thread::hardware_concurrency()); }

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

}  // namespace

void add_certify(CLI::App& app) {
    auto* cmd = app.add_subcommand("certify", "Find a decomposition of every node type with n <= N and store the certificates in an SQLite database");
    struct Opt {
        int max_n = 0, max_valence = 0, slack = 2, explore_slack = 0, threads = 0, max_leaf_valence = 0;
        double commit_seconds = 5;
        bool minimal = false, resume = false, json = false;
        std::string db, order = "best";
    };
    auto o = std::make_shared<Opt>();
    cmd->add_option("--max-vertices,-N", o->max_n, "the class: all types with n <= N (4..16)")->required();
    cmd->add_option("--max-valence,-D", o->max_valence, "... and maximum degree <= D (children may exceed it)");
    cmd->add_option("--slack", o->slack, "fallback universe: children with <= N + slack vertices")->capture_default_str();
    cmd->add_option("--order", o->order,
                    "which tree each type keeps: best (quality bound, then splits, then largest valence), "
                    "splits (fewest splits), first (the first shrinking split found)")
        ->capture_default_str();
    cmd->add_flag("--minimal", o->minimal, "the same as --order splits");
    cmd->add_option("--explore-slack", o->explore_slack,
                    "best/splits: every split with children <= N + this is explored (0..slack)")
        ->capture_default_str();
    cmd->add_option("--max-leaf-valence", o->max_leaf_valence, "accept only curves of valence <= V as leaves (5: only valence 3 and 5 curves)");
    cmd->add_option("--db", o->db, "the database file")->required();
    cmd->add_flag("--resume", o->resume, "continue an interrupted run in the same database");
    cmd->add_option("--commit-every", o->commit_seconds,
                    "order first: save the settled types every this many seconds within a level, so that a kill loses at most that much")
        ->capture_default_str()
        ->check(CLI::Range(0.0, 3600.0));
    cmd->add_option("--threads", o->threads, "threads for the enumeration (default: all cores)");
    cmd->add_flag("--json", o->json, "the report as JSON");
    cmd->callback([o] {
        CertifyOptions c;
        c.max_n = o->max_n;
        c.max_valence = o->max_valence;
        c.slack = o->slack;
        c.explore_slack = o->explore_slack;
        c.order = o->minimal ? TreeOrder::splits : parse_tree_order(o->order);
        c.max_leaf_valence = o->max_leaf_valence;
        c.commit_seconds = o->commit_seconds;
        c.threads = o->threads > 0 ? o->threads : default_threads();
        // Every bound before any file: a refused run leaves nothing behind.
        check_certify_options(c);
        const bool fresh = !database_exists(o->db);
        if (!fresh && !o->resume) throw InputError(o->db + " exists: pass --resume to continue it, or remove it to start afresh");
        CertificateDb db(o->db, DbAccess::create);
        const bool tty = stderr_is_terminal();
        if (tty) c.progress = [](const std::string& s) { std::cerr << "\r\033[K" << s << std::flush; };
        const std::string bounds = class_bounds(c);
        CertifyReport rep;
        try {
            rep = certify_database(db, c, o->resume, "hexnode certify " + bounds);
        } catch (...) {
            // A fresh file that holds nothing yet is not left behind to
            // block the next run ("exists: pass --resume").
            if (fresh && db.count_types() == 0) std::filesystem::remove(o->db);
            throw;
        }
        if (tty) std::cerr << "\r\033[K";
        if (o->json) {
            std::cout << certify_report_json(rep, c, o->db).dump(2) << "\n";
        } else {
            std::cout << "certify " << bounds << " -> " << o->db << "\n";
            std::cout << "   n    total   leaf  prop1  shrinking  fixpoint  open   (prop1: no path, not shrinking)\n";
            for (auto& r : rep.rows)
                std::cout << std::setw(4) << r.n << std::setw(9) << r.total << std::setw(7) << r.leaf << std::setw(7) << r.prop1
                          << std::setw(11) << r.shrinking << std::setw(10) << r.fixpoint << std::setw(6) << r.open << "   ("
                          << r.prop1_no_path << ", " << r.prop1_not_shrinking << ")\n";
            if (c.order == TreeOrder::first) {
                std::cout << "exceptions (no shrinking split with decomposable children): " << rep.exceptions.size() << "\n";
            } else {
                const auto& st = rep.order_stats;
                std::cout << "order: " << describe(c.order) << "\n";
                std::cout << "nodes of the class whose stored tree is the optimum at its quality bound: " << st.exact << " of "
                          << st.exact + st.not_exact << "\n";
                auto hist = [](const char* what, const auto& m) {
                    std::cout << "  " << what << ":";
                    for (auto& [k, v] : m) std::cout << "  " << k << ": " << v;
                    std::cout << "\n";
                };
                hist("splits", st.splits);
                hist("gap (stored - optimum)", st.gap);
                hist("quality bound", st.quality);
                std::cout << "types whose stored split has a child not smaller than the type: " << rep.exceptions.size() << "\n";
            }
            for (auto& e : rep.exceptions)
                std::cout << "  " << e.signature << "  key=" << e.key
                          << (e.rule == Rule::none ? std::string("  stays open")
                                                   : "  resolved by " + resolution_name(e) + " with " + std::to_string(e.tree_size) + " splits")
                          << "\n";
            std::cout << "stored: " << db.count_types() << " types (" << rep.extra_types << " outside the class), "
                      << rep.splits_stored << " splits; open: " << rep.open << "; " << std::fixed << std::setprecision(2)
                      << rep.seconds << " s\n";
        }
        if (rep.open > 0) {
            std::cerr << "hexnode: " << rep.open << (rep.open == 1 ? " type stays" : " types stay")
                      << " open (not decomposable within the universe); see the report\n";
            throw ExitCode{kExitOpen};
        }
    });
}

namespace {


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

void add_splits(CLI::App& app) {
    auto* cmd = app.add_subcommand("splits", "Exhaustive: every split of a type, up to its automorphisms, with the children's signatures and keys");
    struct Opt {
        std::string what;
        int max_length = 0;
        bool json = false;
    };
    auto o = std::make_shared<Opt>();
    cmd->add_option("type", o->what, "a signature or a file")->required();
    cmd->add_option("--max-length", o->max_length, "longest cycle considered (default: all)");
    cmd->add_flag("--json", o->json, "JSON output");
    cmd->callback([o] {
        auto types = looks_like_signature(o->what) ? types_with_signature(signature_arg(o->what), default_threads()) : read_types(o->what);
        if (types.empty()) throw InputError("no type with signature " + o->what);
        nlohmann::json all = nlohmann::json::array();
        for (auto& t : types) {
            auto list = all_splits(t, o->max_length);
            nlohmann::json j{{"key", canonical_key(t)}, {"signature", signature_of(t).str()}, {"splits", nlohmann::json::array()}};
            for (auto& s : list)
                j["splits"].push_back({{"cycle", s.cycle}, {"k", s.k}, {"left", s.sig1}, {"right", s.sig2}, {"left_key", s.key1},
                                       {"right_key", s.key2}, {"shrinking", s.shrinking}, {"orbit", s.orbit}});
            all.push_back(j);
            if (o->json) continue;
            std::cout << j["signature"].get<std::string>() << "  key=" << j["key"].get<std::string>() << "  " << list.size()
                      << " splits up to automorphism\n";
            for (auto& s : list)
                std::cout << "  +" << s.k << "  " << s.sig1 << " " << s.sig2 << "  cycle " << join_ints(s.cycle) << "  (orbit "
                          << s.orbit << (s.shrinking ? ", shrinking" : "") << ")  " << s.key1 << " " << s.key2 << "\n";
        }
        if (o->json) std::cout << all.dump(2) << "\n";
    });
}

int check_recipe_main(const std::string& text, bool json) {
    auto r = parse_recipe(text);
    auto c = check_recipe(r, default_threads());
    const int n = r.parent.n(), n1 = r.left.n(), n2 = r.right.n();
    nlohmann::json j{{"recipe", r.str()}};
    auto say = [&](bool ok, const std::string& msg) {
        j["exists"] = ok;
        j["message"] = msg;
        if (json) std::cout << j.dump(2) << "\n";
        else std::cout << msg << "\n";
        return ok ? kExitOk : kExitNo;
    };
    if (c.k_mismatch)
        return say(false, "no such split: " + r.str() + " needs k = |T1| + |T2| - |T| - 2 = " + std::to_string(c.k) + " (sizes " +
                              std::to_string(n1) + " + " + std::to_string(n2) + " - " + std::to_string(n) + " - 2)");
    if (c.k < 3) return say(false, "no such split: the sizes give join valence " + std::to_string(c.k) + " < 3");
    r.k = c.k;
    if (c.exists) {
        j["parent_key"] = c.parent_key;
        j["cycle"] = c.cycle;
        return say(true, r.str() + ": yes, split type " + c.parent_key + " along the " + std::to_string(c.k) + "-cycle " +
                             join_ints(c.cycle) + " (vertex labels of the key)");
    }
    j["types"] = c.types;
    j["cycles_checked"] = c.cycles;
    return say(false, "no such split: " + r.str() + " (exhaustive: all " + std::to_string(c.cycles) + " simple " + std::to_string(c.k) +
                          "-cycles of the " + std::to_string(c.types) + " types with signature " + r.parent.str() + ")");
}

void add_check_recipe(CLI::App& app) {
    auto* cmd = app.add_subcommand("check-recipe", "Is there a split PARENT = LEFT +k RIGHT? Exhaustive; exit 0 yes, 1 no");
    struct Opt {
        std::string recipe;
        bool json = false;
    };
    auto o = std::make_shared<Opt>();
    cmd->add_option("recipe", o->recipe, "e.g. \"(0,3,6)=(0,4,4)+5(0,4,4)\"; +n for any join valence")->required();
    cmd->add_flag("--json", o->json, "JSON output");
    cmd->callback([o] {
        int rc = check_recipe_main(o->recipe, o->json);
        if (rc != 0) throw ExitCode{rc};
    });
}

}  // namespace hexnode::cli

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
        bool json = false, all = false;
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
    cmd->callback([o] {
        const TreeOrder order = parse_tree_order(o->order);
        if (order == TreeOrder::first) throw InputError("minimal: --order first is not an order (use splits or best)");
        auto types = looks_like_signature(o->what) ? types_with_signature(signature_arg(o->what), default_threads()) : read_types(o->what);
        if (types.empty()) throw InputError("no type with signature " + o->what);
        nlohmann::json all = nlohmann::json::array();
        bool all_found = true, any_limit = false;
        const bool tty = stderr_is_terminal();
        for (auto& t : types) {
            MinimalOptions mo;
            mo.max_vertices = o->universe > 0 ? o->universe : t.n() + o->slack;
            mo.max_splits = o->max_splits;
            mo.min_quality = o->min_quality;
            mo.time_limit = o->time_limit;
            mo.max_memory_mb = o->max_memory > 0 ? o->max_memory : machine_memory_mb() / 2;
            if (tty) mo.progress = [](const std::string& s) { std::cerr << "\r\033[K" << s << std::flush; };
            std::vector<ParetoPoint> points;
            MinimalTree m;
            if (o->all || order == TreeOrder::best) {
                points = pareto_trees(t, mo);
                if (!points.empty()) m = points.front().tree;
                else m = minimal_tree(t, mo);  // none at any threshold: the plain search says why
            } else {
                m = minimal_tree(t, mo);
            }
            if (tty) std::cerr << "\r\033[K";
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
