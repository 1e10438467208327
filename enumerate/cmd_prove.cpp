// hexnode prove: every node type up to a vertex bound is decomposable.
#include <sys/resource.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <thread>
#include <tuple>

#include "atomic_file.h"
#include "commands.h"
#include "error.h"
#include "git_commit.h"  // generated at build time: HEXNODE_GIT_COMMIT
#include "certificate_stream.h"
#include "option_range.h"
#include "cost_estimate.h"
#include "prover.h"

namespace hexnode::cli {

namespace {

void print_table(const nlohmann::json& j, std::ostream& out) {
    out << "   n        total     leaf   base       prop1   shrinking  exceptions  unresolved   (prop1: no path, not shrinking)   seconds\n";
    for (auto& r : j.at("rows"))
        out << std::setw(4) << r.at("n").get<int>() << std::setw(13) << r.at("total").get<long>() << std::setw(9)
                  << r.at("leaf").get<long>() << std::setw(7) << r.at("base").get<long>() << std::setw(12) << r.at("prop1").get<long>()
                  << std::setw(12) << r.at("shrinking").get<long>() << std::setw(12) << r.at("exceptions").get<long>()
                  << std::setw(12) << r.at("unresolved").get<long>() << "   (" << r.at("prop1_no_path").get<long>() << ", "
                  << r.at("prop1_not_shrinking").get<long>() << ")" << std::setw(20) << std::fixed << std::setprecision(1)
                  << r.at("seconds").get<double>() << "\n";
    out << "exceptions (no leaf, base or shrinking split): " << j.at("exceptions").size() << "\n";
    for (auto& e : j.at("exceptions")) {
        out << "  " << e.at("signature").get<std::string>() << "  key=" << e.at("key").get<std::string>() << "  "
                  << (e.at("resolved").get<bool>() ? "resolved with " + std::to_string(e.at("splits").get<int>()) + " splits" : "UNRESOLVED")
                  << "\n";
        for (auto& l : e.at("recipe")) out << "      " << l.get<std::string>() << "\n";
    }
    if (j.contains("certificates")) {
        const auto& c = j["certificates"];
        const std::string path = c.at("path").get<std::string>();
        const int m = c.at("buckets").get<int>();
        out << "certificates: " << (path == "-" ? "standard output" : path) << ", ";
        if (c.contains("only_bucket"))
            out << "the records of bucket " << c["only_bucket"].get<int>() << " of " << m << " (of " << c.at("types").get<long>() << " types)";
        else out << c.at("records").get<long>() << " records" << (m > 0 ? " in " + std::to_string(m) + " buckets" : "");
        if (m > 0) out << " (run " << c.at("run_id").get<std::string>() << ")";
        if (c.at("bytes").is_null()) out << (path == "-" ? "" : ", written into a file that is not a regular one (no size)");
        else out << ", " << c.at("bytes").get<long>() << " bytes (" << std::setprecision(1) << c.at("bytes_per_type").get<double>() << " per type)";
        if (path == "-") out << "\n";
        else if (m == 0) out << "; check them with hexnode-verify --theorem " << path << " --db DB\n";
        else out << "; check each bucket b with hexnode-verify --theorem " << path << ".bucket-b --bucket b/" << m
                 << " --db DB --json, then the reports with hexnode-verify --join\n";
    }
}

}  // namespace

void print_estimate(const nlohmann::json& j, std::ostream& out) {
    out << std::fixed << std::setprecision(2) << "estimate for n <= " << j["max_vertices"].get<int>() << ": " << std::setprecision(0)
        << j["types"].get<double>() << " types, " << j["parts"].get<int>() << " prove parts, " << j["buckets"].get<int>() << " buckets, "
        << j["chunks"].get<int>() << " chunks; wall hours on " << j["cores"].get<int>() << " cores\n";
    out << "  stage    CPU hours   wall hours   processes   peak memory each   data\n";
    for (const auto& s : j["stages"])
        out << "  " << std::left << std::setw(7) << s["stage"].get<std::string>() << std::right << std::setprecision(2) << std::setw(11)
            << s["cpu_hours"].get<double>() << std::setw(13) << s["wall_hours"].get<double>() << std::setw(12) << s["processes"].get<int>()
            << std::setw(16) << std::setprecision(0) << s["peak_memory_bytes"].get<double>() / (1 << 20) << " MB" << std::setw(10)
            << std::setprecision(1) << s["bytes"].get<double>() / 1e9 << " GB\n";
    const auto& st = j["stream"];
    out << std::setprecision(1) << "  stream: " << st["bytes"].get<double>() / 1e9 << " GB (" << st["bytes_per_type"].get<double>()
        << " bytes a type), " << st["bytes_per_part"].get<double>() / 1e9 << " GB a part, " << st["bytes_per_bucket_file"].get<double>() / 1e6
        << " MB a bucket file\n" << std::setprecision(3) << "  growth per n (fitted): prove x" << j["growth"]["prove"].get<double>()
        << ", verify x" << j["growth"]["verify"].get<double>() << ", bytes x" << j["growth"]["bytes"].get<double>() << "; measured: "
        << j["measured"][0].get<std::string>() << ", " << j["measured"][1].get<std::string>() << "\n";
}

/// "b/m" (0 <= b < m <= kMaxBuckets) as (b, m); InputError naming --bucket otherwise.
std::pair<int, int> parse_bucket(const std::string& text) {
    int b = -1, m = 0;
    char slash = 0, extra = 0;
    if (std::sscanf(text.c_str(), "%d%c%d%c", &b, &slash, &m, &extra) != 3 || slash != '/' || m < 1 || m > kMaxBuckets || b < 0 || b >= m)
        throw InputError("--bucket " + text + ": expected b/m with 0 <= b < m <= " + std::to_string(kMaxBuckets));
    return {b, m};
}

void add_prove(CLI::App& app) {
    auto* cmd = app.add_subcommand("prove", "Check that every node type with n <= N is decomposable (streaming, chunked, resumable)");
    struct Opt {
        int max_n = 0, min_n = 4, threads = 0, chunks = 64, slack = 2;
        int buckets = 0, parts = 1, cores = 0;
        bool estimate = false;
        std::vector<std::string> measured;
        std::string part = "1/1", checkpoint, out, certificates, db = default_database(), bucket, run_id;
        std::vector<std::string> merge;
        bool json = false, quiet = false;
    };
    auto o = std::make_shared<Opt>();
    cmd->add_option("--max-vertices,-N", o->max_n, "N")->check(in_range(kProveMaxN));
    cmd->add_option("--min-vertices,-M", o->min_n, "M: check n >= M only (the induction then relies on an earlier run)")->capture_default_str();
    cmd->add_option("--threads", o->threads, "worker threads (default: all cores)")->check(in_range(kThreads));
    cmd->add_option("--chunks", o->chunks, "K: the run is cut into K chunks")->capture_default_str()->check(in_range(kProveChunks));
    cmd->add_option("--part", o->part, "take chunks k with k % m == i - 1 (i/m)")->capture_default_str();
    cmd->add_option("--checkpoint", o->checkpoint, "checkpoint file: completed chunks are kept there and skipped on restart");
    cmd->add_option("--certificates", o->certificates,
                    "write the certificate stream (zstd, one record per type; check it with hexnode-verify --theorem) here");
    cmd->add_option("--buckets", o->buckets,
                    "write the stream in m buckets by the records' hashes (files <stream>.bucket-<b>), each verified alone")
        ->check(in_range(OptionRange<int>{"--buckets", 1, kMaxBuckets}));
    cmd->add_option("--bucket", o->bucket, "write bucket b of m alone (b/m, 0-based; with --certificates -: into a pipe)");
    cmd->add_option("--run-id", o->run_id, "the run's identifier (16 hex digits), the same for every part (default: the checkpoint's, or random)");
    cmd->add_flag("--estimate", o->estimate,
                  "print what the pipeline (enumerate/cluster/) costs at -N with --buckets, --parts, --chunks and --threads per part, from two "
                  "measured runs (--measured), and run nothing");
    cmd->add_option("--parts", o->parts, "--estimate: the prove parts")->capture_default_str()->check(CLI::Range(1, 100000));
    cmd->add_option("--cores", o->cores, "--estimate: the cores the wall-clock hours are for (default: this machine's)")->check(CLI::Range(1, 1 << 20));
    cmd->add_option("--measured", o->measured,
                    "--estimate: two folders of prove-parallel.sh runs (prove.json, verify.json) at different N (default: results/pipeline/n16 "
                    "and results/pipeline/n17)");
    cmd->add_option("--slack", o->slack, "exception search universe: n + slack vertices")->capture_default_str();
    cmd->add_option("--db", o->db, "database certifying the base types")->capture_default_str();
    cmd->add_option("-o,--output", o->out, "write the report (JSON) here, atomically");
    cmd->add_option("--merge", o->merge, "merge part reports (written with --part) instead of running");
    cmd->add_flag("--json", o->json, "print the report as JSON");
    cmd->add_flag("--quiet", o->quiet, "no progress lines on stderr (elsewhere than on a terminal: one every 10 s)");
    cmd->callback([o, cmd] {
        nlohmann::json j;
        if (o->estimate) {
            if (o->max_n == 0) throw InputError("--estimate needs --max-vertices N");
            auto dirs = o->measured;
            const auto results = std::filesystem::path(default_database()).parent_path() / "pipeline";
            if (dirs.empty()) dirs = {(results / "n16").string(), (results / "n17").string()};
            if (dirs.size() != 2) throw InputError("--measured takes two folders (runs at different N)");
            EstimateOptions e;
            e.max_n = o->max_n, e.buckets = o->buckets > 0 ? o->buckets : 16, e.parts = o->parts;
            e.chunks = cmd->count("--chunks") ? o->chunks : 0, e.threads = o->threads > 0 ? o->threads : 1;
            e.cores = o->cores > 0 ? o->cores : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
            j = estimate_theorem_cost(read_measured_run(dirs[0]), read_measured_run(dirs[1]), e);
            if (o->json) std::cout << j.dump(2) << "\n";
            else print_estimate(j, std::cout);
            return;
        }
        if (!o->merge.empty()) {
            std::vector<nlohmann::json> parts;
            for (auto& f : o->merge) {
                std::ifstream in(f);
                if (!in) throw InputError("--merge: cannot open " + f);
                try {
                    parts.push_back(nlohmann::json::parse(in));
                } catch (const std::exception& e) {
                    throw InputError("--merge: " + f + " is not valid JSON: " + e.what());
                }
            }
            j = merge_prove_reports(parts);
            j["command"] = "hexnode prove --merge (" + std::to_string(parts.size()) + " parts)";
        } else {
            if (o->max_n == 0) throw InputError("--max-vertices is required (or --merge)");
            check_base_types(o->db);
            ProveOptions p;
            p.max_n = o->max_n;
            p.min_n = o->min_n;
            p.chunks = o->chunks;
            p.slack = o->slack;
            p.threads = o->threads > 0 ? o->threads : std::max(1u, std::thread::hardware_concurrency());
            std::tie(p.part, p.parts) = parse_part(o->part);
            p.checkpoint = o->checkpoint;
            p.certificates = o->certificates;
            p.buckets = o->buckets;
            if (!o->bucket.empty()) {
                const auto [b, m] = parse_bucket(o->bucket);
                if (o->buckets != 0 && o->buckets != m) throw InputError("--bucket " + o->bucket + " and --buckets " + std::to_string(o->buckets) + " disagree");
                p.buckets = m, p.only_bucket = b;
            }
            if ((p.buckets > 0 || !o->run_id.empty()) && p.certificates.empty()) throw InputError("--buckets, --bucket and --run-id need --certificates");
            if (!o->run_id.empty()) p.run_id = parse_run_id(o->run_id, "--run-id");
            Progress progress(o->quiet);
            p.progress = progress.callback();
            const auto t0 = std::chrono::steady_clock::now();
            j = prove(p);
            progress.done();
            j["wall_seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            rusage u{};
            getrusage(RUSAGE_SELF, &u);
            j["cpu_seconds"] = static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
            j["peak_memory_bytes"] = u.ru_maxrss * 1024L;
            j["threads"] = p.threads;
            j["command"] = "hexnode prove --max-vertices " + std::to_string(o->max_n) + " --min-vertices " + std::to_string(o->min_n) +
                           " --chunks " + std::to_string(o->chunks) + " --part " + o->part;
        }
        j["commit"] = HEXNODE_GIT_COMMIT;
        j["tool"] = std::string("hexnode ") + HEXNODE_VERSION;
        long unresolved = 0;
        for (auto& r : j["rows"]) unresolved += r["unresolved"].get<long>();
        j["theorem_holds"] = unresolved == 0;
        if (!o->out.empty()) {
            AtomicFile f(o->out);
            f.stream() << j.dump(2) << "\n";
            f.commit();
        }
        // A stream on standard output leaves the report to standard error.
        std::ostream& report = o->certificates == "-" ? std::cerr : std::cout;
        if (o->json) report << j.dump(2) << "\n";
        else print_table(j, report);
        if (unresolved) throw ExitCode{kExitOpen};
    });
}

}  // namespace hexnode::cli
