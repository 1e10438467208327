// bench_certify: certify's time and peak memory per class size, each run in
// a child process of its own (a benchmark, not a test). For every order and
// N it runs `hexnode certify -N N --order O --db <tmp>` and prints the wall
// seconds, the child's peak resident set (getrusage of the child, so one
// run's memory does not hide another's), bytes per type, and the growth in
// time from the previous N.
//
//   build/bench_certify [N ...] [--order best|splits|first] [--threads T]
//                                       default N = 10 11 12, order best, 2 threads
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench_child.h"

using bench::Run;

int main(int argc, char** argv) {
    std::vector<int> ns;
    std::string order = "best", threads = "2";
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        if (a == "--order" && i + 1 < argc) order = argv[++i];
        else if (a == "--threads" && i + 1 < argc) threads = argv[++i];
        else ns.push_back(std::atoi(argv[i]));
    }
    if (ns.empty()) ns = {10, 11, 12};
    const std::string exe = std::string(HEXNODE_BINARY_DIR) + "/hexnode";
    const long types[] = {0, 0, 0, 0, 1, 2, 4, 9, 23, 73, 306, 1555, 9150, 58716, 398438, 2805279};
    std::printf("certify --order %s --threads %s (%s)\n", order.c_str(), threads.c_str(), exe.c_str());
    std::printf("%4s %10s %10s %10s %12s %8s\n", "N", "types", "seconds", "peak MB", "bytes/type", "growth");
    double prev = 0;
    for (int n : ns) {
        char db[] = "/tmp/bench_certify-XXXXXX";
        const int fd = mkstemp(db);
        if (fd < 0) return 2;
        close(fd);
        unlink(db);  // certify refuses an existing file
        Run r = bench::run_child({exe, "certify", "-N", std::to_string(n), "--order", order, "--threads", threads, "--db", db});
        unlink(db);
        if (!r.ok()) {
            std::printf("%4d certify failed (status %d)\n", n, r.status);
            return 1;
        }
        const long t = n < 16 ? types[n] : 0;
        std::printf("%4d %10ld %10.2f %10.1f %12.0f %8s\n", n, t, r.seconds, r.peak_kb / 1024.0,
                    t ? r.peak_kb * 1024.0 / t : 0.0, prev > 0 ? (std::to_string(r.seconds / prev).substr(0, 5) + "x").c_str() : "-");
        prev = r.seconds;
    }
    return 0;
}
