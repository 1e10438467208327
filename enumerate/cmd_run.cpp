// hexnode run: the whole pipeline on the embedded default bounds.
#include <chrono>
#include <filesystem>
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

void add_run(CLI::App& app) {
    auto* cmd = app.add_subcommand("run", "The main job: enumerate and certify n <= 10, verify, regenerate paper_tables/ and results/atlas/");
    struct Opt {
        int max_n = 10;
        std::string results = "results", meshes = "../shared/meshes";
        bool json = false, yes = false;
    };
    auto o = std::make_shared<Opt>();
    cmd->add_option("--max-vertices,-N", o->max_n, "the vertex bound of the run")->capture_default_str();
    cmd->add_option("--results", o->results, "the results folder")->capture_default_str();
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
        std::filesystem::create_directories(o->results);
        const std::string path = o->results + "/enumeration-n" + std::to_string(o->max_n) + ".json";
        AtomicFile out(path);
        out.stream() << file.dump(2) << "\n";
        out.commit();
        summary["stages"]["enumerate"] = {{"total", counts.total()}, {"seconds", secs}, {"file", path}};

        // Stage 2: certify, into a fresh database renamed into place at the end.
        const std::string db_path = o->results + "/certificates-n" + std::to_string(o->max_n) + ".sqlite";
        const std::string tmp = db_path + ".tmp";
        std::filesystem::remove(tmp);
        CertifyReport rep;
        {
            CertificateDb db(tmp, true);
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
            std::string cmd = "'" + verifier.string() + "' '" + db_path + "' 2>&1";
            FILE* p = popen(cmd.c_str(), "r");
            verdict.clear();
            char buf[512];
            while (p && fgets(buf, sizeof buf, p)) verdict += buf;
            vrc = p ? pclose(p) : -1;
            while (!verdict.empty() && verdict.back() == '\n') verdict.pop_back();
        }
        const bool verified = vrc == 0;
        summary["stages"]["verify"] = {{"verified", verified}, {"output", verdict}};
        // Stage 4: the paper's tables, from the committed n <= 12 database and
        // theorem run (deterministic: regenerates paper_tables/ byte for byte).
        std::string tables_msg;
        const std::string tdb = o->results + "/certificates-n12.sqlite", tprove = o->results + "/prove-n16.json";
        if (std::filesystem::exists(tdb)) {
            // Table 1 needs the whole meshes: without them its committed
            // files stay as they are (they were measured with them).
            const bool have_meshes = std::filesystem::is_directory(o->meshes);
            auto w = write_tables(tdb, std::filesystem::exists(tprove) ? tprove : "", "paper_tables",
                                  have_meshes ? std::optional<std::string>(o->meshes) : std::nullopt);
            tables_msg = std::to_string(w.files.size()) + " files -> paper_tables/ (from " + tdb + ")" +
                         (have_meshes ? "" : "; table1_scaled_jacobian kept: " + o->meshes + " is absent");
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
            auto a = build_atlas(adb, o->results + "/atlas", 9, true, meshes);
            atlas_msg = std::to_string(a["types"].get<long>()) + " types, " + std::to_string(a["meshes"].size()) + " meshes scanned" +
                        (meshes.empty() ? " (" + o->meshes + " is absent)" : "") + " -> " + o->results + "/atlas/index.html";
            summary["stages"]["atlas"] = a;
        } else {
            atlas_msg = "skipped: " + adb + " is missing (hexnode certify -N 12 --db " + adb + ")";
            summary["stages"]["atlas"] = {{"skipped", atlas_msg}};
        }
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
