// error.h - the exceptions the hexnode library throws.
//
// The library never exits and never prints: it throws one of these, and only
// a program's main() turns them into a message and an exit code
// (InputError -> exit code 2).
#pragma once

#include <stdexcept>
#include <string>

namespace hexnode {

/// Input that the called function does not accept: a malformed file, a graph
/// that is not a sphere triangulation, a cycle that is not simple, an absurd
/// bound. The message names the problem and where it is (line, vertex, dart).
class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// A sphere-triangulation invariant does not hold (thrown by validate()).
/// Derives from InputError because invalid triangulations usually come from
/// input; inside the library it signals a bug.
class ValidationError : public InputError {
public:
    using InputError::InputError;
};

}  // namespace hexnode
