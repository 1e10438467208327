// bench_enumerate: generation speed, count only, one thread (a benchmark,
// not a test: it asserts nothing about time).
//
//   build/bench_enumerate [n ...]          default n = 14 15 16
//   PLANTRI=/path/to/plantri build/bench_enumerate
//
// For each n it prints hexnode's time and triangulations/s; when PLANTRI names
// a plantri binary it also times `plantri -u n` in the same run and prints the
// ratio hexnode/plantri. Each timing is the best of --repeat runs (default 1).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "generator.h"

namespace {
double now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
/// The least wall time of `repeat` runs of f.
template <class F>
double best_of(int repeat, F f) {
    double best = 1e30;
    for (int r = 0; r < std::max(1, repeat); ++r) {
        const double t0 = now();
        f();
        best = std::min(best, now() - t0);
    }
    return best;
}
}  // namespace

int main(int argc, char** argv) {
    std::vector<int> ns;
    int repeat = 1;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        if (a == "--repeat" && i + 1 < argc) repeat = std::atoi(argv[++i]);
        else ns.push_back(std::atoi(a.c_str()));
    }
    if (ns.empty()) ns = {14, 15, 16};
    const char* plantri = std::getenv("PLANTRI");
    std::printf("%4s %12s %10s %14s", "n", "count", "hexnode s", "hexnode tri/s");
    if (plantri) std::printf(" %10s %8s", "plantri s", "ratio");
    std::printf("\n");
    for (int n : ns) {
        hexnode::GeneratorOptions o;
        o.min_n = o.max_n = n;
        o.threads = 1;
        uint64_t count = 0;
        const double best = best_of(repeat, [&] { count = hexnode::generate(o).total(); });
        std::printf("%4d %12llu %10.3f %14.0f", n, static_cast<unsigned long long>(count), best, count / best);
        if (plantri) {
            double pbest = 1e30;
            for (int r = 0; r < repeat; ++r) {
                std::string cmd = std::string(plantri) + " -u " + std::to_string(n) + " 2>/dev/null";
                double t0 = now();
                if (std::system(cmd.c_str()) != 0) {
                    std::fprintf(stderr, "bench_enumerate: '%s' failed\n", cmd.c_str());
                    return 2;
                }
                pbest = std::min(pbest, now() - t0);
            }
            std::printf(" %10.3f %8.2f", pbest, best / pbest);
        }
        std::printf("\n");
        std::fflush(stdout);
        // The valence bounds against the unbounded run just measured.
        for (int d : {6, 7}) {
            o.max_degree = d;
            uint64_t bcount = 0;
            const double bbest = best_of(repeat, [&] { bcount = hexnode::generate(o).total(); });
            std::printf("%4d %12llu %10.3f   --max-valence %d: %.1f%% of the unbounded run\n", n, static_cast<unsigned long long>(bcount),
                        bbest, d, 100 * bbest / best);
        }
        std::fflush(stdout);
    }
    return 0;
}
