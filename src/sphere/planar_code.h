// planar_code.h - plantri's planar_code, binary and ascii (plantri -a).
//
// Binary form (plantri's default output): an optional header
// ">>planar_code<<" (or ">>planar_code le<<" / ">>planar_code be<<"), then per
// triangulation: n, and for each vertex 1..n its neighbours in CLOCKWISE
// order, 1-based, each list closed by 0. Entries are one byte; when the first
// byte is 0 the graph uses two-byte entries (n follows in two bytes, byte order
// from the header, little-endian by default).
//
// Ascii form (plantri -a): one line per triangulation, "n list,list,...",
// each list the clockwise neighbours of a vertex written as letters,
// 'a' = vertex 1, 'b' = vertex 2, ... (so n <= 26).
//
// Internally neighbours are counter-clockwise (triangulation.h); these
// functions reverse the order on the way in and out.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "triangulation.h"

namespace hexnode {

/// Streaming reader of binary planar_code. Each next() returns the next
/// triangulation, validated, or nullopt at the end of the stream.
/// Throws InputError naming the graph's ordinal (1-based) and byte offset on
/// a truncated record, an out-of-range neighbour, or a triangulation that
/// fails validate().
class PlanarCodeReader {
public:
    explicit PlanarCodeReader(std::istream& in);
    std::optional<Triangulation> next();
    /// 1-based ordinal of the last triangulation returned.
    long count() const { return count_; }

private:
    std::istream& in_;
    bool big_endian_ = false;
    bool header_checked_ = false;
    long count_ = 0;
    long offset_ = 0;
    int read_entry(bool two_byte);
};

/// Append the binary planar_code of t (no header) to out. n <= 255 uses
/// one-byte entries, larger n two-byte little-endian ones.
void append_planar_code(const Triangulation& t, std::string& out);
inline const char* planar_code_header() { return ">>planar_code<<"; }

/// plantri -a line for t (no newline). Throws InputError if n > 26.
std::string to_planar_ascii(const Triangulation& t);
/// Parse one plantri -a line. Throws InputError naming the column.
Triangulation from_planar_ascii(const std::string& line);

}  // namespace hexnode
