// hexnode run: the whole pipeline on the embedded default bounds.
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <thread>

#include "atomic_file.h"
#include "commands.h"
#include "generator.h"

namespace hexnode::cli {

void add_run(CLI::App& app) {
    auto* cmd = app.add_subcommand("run", "The main job: enumerate, certify, verify and regenerate the tables (default n <= 10)");
    struct Opt {
        int max_n = 10;
        std::string results = "results";
        bool json = false;
    };
    auto o = std::make_shared<Opt>();
    cmd->add_option("--max-vertices,-N", o->max_n, "the vertex bound of the run")->capture_default_str();
    cmd->add_option("--results", o->results, "the results folder")->capture_default_str();
    cmd->add_flag("--json", o->json, "summary as JSON");
    cmd->callback([o] {
        nlohmann::json summary;
        summary["max_vertices"] = o->max_n;
        // Stage 1: enumerate.
        GeneratorOptions g;
        g.max_n = o->max_n;
        g.threads = std::max(1u, std::thread::hardware_concurrency());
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
        const char* later[][2] = {{"certify", "issue 4"}, {"verify", "issue 5"}, {"tables", "issue 7"}};
        for (auto& l : later) summary["stages"][l[0]] = {{"built", false}, {"issue", l[1]}};
        if (o->json) {
            std::cout << summary.dump(2) << "\n";
            return;
        }
        std::cout << "hexnode run (n <= " << o->max_n << ")\n";
        std::cout << "  enumerate  " << counts.total() << " node types (";
        for (int n = 4; n <= g.max_n; ++n) std::cout << (n > 4 ? ", " : "") << counts.by_n[n];
        std::cout << ") in " << std::fixed << std::setprecision(2) << secs << " s -> " << path << "\n";
        for (auto& l : later) std::cout << "  " << std::left << std::setw(10) << l[0] << " not built yet (" << l[1] << ")\n";
    });
}

}  // namespace hexnode::cli
