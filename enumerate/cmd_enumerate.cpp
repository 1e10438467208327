// hexnode enumerate: every node type up to a vertex (and valence) bound.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <thread>

#include "atomic_file.h"
#include "commands.h"
#include "error.h"
#include "generator.h"
#include "graph6.h"
#include "planar_code.h"
#include "reader.h"

namespace hexnode::cli {

namespace {


nlohmann::json counts_json(const GeneratorCounts& c, const GeneratorOptions& o) {
    nlohmann::json rows = nlohmann::json::array();
    for (int n = o.min_n; n <= o.max_n; ++n) {
        nlohmann::json by = nlohmann::json::object();
        for (size_t d = 0; d < c.by_n_degree[n].size(); ++d)
            if (c.by_n_degree[n][d]) by[std::to_string(d)] = c.by_n_degree[n][d];
        rows.push_back({{"n", n}, {"count", c.by_n[n]}, {"by_max_valence", by}});
    }
    return rows;
}

}  // namespace

void check_enumeration_size(const GeneratorOptions& g, bool yes, const std::string& command) {
    // Types beyond euler_max_n(D) do not exist, and the search stops there.
    const int top = std::min(g.max_n, euler_max_n(g.max_degree));
    if (top < 15) return;  // at most 2.4 million types: seconds
    // The count: A000109 where known, then the last ratio (an upper bound
    // under a valence bound).
    double count = 0, last = static_cast<double>(a000109(20)), ratio = last / static_cast<double>(a000109(19));
    for (int n = g.min_n; n <= top; ++n) {
        double c = static_cast<double>(a000109(n));
        if (c == 0) c = last * std::pow(ratio, n - 20);
        count += c;
    }
    count /= g.parts;
    // The rate: n = 13 on one thread, now.
    GeneratorOptions cal;
    cal.min_n = cal.max_n = 13;
    cal.threads = 1;
    const auto t0 = std::chrono::steady_clock::now();
    const double cal_count = static_cast<double>(generate(cal).total());
    const double per_type = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / cal_count;
    const double secs = count * per_type / std::max(1, g.threads);
    if (secs < 60) return;
    auto human = [](double s) {
        char b[64];
        if (s < 3600) std::snprintf(b, sizeof b, "%.0f minutes", s / 60);
        else if (s < 86400 * 2) std::snprintf(b, sizeof b, "%.1f hours", s / 3600);
        else if (s < 86400 * 365 * 2) std::snprintf(b, sizeof b, "%.0f days", s / 86400);
        else std::snprintf(b, sizeof b, "%.1e years", s / (86400 * 365.25));
        return std::string(b);
    };
    char what[256];
    // Under a valence bound the count is only an upper bound (D = 6 keeps
    // about 1 type in 40,000 at n = 16), so such a run is not refused.
    const bool bounded = g.max_degree != 0;
    std::snprintf(what, sizeof what, "%s %.3g types%s, %s %s on %d thread%s (%.2f us per type, measured at n = 13)",
                  bounded ? "at most" : "about", count, g.max_n > 20 ? " (A000109 extrapolated beyond n = 20)" : "",
                  bounded ? "at most" : "about", human(secs).c_str(), g.threads, g.threads == 1 ? "" : "s", per_type * 1e6);
    if (secs > 86400 && !yes && !bounded)
        throw InputError(command + " -N " + std::to_string(g.max_n) + ": " + what +
                         ". That is more than a day: pass --yes to run it anyway, or split it with --part i/m");
    std::cerr << command << ": " << what << "\n";
}

void add_enumerate(CLI::App& app) {
    auto* cmd = app.add_subcommand("enumerate",
                                   "Generate every sphere triangulation with minimum degree 3 (every node type), "
                                   "one per isomorphism class, M <= n <= N");
    struct Opt {
        int max_n = 0, min_n = 4, max_valence = 0, threads = 0;
        bool oriented = false, json = false, yes = false, quiet = false;
        std::string part = "1/1", format = "planar_code", out = "-";
    };
    auto o = std::make_shared<Opt>();
    cmd->add_option("--max-vertices,-N", o->max_n, "N, the largest vertex count")->required()->check(in_range(kGeneratorN));
    cmd->add_option("--min-vertices,-M", o->min_n, "M, the smallest vertex count reported")->capture_default_str();
    cmd->add_option("--max-valence,-D", o->max_valence, "report only types whose maximum degree (edge valence) is <= D")->check(in_range_or_zero(kGeneratorMaxDegree));
    cmd->add_flag("--oriented", o->oriented, "keep mirror images apart (plantri -o)");
    cmd->add_option("--part", o->part, "generate part i of m disjoint parts (i/m, 1 <= i <= m)")->capture_default_str();
    cmd->add_option("--format", o->format, "planar_code, ascii, graph6 or count")->capture_default_str();
    cmd->add_option("-o,--output", o->out, "output file (written atomically), - for standard output")->capture_default_str();
    cmd->add_option("--threads", o->threads, "worker threads (default: all cores); the output order does not depend on it")->check(in_range(kThreads));
    cmd->add_flag("--json", o->json, "counts as JSON (on standard output with --format count, else on standard error)");
    cmd->add_flag("--quiet", o->quiet, "no progress lines on stderr (elsewhere than on a terminal: one every 10 s)");
    cmd->add_flag("--yes", o->yes, "run even when the estimate is more than a day of work");
    cmd->callback([o] {
        GeneratorOptions g;
        g.max_n = o->max_n;
        g.min_n = o->min_n;
        g.max_degree = o->max_valence;
        g.oriented = o->oriented;
        std::tie(g.part, g.parts) = parse_part(o->part);
        g.threads = o->threads > 0 ? o->threads : std::max(1u, std::thread::hardware_concurrency());
        const Format f = parse_format(o->format);
        if (f == Format::automatic || f == Format::faces)
            throw InputError("--format " + o->format + ": enumerate writes planar_code, ascii, graph6 or count");
        if (f == Format::ascii && g.max_n > 26) throw InputError("--format ascii holds at most 26 vertices");
        check_options(g);
        check_enumeration_size(g, o->yes, "enumerate");

        const bool to_stdout = o->out == "-";
        AtomicFile file(o->out, true);
        std::ostream& out = file.stream();
        if (f == Format::planar_code) out << planar_code_header();
        std::function<void(const GeneratedMap&, std::string&)> ser;
        if (f == Format::planar_code) ser = [](const GeneratedMap& m, std::string& b) { m.append_planar_code(b); };
        if (f == Format::ascii)
            ser = [](const GeneratedMap& m, std::string& b) { b += to_planar_ascii(m.to_triangulation()) + "\n"; };
        if (f == Format::graph6)
            ser = [](const GeneratedMap& m, std::string& b) {
                std::vector<std::vector<int>> adj(m.n);
                for (int v = 0; v < m.n; ++v) adj[v].assign(m.adj[v], m.adj[v] + m.deg[v]);
                b += graph6_of_adjacency(adj);
                b += '\n';
            };
        const auto t0 = std::chrono::steady_clock::now();
        auto seconds = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
        Progress lines(o->quiet);
        std::function<void(uint64_t)> progress;
        if (auto say = lines.callback()) progress = [say](uint64_t k) { say("enumerate: " + std::to_string(k) + " classes"); };
        auto counts = f == Format::count
                          ? generate(g, nullptr, progress)
                          : generate_serialised(
                                g, ser, [&](const std::string& s) { out.write(s.data(), static_cast<std::streamsize>(s.size())); },
                                progress);
        lines.done();
        const double secs = seconds();
        nlohmann::json j;
        j["max_vertices"] = g.max_n;
        j["min_vertices"] = g.min_n;
        if (g.max_degree) j["max_valence"] = g.max_degree;
        j["oriented"] = g.oriented;
        j["part"] = std::to_string(g.part + 1) + "/" + std::to_string(g.parts);
        j["rows"] = counts_json(counts, g);
        j["total"] = counts.total();
        j["seconds"] = secs;
        j["threads"] = g.threads;
        if (f == Format::count) {
            if (o->json) {
                out << j.dump(2) << "\n";
            } else {
                out << "   n        count\n";
                for (int n = g.min_n; n <= g.max_n; ++n) out << std::setw(4) << n << std::setw(13) << counts.by_n[n] << "\n";
                out << "total " << std::setw(11) << counts.total() << "   (" << secs << " s)\n";
            }
        } else if (o->json) {
            std::cerr << j.dump(2) << "\n";
        } else if (!to_stdout || stderr_is_terminal()) {
            std::cerr << "enumerate: " << counts.total() << " classes in " << secs << " s\n";
        }
        file.commit();
    });
}

}  // namespace hexnode::cli
