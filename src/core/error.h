// error.h - the exceptions the hexnode library throws.
//
// The library never exits and never prints: it throws one of these, and only
// a program's main() turns them into a message and an exit code
// (InputError -> exit code 2). What the user should hear without an error
// (a stale temporary file removed) goes to warn(), which a program routes
// to its standard error.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>
#include <utility>

namespace hexnode {

/// The program's handler of warnings; none set: warnings are dropped.
inline std::function<void(const std::string&)>& warning_handler() {
    static std::function<void(const std::string&)> h;
    return h;
}
/// Set by main() (before any work; not synchronised).
inline void set_warning_handler(std::function<void(const std::string&)> h) { warning_handler() = std::move(h); }
/// Report a warning to the program's handler. Never throws.
inline void warn(const std::string& message) noexcept {
    try {
        if (warning_handler()) warning_handler()(message);
    } catch (...) {
    }
}

/// Input that the called function does not accept: a malformed file, a graph
/// that is not a sphere triangulation, a cycle that is not simple, an absurd
/// bound. The message names the problem and where it is (line, vertex, dart).
class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// A sphere-triangulation invariant does not hold (thrown by
/// Triangulation::validate()): a bug in the library, which main() reports
/// as an internal error (exit code 4). The readers that validate what they
/// read (face lists, graph6, planar code, a glued triangulation) catch it
/// and throw InputError naming the input instead, so bad input stays exit 2.
class ValidationError : public std::logic_error {
public:
    using std::logic_error::logic_error;
};

}  // namespace hexnode
