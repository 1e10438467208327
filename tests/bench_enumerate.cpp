// bench_enumerate: generation speed, count only, one thread (a benchmark,
// not a test: it asserts nothing about time).
//
//   build/bench_enumerate [--repeat R] [--write] [n ...]   default n = 14 15 16
//   PLANTRI=/path/to/plantri build/bench_enumerate   (else plantri on PATH, if any)
//
// For each n it prints hexnode's CPU time and triangulations/s; when PLANTRI
// names a plantri binary (or one is on PATH) it also times `plantri -u n` in the same run and
// prints the CPU ratio hexnode/plantri. Each timing is the least of --repeat
// runs (default 1), the two programs' runs alternating so that both meet the
// same machine; hexnode's CPU is this process's, plantri's its child's.
// With --write it then times both writing planar_code to a file under
// /tmp (`hexnode enumerate -N n -M n --threads 1 -o FILE` against
// `plantri n FILE`, both as child processes, alternating), checks that
// the files have the same size, and prints that ratio too.
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "generator.h"

namespace {
/// CPU seconds of this process (every thread), or of its waited-for children.
double cpu(int who) {
    rusage u{};
    getrusage(who, &u);
    return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}
/// The CPU seconds of one call of f, counted for `who`.
template <class F>
double cpu_of(int who, F f) {
    const double t0 = cpu(who);
    f();
    return cpu(who) - t0;
}
}  // namespace

int main(int argc, char** argv) {
    std::vector<int> ns;
    int repeat = 1;
    bool write = false;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        if (a == "--repeat" && i + 1 < argc) repeat = std::atoi(argv[++i]);
        else if (a == "--write") write = true;
        else ns.push_back(std::atoi(a.c_str()));
    }
    if (ns.empty()) ns = {14, 15, 16};
    // plantri: $PLANTRI, else the first on PATH; without it, hexnode's own figures.
    std::string plantri_path;
    if (const char* p = std::getenv("PLANTRI")) plantri_path = p;
    else if (FILE* f = popen("command -v plantri 2>/dev/null", "r")) {
        char line[4096];
        if (std::fgets(line, sizeof line, f)) plantri_path = line;
        pclose(f);
        while (!plantri_path.empty() && (plantri_path.back() == '\n' || plantri_path.back() == '\r')) plantri_path.pop_back();
    }
    const char* plantri = plantri_path.empty() ? nullptr : plantri_path.c_str();
    if (!plantri) std::printf("plantri is missing (not on PATH, PLANTRI not set): hexnode's own figures only, no ratios\n");
    else std::printf("plantri: %s\n", plantri);
    if (write && !plantri) std::printf("--write compares with plantri: skipped\n");
    std::printf("%4s %12s %10s %14s", "n", "count", "hexnode s", "hexnode tri/s");
    if (plantri) std::printf(" %10s %8s", "plantri s", "ratio");
    std::printf("   (CPU seconds, least of %d)\n", std::max(1, repeat));
    for (int n : ns) {
        hexnode::GeneratorOptions o;
        o.min_n = o.max_n = n;
        o.threads = 1;
        uint64_t count = 0;
        double best = 1e30, pbest = 1e30;
        for (int r = 0; r < std::max(1, repeat); ++r) {
            best = std::min(best, cpu_of(RUSAGE_SELF, [&] { count = hexnode::generate(o).total(); }));
            if (!plantri) continue;
            const std::string cmd = std::string(plantri) + " -u " + std::to_string(n) + " 2>/dev/null";
            int rc = 0;
            pbest = std::min(pbest, cpu_of(RUSAGE_CHILDREN, [&] { rc = std::system(cmd.c_str()); }));
            if (rc != 0) {
                std::fprintf(stderr, "bench_enumerate: '%s' failed\n", cmd.c_str());
                return 2;
            }
        }
        std::printf("%4d %12llu %10.3f %14.0f", n, static_cast<unsigned long long>(count), best, count / best);
        if (plantri) std::printf(" %10.3f %8.2f", pbest, best / pbest);
        std::printf("\n");
        std::fflush(stdout);
        if (write && plantri) {
            // planar_code to a file, both programs as child processes.
            const std::string dir = std::filesystem::temp_directory_path() / ("bench_enumerate." + std::to_string(getpid()));
            std::filesystem::create_directories(dir);
            const std::string hf = dir + "/hexnode.pc", pf = dir + "/plantri.pc";
            const std::string hcmd = std::string(HEXNODE_BINARY) + " enumerate -N " + std::to_string(n) + " -M " + std::to_string(n) +
                                     " --threads 1 -o " + hf + " 2>/dev/null";
            const std::string pcmd = std::string(plantri) + " " + std::to_string(n) + " " + pf + " 2>/dev/null";
            double hw = 1e30, pw = 1e30;
            for (int r = 0; r < std::max(1, repeat); ++r) {
                int rc = 0;
                hw = std::min(hw, cpu_of(RUSAGE_CHILDREN, [&] { rc = std::system(hcmd.c_str()); }));
                pw = std::min(pw, cpu_of(RUSAGE_CHILDREN, [&] { rc |= std::system(pcmd.c_str()); }));
                if (rc != 0) {
                    std::fprintf(stderr, "bench_enumerate: '%s' or '%s' failed\n", hcmd.c_str(), pcmd.c_str());
                    return 2;
                }
            }
            const auto hb = std::filesystem::file_size(hf), pb = std::filesystem::file_size(pf);
            std::printf("%4d %12llu %10.3f %14s %10.3f %8.2f   planar_code to a file (%llu bytes%s)\n", n,
                        static_cast<unsigned long long>(count), hw, "", pw, hw / pw, static_cast<unsigned long long>(hb),
                        hb == pb ? ", as plantri's" : ", NOT plantri's size");
            std::filesystem::remove_all(dir);
        }
        // The valence bounds against the unbounded run just measured.
        for (int d : {6, 7}) {
            o.max_degree = d;
            uint64_t bcount = 0;
            double bbest = 1e30;
            for (int r = 0; r < std::max(1, repeat); ++r)
                bbest = std::min(bbest, cpu_of(RUSAGE_SELF, [&] { bcount = hexnode::generate(o).total(); }));
            std::printf("%4d %12llu %10.3f   --max-valence %d: %.1f%% of the unbounded run\n", n, static_cast<unsigned long long>(bcount),
                        bbest, d, 100 * bbest / best);
        }
        std::fflush(stdout);
    }
    return 0;
}
