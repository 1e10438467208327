#include "atomic_file.h"

#include <atomic>
#include <filesystem>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <sys/stat.h>
#include <unistd.h>

#include "error.h"

namespace hexnode {

namespace {

// The temporary files being written, for the signal handler: on SIGINT,
// SIGTERM or SIGHUP they are unlinked (async-signal-safe) before the
// signal's default action ends the process, so an interrupted run leaves
// no "<path>.tmp-<pid>" behind. (SIGKILL cannot be caught.)
// A slot is free, claimed (its path being copied in: the handler skips
// it) or ready (the handler unlinks its path).
constexpr int kSlots = 32;
enum SlotState : int { kFree = 0, kClaimed = 1, kReady = 2 };
char g_paths[kSlots][4096];
std::atomic<int> g_state[kSlots];

extern "C" void remove_temporaries(int sig) {
    for (int i = 0; i < kSlots; ++i)
        if (g_state[i].load() == kReady) ::unlink(g_paths[i]);
    std::signal(sig, SIG_DFL);
    std::raise(sig);
}

int register_temporary(const std::string& path) {
    if (path.size() >= sizeof g_paths[0]) return -1;
    for (int i = 0; i < kSlots; ++i) {
        int expected = kFree;
        if (!g_state[i].compare_exchange_strong(expected, kClaimed)) continue;
        std::memcpy(g_paths[i], path.c_str(), path.size() + 1);
        g_state[i].store(kReady);
        return i;
    }
    return -1;  // more than kSlots files at once: not covered
}

void unregister_temporary(int slot) {
    if (slot >= 0) g_state[slot].store(kFree);
}

/// The temporary's name before the pid: "<name>.tmp-", the name cut short
/// where the whole would pass the 255-byte limit of a file name (a valid
/// 252-byte name must stay writable).
std::string temporary_prefix(const std::filesystem::path& target) {
    constexpr size_t kNameMax = 255, kSuffix = 5 + 10;  // ".tmp-" and a pid
    std::string name = target.filename().string();
    if (name.size() + kSuffix > kNameMax) name.resize(kNameMax - kSuffix);
    return name + ".tmp-";
}

}  // namespace

void remove_temporaries_on_signals() {
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) std::signal(sig, remove_temporaries);
}

void remove_stale_temporaries(const std::string& path) {
    namespace fs = std::filesystem;
    const fs::path target(path);
    const fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
    const std::string prefix = temporary_prefix(target);
    std::error_code ec;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
        const std::string digits = name.substr(prefix.size());
        if (digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) continue;
        const long pid = std::stol(digits);
        if (pid <= 0 || pid == ::getpid() || ::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;
        std::error_code rm;
        const auto size = fs::file_size(it->path(), rm);
        if (fs::remove(it->path(), rm))
            warn("removed " + it->path().string() + " (" + std::to_string(rm ? 0 : size) + " bytes), a temporary file of process " +
                 digits + ", which ended without finishing it");
    }
}

void check_output_path(const std::string& path) {
    if (path == "-") return;
    namespace fs = std::filesystem;
    std::error_code ec;
    if (fs::is_directory(path, ec)) throw InputError(path + " is a directory: give a file name");
    const fs::path folder = fs::path(path).parent_path();
    if (!folder.empty() && !fs::is_directory(folder, ec)) throw InputError("cannot write " + path + ": the folder " + folder.string() + " does not exist");
}

AtomicFile::AtomicFile(const std::string& path, bool binary) : path_(path) {
    if (path_ == "-") return;
    const auto mode = binary ? std::ios::binary | std::ios::out : std::ios::out;
    struct stat st{};
    if (::stat(path_.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
        if (S_ISDIR(st.st_mode)) throw InputError(path_ + " is a directory: give a file name");
        file_.open(path_, mode);  // a device, FIFO or socket: write into it, never replace it
        if (!file_) throw InputError("cannot open " + path_ + ": " + std::strerror(errno));
        return;
    }
    remove_stale_temporaries(path_);
    {
        const std::filesystem::path target(path_);
        tmp_ = (target.parent_path() / (temporary_prefix(target) + std::to_string(::getpid()))).string();
    }
    slot_ = register_temporary(tmp_);
    file_.open(tmp_, mode | std::ios::trunc);
    if (!file_) {
        unregister_temporary(slot_);
        throw InputError("cannot create " + tmp_ + ": " + std::strerror(errno));
    }
}

AtomicFile::~AtomicFile() {
    if (!done_ && !tmp_.empty()) {
        file_.close();
        std::remove(tmp_.c_str());
    }
    unregister_temporary(slot_);
}

void AtomicFile::commit() {
    if (path_ == "-") {
        std::cout.flush();
        done_ = true;
        return;
    }
    file_.flush();
    if (!file_) throw InputError("writing " + (tmp_.empty() ? path_ : tmp_) + " failed");
    file_.close();
    if (tmp_.empty()) {
        done_ = true;
        return;
    }
    const int r = std::rename(tmp_.c_str(), path_.c_str());
    unregister_temporary(slot_);
    slot_ = -1;
    if (r != 0)
        throw InputError("cannot rename " + tmp_ + " to " + path_ + ": " + std::strerror(errno));
    done_ = true;
}

}  // namespace hexnode
