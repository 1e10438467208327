// hexnode certify / query / splits / check-recipe: decompositions and their
// certificates.
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <set>
#include <thread>

#include "canonical.h"
#include "certificate_db.h"
#include "certifier.h"
#include "commands.h"
#include "cycles.h"
#include "decomposer.h"
#include "error.h"
#include "generator.h"
#include "minimal_tree.h"
#include "reader.h"
#include "signature.h"

namespace hexnode::cli {

namespace {

std::string now_utc() {
    std::time_t t = std::time(nullptr);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
    return buf;
}

bool looks_like_signature(const std::string& s) {
    auto p = s.find_first_not_of(" \t");
    return p != std::string::npos && s[p] == '(';
}

std::vector<Triangulation> types_of_signature(const Signature& sig, int threads) { return types_with_signature(sig, threads); }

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

std::string leaf_text(const TypeRow& r, const Triangulation& t) {
    auto c = classify(t);
    if (c.kind == TypeClass::regular) return r.signature + " regular";
    return r.signature + " curve, valence " + std::to_string(c.valences.at(0));
}

/// The recipe tree below `key`, as text lines and JSON.
nlohmann::json recipe(CertificateDb& db, const std::string& key, int indent, std::vector<std::string>& lines, int guard = 0) {
    if (guard > 200) throw InputError("database: the split graph below " + key + " is deeper than 200 (a cycle?)");
    auto row = db.type(key);
    if (!row) throw InputError("database " + db.path() + ": type " + key + " is referenced but missing");
    auto t = CertificateDb::decode(*row);
    nlohmann::json j{{"key", key}, {"signature", row->signature}, {"n", row->n}, {"class", row->cls},
                     {"status", row->status}, {"tree_size", row->tree_size}, {"depth", row->depth}};
    const std::string pad(2 * indent, ' ');
    if (row->status == "leaf") {
        j["leaf"] = leaf_text(*row, t);
        return j;
    }
    auto s = db.split_of(key);
    if (!s) {
        lines.push_back(pad + row->signature + " has no certificate (status " + row->status + ")");
        return j;
    }
    auto c1 = db.type(s->child1), c2 = db.type(s->child2);
    if (!c1 || !c2) throw InputError("database " + db.path() + ": a child of " + key + " is missing");
    lines.push_back(pad + row->signature + " = " + c1->signature + " +" + std::to_string(s->k) + " " + c2->signature);
    j["split"] = {{"k", s->k}, {"cycle", s->cycle}, {"rule", row->rule}};
    for (auto [side, ck, cr] : {std::tuple{"left", s->child1, *c1}, std::tuple{"right", s->child2, *c2}}) {
        if (cr.status == "leaf") {
            lines.push_back(pad + "  " + leaf_text(cr, CertificateDb::decode(cr)));
            j["split"][side] = recipe(db, ck, indent + 1, lines, guard + 1);
        } else {
            j["split"][side] = recipe(db, ck, indent + 1, lines, guard + 1);
        }
    }
    return j;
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
        c.resume = o->resume;
        c.threads = o->threads > 0 ? o->threads : default_threads();
        const bool tty = stderr_is_terminal();
        if (tty) c.progress = [](const std::string& s) { std::cerr << "\r\033[K" << s << std::flush; };
        const std::string started = now_utc();
        auto rep = certify(db, c);
        if (tty) std::cerr << "\r\033[K";
        nlohmann::json j;
        j["db"] = o->db;
        j["max_vertices"] = o->max_n;
        j["max_valence"] = o->max_valence;
        j["slack"] = o->slack;
        j["minimal"] = o->minimal;
        j["rows"] = nlohmann::json::array();
        for (auto& r : rep.rows)
            j["rows"].push_back({{"n", r.n}, {"total", r.total}, {"leaf", r.leaf}, {"prop1", r.prop1},
                                 {"shrinking", r.shrinking}, {"fixpoint", r.fixpoint}, {"open", r.open},
                                 {"prop1_no_path", r.prop1_no_path}, {"prop1_not_shrinking", r.prop1_not_shrinking},
                                 {"seconds", r.seconds}});
        j["exceptions"] = nlohmann::json::array();
        for (auto& e : rep.exceptions)
            j["exceptions"].push_back({{"key", e.key}, {"signature", e.signature}, {"resolved_by", e.rule}, {"tree_size", e.tree_size}});
        j["extra_types"] = rep.extra_types;
        j["splits"] = rep.splits_stored;
        j["open"] = rep.open;
        j["seconds"] = rep.seconds;
        std::string bounds = "n<=" + std::to_string(o->max_n) + (o->max_valence ? " valence<=" + std::to_string(o->max_valence) : "") +
                             " slack=" + std::to_string(o->slack) + (o->minimal ? " minimal" : "") +
                             (o->max_leaf_valence ? " leaves<=" + std::to_string(o->max_leaf_valence) : "");
        db.begin();
        db.add_run("hexnode certify " + bounds, bounds, started, rep.seconds, j.dump());
        db.set_meta("class", bounds);
        db.commit();
        if (o->json) {
            std::cout << j.dump(2) << "\n";
        } else {
            std::cout << "certify " << bounds << " -> " << o->db << "\n";
            std::cout << "   n    total   leaf  prop1  shrinking  fixpoint  open   (prop1: no path, not shrinking)\n";
            for (auto& r : rep.rows)
                std::cout << std::setw(4) << r.n << std::setw(9) << r.total << std::setw(7) << r.leaf << std::setw(7) << r.prop1
                          << std::setw(11) << r.shrinking << std::setw(10) << r.fixpoint << std::setw(6) << r.open << "   ("
                          << r.prop1_no_path << ", " << r.prop1_not_shrinking << ")\n";
            std::cout << "exceptions (no shrinking split with decomposable children): " << rep.exceptions.size() << "\n";
            for (auto& e : rep.exceptions)
                std::cout << "  " << e.signature << "  key=" << e.key << "  resolved by " << e.rule
                          << (e.rule == "open" ? "" : " with " + std::to_string(e.tree_size) + " splits") << "\n";
            std::cout << "stored: " << db.count_types() << " types (" << rep.extra_types << " outside the class), "
                      << rep.splits_stored << " splits; open: " << rep.open << "; " << std::fixed << std::setprecision(2)
                      << rep.seconds << " s\n";
        }
        if (rep.open > 0) throw InputError(std::to_string(rep.open) + " types stay open (not decomposable within the universe); see the report");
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
            std::vector<std::string> lines;
            auto j = recipe(db, r.key, 0, lines);
            all.push_back(j);
            if (o->json) continue;
            std::cout << r.signature << "  key=" << r.key << "  n=" << r.n << "  aut=" << r.aut << "  class=" << r.cls;
            if (r.status == "leaf") {
                std::cout << "  (a leaf: " << leaf_text(r, CertificateDb::decode(r)) << ")\n";
                continue;
            }
            std::cout << "  splits=" << r.tree_size << "  depth=" << r.depth << "  rule=" << r.rule << "\n";
            for (auto& l : lines) std::cout << "  " << l << "\n";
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
        auto types = looks_like_signature(o->what) ? types_of_signature(parse_signature(o->what), default_threads()) : read_types(o->what);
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
        return ok ? 0 : 1;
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
        if (rc != 0) throw ExitCode(rc);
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
        auto types = looks_like_signature(o->what) ? types_of_signature(parse_signature(o->what), default_threads()) : read_types(o->what);
        if (types.empty()) throw InputError("no type with signature " + o->what);
        nlohmann::json all = nlohmann::json::array();
        bool all_found = true;
        for (auto& t : types) {
            auto m = minimal_tree(t, t.n() + o->slack, o->max_splits);
            nlohmann::json j{{"key", canonical_key(t)}, {"signature", signature_of(t).str()}, {"found", m.found},
                             {"splits", m.cost}, {"universe_max_vertices", t.n() + o->slack},
                             {"types_explored", m.types_explored}, {"splits_examined", m.splits_examined}};
            std::vector<std::string> lines;
            std::function<void(int, int)> walk = [&](int i, int depth) {
                const auto& x = m.nodes[i];
                if (x.left < 0) return;
                const std::string pad(2 * depth, ' ');
                lines.push_back(pad + x.signature + " = " + m.nodes[x.left].signature + " +" + std::to_string(x.k) + " " +
                                m.nodes[x.right].signature);
                walk(x.left, depth + 1);
                walk(x.right, depth + 1);
            };
            if (m.found) walk(0, 0);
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
        if (!all_found) throw ExitCode(1);
    });
}

}  // namespace hexnode::cli
