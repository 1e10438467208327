// bench_prove: the theorem run's per-type speed, one thread (a benchmark,
// not a test). For each n it times generation alone, then generation plus
// prove_one on every type, and prints types/s and the share of the time
// spent deciding.
//
//   build/bench_prove [n ...]        default n = 12 13 14
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "generator.h"
#include "prover.h"

int main(int argc, char** argv) {
    std::vector<int> ns;
    for (int i = 1; i < argc; ++i) ns.push_back(std::atoi(argv[i]));
    if (ns.empty()) ns = {12, 13, 14};
    std::printf("%4s %10s %12s %12s %14s %10s\n", "n", "types", "generate s", "prove s", "types/s/thread", "decide %");
    for (int n : ns) {
        hexnode::GeneratorOptions o;
        o.min_n = o.max_n = n;
        o.threads = 1;
        auto t0 = std::chrono::steady_clock::now();
        auto c = hexnode::generate(o).total();
        double gen = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        long settled = 0;
        t0 = std::chrono::steady_clock::now();
        hexnode::generate(o, [&](const hexnode::GeneratedMap& m) {
            settled += hexnode::prove_one(m.to_triangulation()).rule != hexnode::Rule::exception;
        });
        double all = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::printf("%4d %10llu %12.3f %12.3f %14.0f %9.1f%%\n", n, static_cast<unsigned long long>(c), gen, all, c / all,
                    100.0 * (all - gen) / all);
    }
    return 0;
}
