// hexnode certify / query / splits / check-recipe: decompositions and their
// certificates.
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <thread>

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

namespace hexnode::cli {

namespace {

bool looks_like_signature(const std::string& s) {
    auto p = s.find_first_not_of(" \t");
    return p != std::string::npos && s[p] == '(';
}

std::vector<Triangulation> read_types(const std::string& file) {
    auto in = open_input(file);
    TriangulationReader r(*in);
    std::vector<Triangulation> out;
    while (auto t = r.next()) out.push_back(t->relabelled(canonical_form(*t).canon));
    if (out.empty()) throw InputError("no triangulation in " + file);
    return out;
}

int default_threads() { return std::max(1u, std::thread::hardware_concurrency()); }

std::string default_db() {
    for (const char* p : {"results/certificates-n12.sqlite", "results/certificates-n10.sqlite"})
        if (std::filesystem::exists(p)) return p;
    return "results/certificates-n12.sqlite";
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
        int max_n = 0, max_valence = 0, slack = 2, threads = 0, max_leaf_valence = 0;
        bool minimal = false, resume = false, json = false;
        std::string db;
    };
    auto o = std::make_shared<Opt>();
    cmd->add_option("--max-vertices,-N", o->max_n, "the class: all types with n <= N (4..16)")->required();
    cmd->add_option("--max-valence,-D", o->max_valence, "... and maximum degree <= D (children may exceed it)");
    cmd->add_option("--slack", o->slack, "fallback universe: children with <= N + slack vertices")->capture_default_str();
    cmd->add_flag("--minimal", o->minimal, "explore every split of every type: exact minimal split counts (slow)");
    cmd->add_option("--max-leaf-valence", o->max_leaf_valence, "accept only curves of valence <= V as leaves (5: only valence 3 and 5 curves)");
    cmd->add_option("--db", o->db, "the database file")->required();
    cmd->add_flag("--resume", o->resume, "continue an interrupted run in the same database");
    cmd->add_option("--threads", o->threads, "threads for the enumeration (default: all cores)");
    cmd->add_flag("--json", o->json, "the report as JSON");
    cmd->callback([o] {
        if (std::filesystem::exists(o->db) && !o->resume)
            throw InputError(o->db + " exists: pass --resume to continue it, or remove it to start afresh");
        CertificateDb db(o->db, true);
        CertifyOptions c;
        c.max_n = o->max_n;
        c.max_valence = o->max_valence;
        c.slack = o->slack;
        c.minimal = o->minimal;
        c.max_leaf_valence = o->max_leaf_valence;
        c.threads = o->threads > 0 ? o->threads : default_threads();
        const bool tty = stderr_is_terminal();
        if (tty) c.progress = [](const std::string& s) { std::cerr << "\r\033[K" << s << std::flush; };
        const std::string bounds = class_bounds(c);
        auto rep = certify_database(db, c, o->resume, "hexnode certify " + bounds);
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
            std::cout << "exceptions (no shrinking split with decomposable children): " << rep.exceptions.size() << "\n";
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

void add_query(CLI::App& app) {
    auto* cmd = app.add_subcommand("query", "The decomposition recipe of a signature or of the triangulations in a file");
    struct Opt {
        std::string what, db;
        bool json = false;
    };
    auto o = std::make_shared<Opt>();
    cmd->add_option("type", o->what, "a signature such as \"(0,0,12)\", or a file (graph6, planar code, face list)")->required();
    cmd->add_option("--db", o->db, "the certificate database (default: results/certificates-n12.sqlite)");
    cmd->add_flag("--json", o->json, "JSON output");
    cmd->callback([o] {
        const std::string path = o->db.empty() ? default_db() : o->db;
        if (!std::filesystem::exists(path)) throw InputError("database " + path + " does not exist (run hexnode certify or hexnode run)");
        CertificateDb db(path, false);
        std::vector<TypeRow> rows;
        if (looks_like_signature(o->what)) {
            auto sig = parse_signature(o->what);
            rows = db.types_with_signature(sig.str());
            if (rows.empty()) throw InputError("no type with signature " + sig.str() + " in " + path);
        } else {
            for (auto& t : read_types(o->what)) {
                auto key = canonical_key(t);
                auto r = db.type(key);
                if (!r) throw InputError("type " + key + " (" + signature_of(t).str() + ") is not in " + path);
                rows.push_back(*r);
            }
        }
        nlohmann::json all = nlohmann::json::array();
        for (auto& r : rows) {
            const RecipeTree tree = database_tree(db, r.key);
            all.push_back(tree.found() ? tree_json(tree, 0) : uncertified_json(r));
            if (o->json) continue;
            std::cout << r.signature << "  key=" << r.key << "  n=" << r.n << "  aut=" << r.aut << "  class=" << name(r.cls);
            if (r.status == TypeStatus::leaf) {
                std::cout << "  (a leaf: " << leaf_line(tree.nodes.at(0)) << ")\n";
                continue;
            }
            std::cout << "  splits=" << r.tree_size << "  depth=" << r.depth << "  rule=" << name(r.rule) << "\n";
            if (!tree.found()) std::cout << "  " << r.signature << " has no certificate (status " << name(r.status) << ")\n";
            for (auto& l : tree.lines()) std::cout << "  " << l << "\n";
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
        auto types = looks_like_signature(o->what) ? types_with_signature(parse_signature(o->what), default_threads()) : read_types(o->what);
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

void add_minimal(CLI::App& app) {
    auto* cmd = app.add_subcommand("minimal", "The decomposition with the fewest splits of a type (exact within a universe; no database)");
    struct Opt {
        std::string what;
        int slack = 2, max_splits = 12;
        bool json = false;
    };
    auto o = std::make_shared<Opt>();
    cmd->add_option("type", o->what, "a signature or a file")->required();
    cmd->add_option("--slack", o->slack, "universe: types with at most n + slack vertices")->capture_default_str();
    cmd->add_option("--max-splits", o->max_splits, "give up beyond this many splits")->capture_default_str();
    cmd->add_flag("--json", o->json, "JSON output");
    cmd->callback([o] {
        auto types = looks_like_signature(o->what) ? types_with_signature(parse_signature(o->what), default_threads()) : read_types(o->what);
        if (types.empty()) throw InputError("no type with signature " + o->what);
        nlohmann::json all = nlohmann::json::array();
        bool all_found = true;
        for (auto& t : types) {
            auto m = minimal_tree(t, t.n() + o->slack, o->max_splits);
            nlohmann::json j{{"key", canonical_key(t)}, {"signature", signature_of(t).str()}, {"found", m.found},
                             {"splits", m.cost}, {"universe_max_vertices", t.n() + o->slack},
                             {"types_explored", m.types_explored}, {"splits_examined", m.splits_examined}};
            const auto lines = m.recipe_lines();
            j["recipe"] = lines;
            all.push_back(j);
            all_found = all_found && m.found;
            if (o->json) continue;
            std::cout << j["signature"].get<std::string>() << "  key=" << j["key"].get<std::string>() << "  ";
            if (!m.found) {
                std::cout << "no decomposition with <= " << o->max_splits << " splits within n <= " << t.n() + o->slack << "\n";
                continue;
            }
            std::cout << "fewest splits: " << m.cost << "  (universe n <= " << t.n() + o->slack << ", " << m.types_explored
                      << " types explored)\n";
            for (auto& l : lines) std::cout << "  " << l << "\n";
        }
        if (o->json) std::cout << all.dump(2) << "\n";
        if (!all_found) throw ExitCode{kExitOpen};
    });
}

}  // namespace hexnode::cli
