// atomic_file.h - write a file so that it appears whole or not at all.
//
// Output goes to "<path>.tmp-<pid>" and is renamed over <path> by commit().
// If the writer is destroyed without commit() (an exception, an interrupt
// handled by unwinding) the temporary file is removed and <path> is left as
// it was. "-" means standard output (written directly, nothing to rename).
//
//   <path> is             written
//   absent, a regular     atomically, as above
//   file
//   a character or block  directly into it, never renamed over: a rename
//   device, FIFO, socket  would replace the device node (`-o /dev/null` as
//                         root) with a regular file
//   a directory           refused (InputError naming it)
//
// Once a program calls remove_temporaries_on_signals() (main() does; the
// library installs no handler of its own), SIGINT, SIGTERM and SIGHUP remove
// the temporary files being written before the process ends. SIGKILL cannot
// be caught: the next AtomicFile for
// the same path removes "<path>.tmp-<pid>" files whose process no longer
// runs (remove_stale_temporaries), and warn()s about each.
#pragma once

#include <fstream>
#include <iostream>
#include <string>

namespace hexnode {

/// Install handlers of SIGINT, SIGTERM and SIGHUP that unlink the temporary
/// files being written (async-signal-safe), then end the process by the
/// signal's default action. For a program's main(), before any work; the
/// library never calls it. Cost: three signal() calls.
void remove_temporaries_on_signals();

/// Remove the "<path>.tmp-<pid>" files next to `path` whose process is no
/// longer running (a writer killed with SIGKILL, or a crash), with a warn()
/// for each; files of live processes are kept. Never throws. Cost: one
/// listing of path's folder.
void remove_stale_temporaries(const std::string& path);

/// Whether `path` can be an output, checked before a long computation:
/// InputError when it is a directory or its folder does not exist ("-" and
/// existing devices or FIFOs pass). Cost: two stat calls.
void check_output_path(const std::string& path);

class AtomicFile {
public:
    /// Opens the temporary file. Throws InputError if it cannot be created
    /// (the message names the path and the system's reason).
    explicit AtomicFile(const std::string& path, bool binary = false);
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    std::ostream& stream() { return path_ == "-" ? std::cout : file_; }
    /// Flush, close and rename into place. Throws InputError on I/O failure.
    void commit();

private:
    std::string path_, tmp_;  // tmp_ empty: written directly (stdout or a special file)
    std::ofstream file_;
    bool done_ = false;
    int slot_ = -1;  // in the signal handler's list of temporary files
};

}  // namespace hexnode
