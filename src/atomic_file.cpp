#include "atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <unistd.h>

#include "error.h"

namespace hexnode {

AtomicFile::AtomicFile(const std::string& path, bool binary) : path_(path) {
    if (path_ == "-") return;
    tmp_ = path_ + ".tmp-" + std::to_string(::getpid());
    file_.open(tmp_, binary ? std::ios::binary | std::ios::trunc : std::ios::trunc);
    if (!file_) throw InputError("cannot create " + tmp_ + ": " + std::strerror(errno));
}

AtomicFile::~AtomicFile() {
    if (!done_ && path_ != "-") {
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
    if (!file_) throw InputError("writing " + tmp_ + " failed");
    file_.close();
    if (std::rename(tmp_.c_str(), path_.c_str()) != 0)
        throw InputError("cannot rename " + tmp_ + " to " + path_ + ": " + std::strerror(errno));
    done_ = true;
}

}  // namespace hexnode
