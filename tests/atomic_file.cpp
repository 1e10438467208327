#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "atomic_file.h"
#include "error.h"
#include "fixtures.h"

using namespace hexnode;
namespace fs = std::filesystem;

namespace {
std::string slurp(const std::string& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}
}  // namespace

TEST_CASE("atomic_file: a regular file appears whole, or stays as it was", "[atomic_file]") {
    const auto dir = fixtures::temp_dir();
    const std::string p = dir + "/out.txt";
    std::ofstream(p) << "old";
    {
        AtomicFile f(p);
        f.stream() << "new";
        CHECK(slurp(p) == "old");  // not yet
        f.commit();
    }
    CHECK(slurp(p) == "new");
    {
        AtomicFile f(p);
        f.stream() << "half";
    }  // no commit: an error on the way
    CHECK(slurp(p) == "new");
    for (auto& e : fs::directory_iterator(dir)) CHECK(e.path().filename().string().find(".tmp-") == std::string::npos);
    fs::remove_all(dir);
}

TEST_CASE("atomic_file: a valid 252-byte file name is writable (the temporary's name is cut to fit)", "[atomic_file]") {
    // Issue 40: "<name>.tmp-<pid>" passed the 255-byte limit of a file name.
    const auto dir = fixtures::temp_dir();
    const std::string p = dir + "/" + std::string(252, 'a');
    {
        AtomicFile f(p);
        f.stream() << "long";
        f.commit();
    }
    CHECK(slurp(p) == "long");
    long files = 0;
    for (auto& e : fs::directory_iterator(dir)) {
        ++files;
        CHECK(e.path().filename().string().find(".tmp-") == std::string::npos);
    }
    CHECK(files == 1);
    fs::remove_all(dir);
}

TEST_CASE("atomic_file: a directory is refused, a FIFO is written into and stays a FIFO", "[atomic_file][errors]") {
    const auto dir = fixtures::temp_dir();
    CHECK_THROWS_WITH(AtomicFile(dir), Catch::Contains(dir + " is a directory"));
    const std::string fifo = dir + "/pipe";
    REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
    std::string got;
    std::thread reader([&] { got = slurp(fifo); });
    {
        AtomicFile f(fifo);
        f.stream() << "through the pipe\n";
        f.commit();
    }
    reader.join();
    CHECK(got == "through the pipe\n");
    struct stat st{};
    REQUIRE(::stat(fifo.c_str(), &st) == 0);
    CHECK(S_ISFIFO(st.st_mode));
    CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 1);  // no temporary file beside it
    fs::remove_all(dir);
}

TEST_CASE("atomic_file: -o onto a device node writes into the device and keeps it", "[atomic_file]") {
    // Issue 17/20: `-o /dev/null` as root replaced the device by a regular
    // file. A private node (mknod, as root) checks it without touching /dev.
    if (::geteuid() != 0) return fixtures::skip("mknod needs root: the device-node case is not run here");
    const auto dir = fixtures::temp_dir();
    const std::string null = dir + "/null";
    if (::mknod(null.c_str(), S_IFCHR | 0666, makedev(1, 3)) != 0)
        return fixtures::skip("mknod of a character device is not permitted here (a container without CAP_MKNOD)");
    {
        AtomicFile f(null);
        f.stream() << "discarded";
        f.commit();
    }
    struct stat st{};
    REQUIRE(::stat(null.c_str(), &st) == 0);
    CHECK(S_ISCHR(st.st_mode));
    std::string out;
    CHECK(fixtures::run(std::string(HEXNODE_BINARY) + " enumerate -N 7 --format count -o " + null, out) == 0);
    REQUIRE(::stat(null.c_str(), &st) == 0);
    CHECK(S_ISCHR(st.st_mode));
    fs::remove_all(dir);
}

TEST_CASE("atomic_file: an interrupted run leaves no temporary file", "[atomic_file][cli]") {
    // enumerate -N 16 writes for several seconds; SIGINT and SIGTERM after
    // one second: no output, and no "out.pc.tmp-<pid>" beside it.
    const auto dir = fixtures::temp_dir();
    for (const char* sig : {"INT", "TERM"}) {
        std::string out;
        const int rc = fixtures::run("timeout -s " + std::string(sig) + " 1 " + HEXNODE_BINARY + " enumerate -N 16 --threads 1 -o " +
                                         dir + "/out.pc",
                                     out);
        CHECK(rc == 124);  // timeout's status for a command it had to stop
        CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 0);
    }
    fs::remove_all(dir);
}

TEST_CASE("atomic_file: temporary files of dead processes are removed, and said so, a live one's are kept", "[atomic_file]") {
    const auto dir = fixtures::temp_dir();
    const pid_t dead = fork();
    REQUIRE(dead >= 0);
    if (dead == 0) _exit(0);
    int status = 0;
    waitpid(dead, &status, 0);  // reaped: that pid runs nothing now
    const std::string target = dir + "/out.txt";
    const std::string stale = target + ".tmp-" + std::to_string(dead), live = target + ".tmp-1",
                      other = dir + "/other.txt.tmp-" + std::to_string(dead);
    for (auto& p : {stale, live, other}) std::ofstream(p) << "half";
    std::vector<std::string> warnings;
    set_warning_handler([&](const std::string& w) { warnings.push_back(w); });
    {
        AtomicFile f(target);
        f.stream() << "whole\n";
        f.commit();
    }
    set_warning_handler(nullptr);
    CHECK(slurp(target) == "whole\n");
    CHECK(!fs::exists(stale));
    CHECK(fs::exists(live));   // pid 1 runs
    CHECK(fs::exists(other));  // another target's: not this writer's business
    REQUIRE(warnings.size() == 1);
    CHECK(warnings[0] == "removed " + stale + " (4 bytes), a temporary file of process " + std::to_string(dead) +
                             ", which ended without finishing it");
    // Through the program: the warning reaches standard error.
    std::ofstream(stale) << "half";
    std::string out;
    REQUIRE(fixtures::run(std::string(HEXNODE_BINARY) + " enumerate -N 6 --format count -o " + target + " 2>&1", out) == 0);
    CHECK(out.find("hexnode: warning: removed " + stale + " (4 bytes)") != std::string::npos);
    fs::remove_all(dir);
}
