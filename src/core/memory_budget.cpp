// memory_budget.cpp - see memory_budget.h.
#include "memory_budget.h"

#include <sys/resource.h>

#include <algorithm>
#include <fstream>
#include <limits>
#include <string>
#include <utility>

namespace hexnode {
namespace {

/// The value in kB of `key` ("MemAvailable:") in a /proc file, or -1.
double proc_kb(const char* file, const std::string& key) {
    std::ifstream in(file);
    std::string k;
    double v;
    while (in >> k) {
        if (k == key && in >> v) return v;
        in.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
    }
    return -1;
}

}  // namespace

double allocatable_bytes() {
    double room = std::numeric_limits<double>::infinity();
    if (const double kb = proc_kb("/proc/meminfo", "MemAvailable:"); kb >= 0) room = kb * 1024;
    const std::pair<int, const char*> limits[] = {{RLIMIT_AS, "VmSize:"}, {RLIMIT_DATA, "VmData:"}};
    for (const auto& [resource, used] : limits) {
        rlimit lim{};
        if (getrlimit(resource, &lim) != 0 || lim.rlim_cur == RLIM_INFINITY) continue;
        const double in_use = std::max(0.0, proc_kb("/proc/self/status", used)) * 1024;
        room = std::min(room, std::max(0.0, double(lim.rlim_cur) - in_use));
    }
    return room;
}

}  // namespace hexnode
