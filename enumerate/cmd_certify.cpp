// hexnode certify: decompositions of every type with n <= N, stored as
// certificates in an SQLite database.
#include <filesystem>
#include <iomanip>
#include <iostream>

#include "certificate_db.h"
#include "certification.h"
#include "commands.h"
#include "error.h"
#include "generator.h"
#include "tree_order.h"

namespace hexnode::cli {

void add_certify(CLI::App& app) {
    auto* cmd = app.add_subcommand("certify", "Find a decomposition of every node type with n <= N and store the certificates in an SQLite database");
    struct Opt {
        int max_n = 0, max_valence = 0, slack = 2, explore_slack = 0, threads = 0, max_leaf_valence = 0;
        double commit_seconds = 5;
        bool minimal = false, resume = false, json = false, quiet = false;
        std::string db, order = "best";
    };
    auto o = std::make_shared<Opt>();
    cmd->add_option("--max-vertices,-N", o->max_n, "the class: all types with n <= N")->required()->check(in_range(kCertifyMaxN));
    cmd->add_option("--max-valence,-D", o->max_valence, "... and maximum degree <= D (children may exceed it)")->check(in_range_or_zero(kCertifyMaxValence));
    cmd->add_option("--slack", o->slack, "fallback universe: children with <= N + slack vertices")->capture_default_str()->check(in_range(kCertifySlack));
    cmd->add_option("--order", o->order,
                    "which tree each type keeps: best (quality bound, then splits, then largest valence), "
                    "splits (fewest splits), first (the first shrinking split found)")
        ->capture_default_str();
    cmd->add_flag("--minimal", o->minimal, "the same as --order splits");
    cmd->add_option("--explore-slack", o->explore_slack,
                    "best/splits: every split with children <= N + this is explored (0..slack)")
        ->capture_default_str();
    cmd->add_option("--max-leaf-valence", o->max_leaf_valence, "accept only curves of valence <= V as leaves (5: only valence 3 and 5 curves)")->check(in_range_or_zero(kCertifyMaxLeafValence));
    cmd->add_option("--db", o->db, "the database file")->required();
    cmd->add_flag("--resume", o->resume, "continue an interrupted run in the same database");
    cmd->add_option("--commit-every", o->commit_seconds,
                    "order first: save the settled types every this many seconds within a level, so that a kill loses at most that much")
        ->capture_default_str()
        ->check(CLI::Range(0.0, 3600.0));
    cmd->add_option("--threads", o->threads, "threads for the enumeration (default: all cores)")->check(in_range(kThreads));
    cmd->add_flag("--json", o->json, "the report as JSON");
    cmd->add_flag("--quiet", o->quiet, "no progress lines on stderr (elsewhere than on a terminal: one every 10 s)");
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
        Progress progress(o->quiet);
        c.progress = progress.callback();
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
        progress.done();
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

}  // namespace hexnode::cli
