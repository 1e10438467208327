// hexnode run: the whole pipeline on the embedded default bounds, written
// into an output folder in the repository's layout and compared with the
// committed results.
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <iomanip>
#include <cstdio>
#include <iostream>
#include <thread>

#include "atomic_file.h"
#include "certification.h"
#include "commands.h"
#include "error.h"
#include "generator.h"

namespace hexnode::cli {
namespace {

namespace fs = std::filesystem;

bool same_bytes(const fs::path& a, const fs::path& b) {
    std::ifstream x(a, std::ios::binary), y(b, std::ios::binary);
    if (!x || !y) return false;
    std::istreambuf_iterator<char> xe, ye;
    return std::equal(std::istreambuf_iterator<char>(x), xe, std::istreambuf_iterator<char>(y), ye);
}

/// The tables of a certificate database that hold its content: every one but
/// `runs`, which records when and how long each run took.
constexpr const char* kContentTables[] = {"meta", "types", "splits", "annotations", "complete"};

/// "" when the two databases hold the same rows in every content table;
/// else the first table that differs and how. Opens both read-only.
std::string compare_databases(const std::string& a, const std::string& b) {
    sqlite3* db = nullptr;
    const std::string uri = "file:" + a + "?mode=ro";
    if (sqlite3_open_v2(uri.c_str(), &db, SQLITE_OPEN_READONLY | SQLITE_OPEN_URI, nullptr) != SQLITE_OK) {
        std::string m = sqlite3_errmsg(db);
        sqlite3_close(db);
        return "cannot open " + a + ": " + m;
    }
    auto scalar = [&](const std::string& sql, std::string& err) -> long {
        sqlite3_stmt* st = nullptr;
        long v = -1;
        if (sqlite3_prepare_v2(db, sql.c_str(), -1, &st, nullptr) != SQLITE_OK) err = sqlite3_errmsg(db);
        else if (sqlite3_step(st) == SQLITE_ROW) v = sqlite3_column_int64(st, 0);
        else err = sqlite3_errmsg(db);
        sqlite3_finalize(st);
        return v;
    };
    std::string err, what;
    sqlite3_stmt* st = nullptr;
    sqlite3_prepare_v2(db, "ATTACH DATABASE ?1 AS other", -1, &st, nullptr);
    const std::string other = "file:" + b + "?mode=ro";
    sqlite3_bind_text(st, 1, other.c_str(), -1, SQLITE_TRANSIENT);
    if (sqlite3_step(st) != SQLITE_DONE) what = "cannot open " + b + ": " + sqlite3_errmsg(db);
    sqlite3_finalize(st);
    for (const char* t : kContentTables) {
        if (!what.empty()) break;
        const std::string T = t;
        long only_a = scalar("SELECT count(*) FROM (SELECT * FROM main." + T + " EXCEPT SELECT * FROM other." + T + ")", err);
        long only_b = err.empty() ? scalar("SELECT count(*) FROM (SELECT * FROM other." + T + " EXCEPT SELECT * FROM main." + T + ")", err) : 0;
        if (!err.empty()) what = "table " + T + ": " + err;
        else if (only_a || only_b)
            what = "table " + T + ": " + std::to_string(only_a) + " rows only in the new database, " + std::to_string(only_b) +
                   " only in the committed one";
    }
    sqlite3_close(db);
    return what;
}

/// Every regular file under `dir`, relative to it, sorted.
std::vector<std::string> files_under(const fs::path& dir) {
    std::vector<std::string> v;
    if (fs::is_directory(dir))
        for (auto& e : fs::recursive_directory_iterator(dir))
            if (e.is_regular_file()) v.push_back(fs::relative(e.path(), dir).generic_string());
    std::sort(v.begin(), v.end());
    return v;
}

/// Runs argv[0] with the arguments argv[1..] (no shell: a quote or $(...)
/// in a path is a path), its standard output and error captured in `out`.
/// Returns its exit code, or -1 when it could not be run or was killed.
int run_program(const std::vector<std::string>& argv, std::string& out) {
    out.clear();
    int pipe_fd[2];
    if (pipe(pipe_fd) != 0) return -1;
    const pid_t child = fork();
    if (child < 0) {
        close(pipe_fd[0]);
        close(pipe_fd[1]);
        return -1;
    }
    if (child == 0) {
        dup2(pipe_fd[1], 1);
        dup2(pipe_fd[1], 2);
        close(pipe_fd[0]);
        close(pipe_fd[1]);
        std::vector<char*> args;
        for (auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
        args.push_back(nullptr);
        execv(args[0], args.data());
        _exit(127);
    }
    close(pipe_fd[1]);
    char buf[4096];
    for (ssize_t got; (got = read(pipe_fd[0], buf, sizeof buf)) != 0;)
        if (got > 0) out.append(buf, static_cast<size_t>(got));
        else if (errno != EINTR) break;
    close(pipe_fd[0]);
    int status = 0;
    while (waitpid(child, &status, 0) < 0)
        if (errno != EINTR) return -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

void add_run(CLI::App& app) {
    auto* cmd = app.add_subcommand("run", "The main job: enumerate and certify n <= 10, verify, regenerate the tables and the atlas "
                                          "into --out, and compare them with the committed ones");
    struct Opt {
        int max_n = 10;
        std::string results = "results", meshes = "../shared/meshes", out = "out", compare = ".";
        bool json = false, yes = false, no_compare = false;
    };
    auto o = std::make_shared<Opt>();
    cmd->add_option("--max-vertices,-N", o->max_n, "the vertex bound of the run")->capture_default_str();
    cmd->add_option("--out", o->out,
                    "output folder, in the repository's layout: OUT/results/{enumeration-nN.json, certificates-nN.sqlite, atlas/}, "
                    "OUT/paper_tables/ (--out . regenerates the committed files in place)")
        ->capture_default_str();
    cmd->add_option("--results", o->results, "where the inputs are read: certificates-n12.sqlite and prove-n18.json")->capture_default_str();
    cmd->add_option("--compare", o->compare, "the tree whose results/ and paper_tables/ the output is compared with")->capture_default_str();
    cmd->add_flag("--no-compare", o->no_compare, "do not compare");
    cmd->add_option("--meshes", o->meshes, "hex meshes whose node types join the atlas and whose quality Table 1 measures (skipped when absent)")->capture_default_str();
    cmd->add_flag("--json", o->json, "summary as JSON");
    cmd->add_flag("--yes", o->yes, "run even when the estimate is more than a day of work");
    cmd->callback([o] {
        // The bounds of every stage before any work: certify takes n <= 16.
        if (o->max_n < 4 || o->max_n > 16)
            throw InputError("run --max-vertices " + std::to_string(o->max_n) +
                             " outside 4..16 (the run certifies every type; for larger n use enumerate or prove)");
        nlohmann::json summary;
        summary["max_vertices"] = o->max_n;
        // Stage 1: enumerate.
        GeneratorOptions g;
        g.max_n = o->max_n;
        g.threads = std::max(1u, std::thread::hardware_concurrency());
        check_enumeration_size(g, o->yes, "run");
        auto t0 = std::chrono::steady_clock::now();
        auto counts = generate(g);
        double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        nlohmann::json rows = nlohmann::json::array();
        for (int n = 4; n <= g.max_n; ++n) {
            nlohmann::json by = nlohmann::json::object();
            for (size_t d = 0; d < counts.by_n_degree[n].size(); ++d)
                if (counts.by_n_degree[n][d]) by[std::to_string(d)] = counts.by_n_degree[n][d];
            rows.push_back({{"n", n}, {"count", counts.by_n[n]}, {"by_max_valence", by}});
        }
        nlohmann::json file;
        file["what"] = "sphere triangulations with minimum degree 3 (node types), up to reflection";
        file["command"] = "hexnode run --max-vertices " + std::to_string(o->max_n);
        file["tool"] = std::string("hexnode ") + HEXNODE_VERSION;
        file["rows"] = rows;
        file["total"] = counts.total();
        const std::string out_results = o->out + "/results", out_tables = o->out + "/paper_tables";
        std::filesystem::create_directories(out_results);
        const std::string path = out_results + "/enumeration-n" + std::to_string(o->max_n) + ".json";
        AtomicFile out(path);
        out.stream() << file.dump(2) << "\n";
        out.commit();
        summary["stages"]["enumerate"] = {{"total", counts.total()}, {"seconds", secs}, {"file", path}};

        // Stage 2: certify, into a fresh database renamed into place at the end.
        const std::string db_path = out_results + "/certificates-n" + std::to_string(o->max_n) + ".sqlite";
        const std::string tmp = db_path + ".tmp";
        std::filesystem::remove(tmp);
        CertifyReport rep;
        {
            CertificateDb db(tmp, DbAccess::create);
            CertifyOptions c;
            c.max_n = o->max_n;
            c.threads = g.threads;
            rep = certify_database(db, c, false, "hexnode run --max-vertices " + std::to_string(o->max_n));
        }
        std::filesystem::rename(tmp, db_path);
        long certified = 0, leaves = 0;
        for (auto& r : rep.rows) certified += r.total - r.open - r.leaf, leaves += r.leaf;
        summary["stages"]["certify"] = {{"certified", certified}, {"leaves", leaves}, {"open", rep.open},
                                        {"exceptions", rep.exceptions.size()}, {"extra_types", rep.extra_types},
                                        {"seconds", rep.seconds}, {"file", db_path}};
        // Stage 3: verify with the independent checker, the program next to
        // this one.
        const auto verifier = std::filesystem::read_symlink("/proc/self/exe").parent_path() / "hexnode-verify";
        std::string verdict = "hexnode-verify not found next to hexnode";
        int vrc = -1;
        if (std::filesystem::exists(verifier)) {
            vrc = run_program({verifier.string(), db_path}, verdict);
            while (!verdict.empty() && verdict.back() == '\n') verdict.pop_back();
        }
        const bool verified = vrc == 0;
        summary["stages"]["verify"] = {{"verified", verified}, {"output", verdict}};
        // Stage 4: the paper's tables, from the committed n <= 12 database and
        // theorem run (deterministic: regenerates paper_tables/ byte for byte).
        std::string tables_msg;
        const std::string tdb = o->results + "/certificates-n12.sqlite", tprove = o->results + "/prove-n18.json";
        if (std::filesystem::exists(tdb)) {
            // Table 1 needs the whole meshes: without them its committed
            // files stay as they are (they were measured with them).
            const bool have_meshes = std::filesystem::is_directory(o->meshes);
            auto w = write_tables(tdb, std::filesystem::exists(tprove) ? tprove : "", out_tables,
                                  have_meshes ? std::optional<std::string>(o->meshes) : std::nullopt);
            tables_msg = std::to_string(w.files.size()) + " files -> " + out_tables + "/ (from " + tdb + ")" +
                         (have_meshes ? "" : "; table1_scaled_jacobian not measured: " + o->meshes + " is absent");
            summary["stages"]["tables"] = {{"files", w.files.size()}, {"from", tdb}, {"table1_scaled_jacobian", w.table1}};
        } else {
            tables_msg = "skipped: " + tdb + " is missing (hexnode certify -N 12 --db " + tdb + ")";
            summary["stages"]["tables"] = {{"skipped", tables_msg}};
        }
        // Stage 5: the atlas (types n <= 9, the paper's, the shared meshes'
        // when that folder is present), with the best trees of the committed
        // n <= 12 database (the same trees query prints).
        std::string atlas_msg;
        const std::string adb = tdb;
        if (std::filesystem::exists(adb)) {
            std::vector<std::string> meshes;
            if (std::filesystem::is_directory(o->meshes)) meshes.push_back(o->meshes);
            auto a = build_atlas(adb, out_results + "/atlas", 9, true, meshes);
            atlas_msg = std::to_string(a["types"].get<long>()) + " types, " + std::to_string(a["meshes"].size()) + " meshes scanned" +
                        (meshes.empty() ? " (" + o->meshes + " is absent)" : "") + " -> " + out_results + "/atlas/index.html";
            summary["stages"]["atlas"] = a;
        } else {
            atlas_msg = "skipped: " + adb + " is missing (hexnode certify -N 12 --db " + adb + ")";
            summary["stages"]["atlas"] = {{"skipped", atlas_msg}};
        }
        // Stage 6: the output against the committed results: the enumeration,
        // tables and atlas byte for byte, the database by content (its
        // `runs` table records when and how long, so it cannot match).
        std::string compare_msg;
        const fs::path out_root = fs::weakly_canonical(o->out), ref = fs::weakly_canonical(o->compare);
        if (o->no_compare) {
            compare_msg = "skipped (--no-compare)";
        } else if (out_root == ref) {
            compare_msg = "skipped: the committed files were regenerated in place";
        } else {
            std::vector<std::string> same, differ, absent;
            auto check = [&](const std::string& rel, bool database) {
                const fs::path a = out_root / rel, b = ref / rel;
                if (!fs::exists(b)) differ.push_back(rel + " (not committed)");
                else if (!fs::exists(a)) absent.push_back(rel);
                else if (database) {
                    const std::string d = compare_databases(a.string(), b.string());
                    (d.empty() ? same : differ).push_back(d.empty() ? rel : rel + " (" + d + ")");
                } else {
                    (same_bytes(a, b) ? same : differ).push_back(rel);
                }
            };
            check(fs::relative(path, o->out).generic_string(), false);
            check(fs::relative(db_path, o->out).generic_string(), true);
            for (const char* dir : {"paper_tables", "results/atlas"}) {
                auto mine = files_under(out_root / dir), theirs = files_under(ref / dir);
                std::vector<std::string> all;
                std::set_union(mine.begin(), mine.end(), theirs.begin(), theirs.end(), std::back_inserter(all));
                for (auto& f : all) {
                    // paper_tables/README.md is written by hand, not by the tables.
                    if (std::string(dir) == "paper_tables" && f.rfind("table", 0) != 0) continue;
                    check(std::string(dir) + "/" + f, false);
                }
            }
            summary["stages"]["compare"] = {{"with", ref.string()}, {"identical", same.size()}, {"differ", differ}, {"not_regenerated", absent}};
            compare_msg = std::to_string(same.size()) + " files identical to the committed ones in " + ref.string() +
                          " (the database by content: its runs table records times)";
            if (!differ.empty()) {
                compare_msg += "; " + std::to_string(differ.size()) + " differ:";
                for (size_t i = 0; i < differ.size() && i < 5; ++i) compare_msg += " " + differ[i];
                if (differ.size() > 5) compare_msg += " ...";
                if (!std::filesystem::is_directory(o->meshes)) compare_msg += " (" + o->meshes + " is absent: the atlas lacks its mesh pages)";
            }
            if (!absent.empty())
                compare_msg += "; " + std::to_string(absent.size()) + " not regenerated" +
                               (std::filesystem::is_directory(o->meshes) ? "" : " (Table 1 needs " + o->meshes + ")");
        }
        if (!summary["stages"].contains("compare")) summary["stages"]["compare"] = {{"skipped", compare_msg}};
        if (o->json) {
            std::cout << summary.dump(2) << "\n";
            if (!verified) throw ExitCode{kExitNo};
            if (rep.open) throw ExitCode{kExitOpen};
            return;
        }
        std::cout << "hexnode run (n <= " << o->max_n << ")\n";
        std::cout << "  enumerate  " << counts.total() << " node types (";
        for (int n = 4; n <= g.max_n; ++n) std::cout << (n > 4 ? ", " : "") << counts.by_n[n];
        std::cout << ") in " << std::fixed << std::setprecision(2) << secs << " s -> " << path << "\n";
        std::cout << "  certify    " << certified << " certified, " << leaves << " leaves, " << rep.open << " open; "
                  << rep.exceptions.size() << " with a stored split whose child is not smaller; " << rep.seconds << " s -> " << db_path << "\n";
        std::cout << "  verify     " << verdict << "\n";
        std::cout << "  tables     " << tables_msg << "\n";
        std::cout << "  atlas      " << atlas_msg << "\n";
        std::cout << "  compare    " << compare_msg << "\n";
        if (!verified) {
            std::cout << "run: the certificate database did not verify\n";
            throw ExitCode{kExitNo};
        }
        if (rep.open) {
            std::cout << "run: " << rep.open << " types are not decomposable within the universe\n";
            throw ExitCode{kExitOpen};
        }
    });
}

}  // namespace hexnode::cli
