// bench_child.h - run a program as a child process and measure it: wall
// seconds, its own peak resident set (getrusage of that child only, so one
// run's memory does not hide another's) and its exit status. For the
// benchmarks (bench_certify, bench_verify); not part of the library.
#pragma once

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

namespace bench {

struct Run {
    double seconds = 0;
    long peak_kb = 0;
    int status = 0;
    bool ok() const { return WIFEXITED(status) && WEXITSTATUS(status) == 0; }
};

/// Run args[0] (a path) with args; its stdout is discarded.
inline Run run_child(const std::vector<std::string>& args) {
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    std::fflush(stdout);  // else the child's freopen writes the parent's pending output again
    const auto t0 = std::chrono::steady_clock::now();
    const pid_t pid = fork();
    if (pid == 0) {
        if (!freopen("/dev/null", "w", stdout)) _exit(127);  // read-only use of the device: no file is replaced
        execv(argv[0], argv.data());
        _exit(127);
    }
    Run r;
    rusage u{};
    wait4(pid, &r.status, 0, &u);
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.peak_kb = u.ru_maxrss;
    return r;
}

}  // namespace bench
