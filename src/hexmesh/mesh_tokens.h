// mesh_tokens.h - the text mesh readers' tokenizer: whitespace-separated
// tokens with line numbers, counts checked against the file's size, and
// the corner checks every reader makes. Every failure is an InputError
// naming the file and line ("path:12: what").
#pragma once

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "error.h"

namespace hexnode::mesh_text {

/// Whitespace-separated tokens with line numbers, for error messages.
class Tokens {
public:
    Tokens(const std::string& path) : path_(path), in_(path) {
        if (std::filesystem::is_directory(path)) throw InputError(path + " is a directory, not a mesh file");
        if (!in_) throw InputError("cannot open " + path);
        std::error_code ec;
        size_ = static_cast<long>(std::filesystem::file_size(path, ec));
        if (ec) size_ = -1;  // not a regular file: no size to check counts against
    }
    /// A count of items each taking at least `min_bytes` bytes of text: read,
    /// and checked against what is left of the file before anything is
    /// allocated for it (a 30-byte file saying "POINTS 100000000" is refused).
    long count(const std::string& what, long min_bytes) {
        const long n = integer(what);
        if (n < 0) fail(what + " is negative (" + std::to_string(n) + ")");
        if (size_ >= 0) {
            const long pos = static_cast<long>(in_.tellg());
            const long left = pos < 0 ? 0 : size_ - pos;
            if (n > left / min_bytes + 1)
                fail(what + " is " + std::to_string(n) + ", but only " + std::to_string(left) + " bytes are left in the file");
        }
        return n;
    }
    bool next(std::string& tok) {
        while (!(ss_ >> tok)) {
            std::string line;
            if (!read_line(line)) return false;
            ++line_;
            auto hash = line.find('#');
            if (medit_comments_ && hash != std::string::npos) line = line.substr(0, hash);
            ss_.clear();
            ss_.str(line);
        }
        return true;
    }
    std::string need(const std::string& what) {
        std::string t;
        if (!next(t)) fail("unexpected end of file, expected " + what);
        return t;
    }
    long integer(const std::string& what) {
        std::string t = need(what);
        size_t used = 0;
        long v = 0;
        try {
            v = std::stol(t, &used);
        } catch (...) {
            used = 0;
        }
        if (used != t.size()) {
            const bool digits = t.find_first_not_of("+-0123456789") == std::string::npos && t.find_first_of("0123456789") != std::string::npos;
            fail(digits ? what + ": \"" + t + "\" is too large for an integer" : "expected " + what + ", got \"" + t + "\"");
        }
        return v;
    }
    double real(const std::string& what) {
        std::string t = need(what);
        size_t used = 0;
        double v = 0;
        try {
            v = std::stod(t, &used);
        } catch (...) {
            used = 0;
        }
        if (used != t.size()) fail("expected " + what + ", got \"" + t + "\"");
        if (!std::isfinite(v)) fail(what + " is not a finite number (\"" + t + "\")");
        return v;
    }
    long line() const { return line_; }
    /// The byte offset of the next unread line (for binary data's messages).
    long offset() { return static_cast<long>(in_.tellg()); }
    /// n raw bytes of binary data, which start right after the current
    /// line's end (legacy binary VTK): fails when anything else is left on
    /// that line or the file ends first, naming the byte offset.
    std::string raw(size_t n, const std::string& what) {
        if (const std::string rest = skip_line(); !rest.empty()) fail("\"" + rest + "\" before the binary data of " + what);
        const long at = offset();
        std::string out(n, '\0');
        in_.read(out.data(), static_cast<std::streamsize>(n));
        if (static_cast<size_t>(in_.gcount()) != n)
            fail("the file ends inside the binary data of " + what + " (byte " + std::to_string(at) + ": " + std::to_string(in_.gcount()) + " of " +
                 std::to_string(n) + " bytes)");
        in_.clear();
        return out;
    }
    [[noreturn]] void fail(const std::string& what) const {
        throw InputError(path_ + ":" + std::to_string(line_) + ": " + what);
    }
    std::string skip_line() {
        std::string rest, t;
        while (ss_ >> t) rest += (rest.empty() ? "" : " ") + t;
        return rest;
    }
    bool medit_comments_ = false;

private:
    /// One line, ended by LF, CR LF or a lone CR (old Mac files: a file of
    /// CR-only lines is as many lines, not one); false at the end.
    bool read_line(std::string& line) {
        line.clear();
        std::streambuf* b = in_.rdbuf();
        int c = b->sbumpc();
        if (c == std::char_traits<char>::eof()) return false;
        for (; c != std::char_traits<char>::eof(); c = b->sbumpc()) {
            if (c == '\n') break;
            if (c == '\r') {
                if (b->sgetc() == '\n') b->sbumpc();
                break;
            }
            line.push_back(static_cast<char>(c));
        }
        return true;
    }

    std::string path_;
    std::ifstream in_;
    std::istringstream ss_;
    long line_ = 0;
    long size_ = -1;
};

/// A corner index read as a long, range-checked before any arithmetic or
/// narrowing (4294967301 is not read as 5): 0-based in VTK, 1-based in MEDIT.
inline int corner_index(Tokens& tk, long v, long n_points, bool one_based, const std::string& where) {
    const long lo = one_based ? 1 : 0, hi = one_based ? n_points : n_points - 1;
    if (v < lo || v > hi)
        tk.fail(where + ": corner index " + std::to_string(v) + " is outside " + std::to_string(lo) + ".." + std::to_string(hi));
    return static_cast<int>(one_based ? v - 1 : v);
}

/// Fails unless the corners of hex `cell` (its number in messages) are
/// distinct indices in 0..n_points - 1.
inline void check_corners(Tokens& tk, const std::array<int, 8>& h, long n_points, long cell) {
    for (int i = 0; i < 8; ++i) {
        if (h[i] < 0 || h[i] >= n_points)
            tk.fail("hex " + std::to_string(cell) + ": corner index " + std::to_string(h[i]) + " is outside 0.." +
                    std::to_string(n_points - 1));
        for (int j = 0; j < i; ++j)
            if (h[i] == h[j]) tk.fail("hex " + std::to_string(cell) + ": corner " + std::to_string(h[i]) + " is repeated");
    }
}

}  // namespace hexnode::mesh_text
