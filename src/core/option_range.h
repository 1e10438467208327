// option_range.h - an option's accepted range, written once.
//
// Each library declares the ranges of its options beside its options
// struct (kDecomposeRings in decomposition.h, ...). The library checks an
// options struct against them and throws InputError naming the field
// ("DecomposeOptions::rings = 20 outside 1..16"); the command line hands
// the same bounds to CLI11 (enumerate/commands.h, in_range), which checks
// them first, names the flag and shows the range in --help. So a range is
// stated in one place, and a library message never names a flag.
#pragma once

#include <sstream>
#include <string>

#include "error.h"

namespace hexnode {

template <class T>
struct OptionRange {
    const char* name;  ///< the field, as the messages name it: "DecomposeOptions::rings"
    T lo, hi;          ///< the accepted values: lo <= x <= hi

    /// Whether x is accepted (a NaN never is). Cost O(1).
    constexpr bool contains(T x) const { return x >= lo && x <= hi; }
    /// Throws InputError("<name> = <x> outside <lo>..<hi><note>") unless
    /// contains(x); `note` says more ("", " (0: none)"). Cost O(1).
    void check(T x, const char* note = "") const {
        if (contains(x)) return;
        std::ostringstream s;
        s << name << " = " << x << " outside " << lo << ".." << hi << note;
        throw InputError(s.str());
    }
};

}  // namespace hexnode
