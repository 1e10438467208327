#include "planar_code.h"

#include <algorithm>
#include <cctype>
#include <istream>

#include "error.h"

namespace hexnode {

PlanarCodeReader::PlanarCodeReader(std::istream& in) : in_(in) {}

int PlanarCodeReader::read_entry(bool two_byte) {
    int a = in_.get();
    if (a == EOF) return -1;
    ++offset_;
    if (!two_byte) return a;
    int b = in_.get();
    if (b == EOF) return -1;
    ++offset_;
    return big_endian_ ? (a << 8) | b : a | (b << 8);
}

std::optional<Triangulation> PlanarCodeReader::next() {
    if (!header_checked_) {
        header_checked_ = true;
        if (in_.peek() == '>') {
            std::string h;
            for (int c; (c = in_.get()) != EOF;) {
                ++offset_;
                h += static_cast<char>(c);
                if (h.size() >= 2 && h.compare(h.size() - 2, 2, "<<") == 0) break;
                if (h.size() > 32) break;
            }
            if (h == ">>planar_code<<" || h == ">>planar_code le<<") big_endian_ = false;
            else if (h == ">>planar_code be<<") big_endian_ = true;
            else throw InputError("planar_code: unknown header \"" + h.substr(0, 32) + "\"");
        }
    }
    const long start = offset_;
    int n = read_entry(false);
    if (n < 0) return std::nullopt;
    bool two = false;
    const std::string where = [&] {
        return "planar_code graph " + std::to_string(count_ + 1) + " (byte " + std::to_string(start) + ")";
    }();
    if (n == 0) {
        two = true;
        n = read_entry(true);
        if (n < 0) throw InputError(where + ": truncated after the two-byte marker");
    }
    if (n == 0) throw InputError(where + ": a graph with 0 vertices");
    std::vector<std::vector<int>> ccw(n);
    for (int v = 0; v < n; ++v) {
        for (;;) {
            int w = read_entry(two);
            if (w < 0)
                throw InputError(where + ": truncated in the neighbour list of vertex " + std::to_string(v + 1));
            if (w == 0) break;
            if (w > n)
                throw InputError(where + ": vertex " + std::to_string(v + 1) + " lists neighbour " +
                                 std::to_string(w) + " but n = " + std::to_string(n));
            ccw[v].push_back(w - 1);
            if (static_cast<int>(ccw[v].size()) > n)
                throw InputError(where + ": vertex " + std::to_string(v + 1) + " has more than n neighbours");
        }
        std::reverse(ccw[v].begin(), ccw[v].end());  // clockwise -> counter-clockwise
    }
    ++count_;
    try {
        Triangulation t = Triangulation::from_rotation(ccw);
        t.validate();
        return t;
    } catch (const InputError& e) {
        throw InputError(where + ": " + e.what() + " (vertices numbered from 0 here, from 1 in the file)");
    } catch (const ValidationError& e) {
        throw InputError(where + ": " + e.what() + " (vertices numbered from 0 here, from 1 in the file)");
    }
}

void append_planar_code(const Triangulation& t, std::string& out) {
    const int n = t.n();
    auto put = [&](int x) {
        if (n <= 255) {
            out += static_cast<char>(x);
        } else {
            out += static_cast<char>(x & 0xff);
            out += static_cast<char>(x >> 8);
        }
    };
    if (n > 255) out += '\0';
    put(n);
    for (int v = 0; v < n; ++v) {
        auto nb = t.neighbours(v);
        for (auto it = nb.rbegin(); it != nb.rend(); ++it) put(*it + 1);
        put(0);
    }
}

std::string to_planar_ascii(const Triangulation& t) {
    if (t.n() > 26) throw InputError("plantri ascii form needs n <= 26, this triangulation has n = " + std::to_string(t.n()));
    std::string s = std::to_string(t.n()) + " ";
    for (int v = 0; v < t.n(); ++v) {
        if (v) s += ',';
        auto nb = t.neighbours(v);
        for (auto it = nb.rbegin(); it != nb.rend(); ++it) s += static_cast<char>('a' + *it);
    }
    return s;
}

Triangulation from_planar_ascii(const std::string& line) {
    size_t i = 0;
    auto fail = [&](const std::string& what) {
        throw InputError("plantri ascii \"" + line.substr(0, 60) + (line.size() > 60 ? "..." : "") +
                         "\": " + what + " at column " + std::to_string(i + 1));
    };
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    long n = 0;
    if (i >= line.size() || !std::isdigit(static_cast<unsigned char>(line[i]))) fail("expected the vertex count");
    while (i < line.size() && std::isdigit(static_cast<unsigned char>(line[i]))) {
        n = n * 10 + (line[i++] - '0');
        if (n > 26) fail("the ascii form holds at most 26 vertices");
    }
    if (n < 1) fail("vertex count must be positive");
    if (i >= line.size() || line[i] != ' ') fail("expected a space after the vertex count");
    ++i;
    std::vector<std::vector<int>> ccw(n);
    int v = 0;
    for (; i < line.size(); ++i) {
        char c = line[i];
        if (c == ',') {
            if (++v >= n) fail("more than n neighbour lists");
        } else if (c >= 'a' && c < 'a' + n) {
            ccw[v].push_back(c - 'a');
        } else if (std::isspace(static_cast<unsigned char>(c))) {
            break;
        } else {
            fail(std::string("unexpected character '") + c + "'");
        }
    }
    for (; i < line.size(); ++i)
        if (!std::isspace(static_cast<unsigned char>(line[i]))) fail("unexpected text after the lists");
    if (v != n - 1) fail("expected " + std::to_string(n) + " neighbour lists, found " + std::to_string(v + 1));
    for (auto& l : ccw) std::reverse(l.begin(), l.end());
    try {
        Triangulation t = Triangulation::from_rotation(ccw);
        t.validate();
        return t;
    } catch (const InputError& e) {
        throw InputError(std::string("plantri ascii: ") + e.what() + " (vertex 0 is 'a')");
    } catch (const ValidationError& e) {
        throw InputError(std::string("plantri ascii: ") + e.what() + " (vertex 0 is 'a')");
    }
}

}  // namespace hexnode
