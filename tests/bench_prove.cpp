// bench_prove: the theorem run's speed against enumeration, one thread (a
// benchmark, not a test). For each N it times, in the same run:
//   generate   enumeration of every type with n <= N (the floor: any method
//              visits every type);
//   prove      hexnode prove -N N, deciding each type (the default run,
//              without a certificate stream);
//   + stream   the same with --certificates (deciding each type and writing
//              its record: the zstd compression is most of the difference);
//   verify     hexnode-verify --theorem on that stream (--threads 1; the
//              database check before it is not counted);
// and prints types per second and the ratios prove/generate, with the
// stream, and verify/generate (the goals of issue 17: <= 3 each), in wall
// time and in CPU time: the verifier reads and decompresses on a thread of
// its own, so it uses a second core for that part (CPU time counts both
// threads); the stream is compressed on the prove thread itself.
//
//   build/bench_prove [N ...]        default N = 14 15
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <unistd.h>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "generator.h"
#include "prover.h"

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// CPU seconds (user + system) of this process's threads, or of its
/// waited-for children.
double cpu_seconds(int who) {
    rusage u{};
    getrusage(who, &u);
    return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

/// The verifier's own timing of the stream check (its "seconds" field).
double verify_seconds(const std::string& stream) {
    const std::string cmd = std::string(HEXNODE_VERIFY) + " --theorem '" + stream + "' --db '" + HEXNODE_SOURCE_DIR +
                            "/results/certificates-n12.sqlite' --threads 1 --json";
    FILE* p = popen(cmd.c_str(), "r");
    if (!p) return -1;
    std::string out;
    char buf[4096];
    while (size_t k = fread(buf, 1, sizeof buf, p)) out.append(buf, k);
    if (pclose(p) != 0) {
        std::fprintf(stderr, "bench_prove: the verifier did not accept %s: %s\n", stream.c_str(), out.c_str());
        return -1;
    }
    return nlohmann::json::parse(out).at("seconds").get<double>();
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<int> ns;
    for (int i = 1; i < argc; ++i) ns.push_back(std::atoi(argv[i]));
    if (ns.empty()) ns = {14, 15};
    const std::string dir = std::filesystem::temp_directory_path() / ("bench_prove." + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
    // The verifier's CPU time includes its check of the database: measured
    // alone first, and subtracted.
    double db_cpu = cpu_seconds(RUSAGE_CHILDREN);
    const std::string db_cmd = std::string(HEXNODE_VERIFY) + " '" + HEXNODE_SOURCE_DIR + "/results/certificates-n12.sqlite' --threads 1 > /dev/null";
    if (std::system(db_cmd.c_str()) != 0) std::fprintf(stderr, "bench_prove: the database did not verify\n");
    db_cpu = cpu_seconds(RUSAGE_CHILDREN) - db_cpu;
    std::printf("one thread; types with 4 <= n <= N; wall seconds, then CPU seconds and the ratios of those\n");
    std::printf("%4s %10s %11s %8s %10s %10s %12s %9s %11s %13s %14s %11s %11s\n", "N", "types", "generate s", "prove s", "prove/gen",
                "+stream s", "+stream/gen", "verify s", "verify/gen", "prove types/s", "verify types/s", "+stream cpu", "verify cpu");
    for (int n : ns) {
        hexnode::GeneratorOptions g;
        g.min_n = 4;
        g.max_n = n;
        g.threads = 1;
        double c0 = cpu_seconds(RUSAGE_SELF);
        auto t0 = std::chrono::steady_clock::now();
        const auto types = hexnode::generate(g).total();
        const double gen = seconds_since(t0), gen_cpu = cpu_seconds(RUSAGE_SELF) - c0;
        hexnode::ProveOptions o;
        o.max_n = n;
        o.threads = 1;
        t0 = std::chrono::steady_clock::now();
        hexnode::prove(o);
        const double pr = seconds_since(t0);
        o.certificates = dir + "/n" + std::to_string(n) + ".zst";
        c0 = cpu_seconds(RUSAGE_SELF);
        t0 = std::chrono::steady_clock::now();
        hexnode::prove(o);
        const double ps = seconds_since(t0), ps_cpu = cpu_seconds(RUSAGE_SELF) - c0;
        c0 = cpu_seconds(RUSAGE_CHILDREN);
        const double ver = verify_seconds(o.certificates);
        const double ver_cpu = cpu_seconds(RUSAGE_CHILDREN) - c0 - db_cpu;  // less the database check
        std::filesystem::remove(o.certificates);
        std::printf("%4d %10llu %11.3f %8.3f %10.2f %10.3f %12.2f %9.3f %11.2f %13.0f %14.0f %6.3f %4.2fx %6.3f %4.2fx\n", n,
                    static_cast<unsigned long long>(types), gen, pr, pr / gen, ps, ps / gen, ver, ver / gen, types / pr, types / ver, ps_cpu,
                    ps_cpu / gen_cpu, ver_cpu, ver_cpu / gen_cpu);
    }
    std::filesystem::remove_all(dir);
    return 0;
}
