#include "atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <sys/stat.h>
#include <unistd.h>

#include "error.h"

namespace hexnode {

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
    tmp_ = path_ + ".tmp-" + std::to_string(::getpid());
    file_.open(tmp_, mode | std::ios::trunc);
    if (!file_) throw InputError("cannot create " + tmp_ + ": " + std::strerror(errno));
}

AtomicFile::~AtomicFile() {
    if (!done_ && !tmp_.empty()) {
        file_.close();
        std::remove(tmp_.c_str());
    }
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
    if (std::rename(tmp_.c_str(), path_.c_str()) != 0)
        throw InputError("cannot rename " + tmp_ + " to " + path_ + ": " + std::strerror(errno));
    done_ = true;
}

}  // namespace hexnode
