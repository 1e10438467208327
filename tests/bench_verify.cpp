// bench_verify: the database verifier end to end (a benchmark, not a test).
// For each N it builds the database of every type with n <= N (`hexnode
// certify --order first`, the quickest order), then times `hexnode-verify
// DB` (all cores, the default) in a child process of its own, three times,
// and prints the fastest run's wall seconds, types per
// second end to end (process start to verdict), peak resident set and bytes
// per type. Issue 19's goal at N = 14: >= 50,000 types/s in <= 300 MB.
//
//   build/bench_verify [N ...]            default N = 12 13
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench_child.h"

int main(int argc, char** argv) {
    std::vector<int> ns;
    for (int i = 1; i < argc; ++i) ns.push_back(std::atoi(argv[i]));
    if (ns.empty()) ns = {12, 13};
    const std::string hexnode = std::string(HEXNODE_BINARY_DIR) + "/hexnode", verifier = std::string(HEXNODE_BINARY_DIR) + "/hexnode-verify";
    const long types[] = {0, 0, 0, 0, 1, 2, 4, 9, 23, 73, 306, 1555, 9150, 58716, 398438, 2805279, 20295520};
    std::printf("hexnode-verify DB, end to end, on the database of certify -N N --order first\n");
    std::printf("%4s %10s %12s %10s %14s %10s %12s\n", "N", "types", "certify s", "verify s", "types/s", "peak MB", "bytes/type");
    for (int n : ns) {
        if (n < 4 || n > 16) {
            std::printf("%4d outside 4..16\n", n);
            return 2;
        }
        char db[] = "/tmp/bench_verify-XXXXXX";
        const int fd = mkstemp(db);
        if (fd < 0) return 2;
        close(fd);
        unlink(db);  // certify refuses an existing file
        const bench::Run c = bench::run_child({hexnode, "certify", "-N", std::to_string(n), "--order", "first", "--db", db});
        if (!c.ok()) {
            std::printf("%4d certify failed (status %d)\n", n, c.status);
            unlink(db);
            return 1;
        }
        bench::Run v;
        for (int rep = 0; rep < 3; ++rep) {  // the fastest of three runs
            const bench::Run r = bench::run_child({verifier, db});
            if (!r.ok()) {
                std::printf("%4d the verifier did not accept the database (status %d)\n", n, r.status);
                unlink(db);
                return 1;
            }
            if (rep == 0 || r.seconds < v.seconds) v = r;
        }
        unlink(db);
        const long t = types[n];
        std::printf("%4d %10ld %12.2f %10.2f %14.0f %10.1f %12.0f\n", n, t, c.seconds, v.seconds, t / v.seconds, v.peak_kb / 1024.0,
                    v.peak_kb * 1024.0 / t);
    }
    return 0;
}
