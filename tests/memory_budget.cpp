#include <catch2/catch.hpp>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "memory_budget.h"

using namespace hexnode;

TEST_CASE("memory_budget: the machine's memory, and less under an address-space limit", "[memory_budget]") {
    const double free = allocatable_bytes();
    CHECK(free > 1e6);
    // In a child (the limit cannot be lifted again): ulimit -v 2 GB leaves
    // less than 2 GB to allocate.
    const pid_t child = fork();
    REQUIRE(child >= 0);
    if (child == 0) {
        rlimit lim{2000000000, 2000000000};
        setrlimit(RLIMIT_AS, &lim);
        const double room = allocatable_bytes();
        _exit(room > 0 && room < 2000000000 ? 0 : 1);
    }
    int status = 0;
    waitpid(child, &status, 0);
    CHECK(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 0);
}
