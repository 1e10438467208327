#include "reference.h"

#include <algorithm>
#include <atomic>

namespace verify {

namespace {
std::atomic<bool> reference_on{false};

std::string S(long x) { return std::to_string(x); }

/// The index of w in the list l, or -1 (the first, if listed twice).
int index_of(Rotation::List l, int w) {
    for (size_t i = 0; i < l.size(); ++i)
        if (l[i] == w) return static_cast<int>(i);
    return -1;
}

/// The entry i steps from entry j of l, in direction dir (+1 ccw, -1 cw).
int step(Rotation::List l, int j, int i, int dir) {
    const int d = static_cast<int>(l.size());
    return l[((j + dir * i) % d + d) % d];
}

/// The vertices reached from `from` through vertices with allowed[v], by
/// breadth-first search over the lists: reached[v] is 1 for each.
std::vector<char> flood(const Rotation& r, const std::vector<int>& from, const std::vector<char>& allowed) {
    std::vector<char> reached(r.size(), 0);
    std::vector<int> queue;
    for (int v : from)
        if (allowed[v] && !reached[v]) reached[v] = 1, queue.push_back(v);
    for (size_t q = 0; q < queue.size(); ++q)
        for (int w : r[queue[q]])
            if (allowed[w] && !reached[w]) reached[w] = 1, queue.push_back(w);
    return reached;
}

/// The breadth-first code from root (v0, entry i0) in direction dir: the
/// vertices numbered 1, 2, ... as first met, each vertex's list read from
/// the dart by which it was met, each list ended by 0. n + darts entries.
std::vector<uint8_t> bfs_code(const Rotation& r, int v0, int i0, int dir) {
    const int n = static_cast<int>(r.size());
    std::vector<int> num(n, 0), order{v0}, start{i0};
    num[v0] = 1;
    std::vector<uint8_t> code;
    for (size_t q = 0; q < order.size(); ++q) {
        const int v = order[q];
        const Rotation::List l = r[v];
        for (size_t t = 0; t < l.size(); ++t) {
            const int w = step(l, start[q], static_cast<int>(t), dir);
            if (num[w] == 0) {
                order.push_back(w), start.push_back(index_of(r[w], v));
                num[w] = static_cast<int>(order.size());
            }
            code.push_back(static_cast<uint8_t>(num[w]));
        }
        code.push_back(0);
    }
    return code;
}

/// The key of root (v, entry i) in direction dir: the degrees of v's
/// neighbours, read from entry i on in that direction.
std::vector<int> root_key(const Rotation& r, int v, int i, int dir) {
    std::vector<int> key;
    for (size_t t = 0; t < r[v].size(); ++t) key.push_back(static_cast<int>(r[step(r[v], i, static_cast<int>(t), dir)].size()));
    return key;
}

/// The roots of each orientation o (0 ccw, 1 cw): the darts (v, i) at
/// vertices of least degree whose key, in that orientation, is the least;
/// key[o] is that key.
void least_roots(const Rotation& r, std::vector<int> key[2], std::vector<std::pair<int, int>> roots[2]) {
    size_t d = r[0].size();
    for (size_t v = 0; v < r.size(); ++v) d = std::min(d, r[v].size());
    for (int o = 0; o < 2; ++o) {
        key[o].clear(), roots[o].clear();
        for (size_t v = 0; v < r.size(); ++v) {
            if (r[v].size() != d) continue;
            for (size_t i = 0; i < d; ++i) {
                const std::vector<int> k = root_key(r, static_cast<int>(v), static_cast<int>(i), o ? -1 : 1);
                if (roots[o].empty() || k < key[o]) key[o] = k, roots[o].clear();
                if (k == key[o]) roots[o].emplace_back(static_cast<int>(v), static_cast<int>(i));
            }
        }
    }
}
}  // namespace

void use_reference(bool on) { reference_on = on; }
bool reference() { return reference_on.load(std::memory_order_relaxed); }

namespace plain {

std::string decode_planar_code(std::string_view b, Rotation& out) {
    out.clear();
    if (b.empty()) return "empty planar code";
    const int n = static_cast<unsigned char>(b[0]);
    if (n < 4) return "planar code with n = " + S(n);
    auto fail = [&out](std::string e) {
        out.clear();
        return e;
    };
    size_t p = 1;
    for (int v = 0; v < n; ++v) {
        std::vector<int> list;  // clockwise, 1-based, as stored
        for (; p < b.size() && b[p] != 0; ++p) {
            const int w = static_cast<unsigned char>(b[p]);
            if (w > n) return fail("planar code: neighbour " + S(w) + " of vertex " + S(v + 1) + " > n = " + S(n));
            list.push_back(w);
        }
        if (p >= b.size()) return fail("planar code truncated at vertex " + S(v + 1));
        if (list.size() >= Rotation::kNoPosition)
            return fail("planar code: vertex " + S(v + 1) + " has degree " + S(static_cast<long>(list.size())) + " >= 255");
        out.add_vertex();
        for (size_t i = list.size(); i-- > 0;) out.push_back(list[i] - 1);  // counter-clockwise, 0-based
        ++p;                                                                // the list's 0
    }
    if (p != b.size()) return fail("planar code has " + S(static_cast<long>(b.size() - p)) + " trailing bytes");
    return {};
}

std::string decode_breadth_first(std::string_view b, Rotation& out) {
    out.clear();
    if (b.empty()) return "empty record code";
    const int n = static_cast<unsigned char>(b[0]);
    if (n < 4 || n > 254) return "record code with n = " + S(n);
    if (static_cast<unsigned char>(b.back()) != 255) return "record code truncated (its last byte is not a list end)";
    auto fail = [&out](std::string e) {
        out.clear();
        return e;
    };
    std::vector<int> by(n, -1);  // by[w]: the vertex whose list met w first (w's list starts there)
    size_t p = 1;
    int seen = 1;  // vertices labelled so far
    for (int q = 0; q < n; ++q) {
        if (q >= seen) return fail("record code: vertex " + S(q) + " is not reached before its list");
        if (p >= b.size()) return fail("record code truncated at vertex " + S(q));
        out.add_vertex();
        int degree = 0;
        if (q > 0) out.push_back(by[q]), ++degree;
        for (; static_cast<unsigned char>(b[p]) != 255; ++p, ++degree) {
            const int x = static_cast<unsigned char>(b[p]);
            if (x == 0 && seen >= n) return fail("record code: vertex " + S(q) + " meets a new vertex beyond n = " + S(n));
            if (x > seen) return fail("record code: vertex " + S(q) + " refers " + S(x) + " back, past vertex 0");
            const int w = x == 0 ? seen++ : seen - x;
            if (x == 0) by[w] = q;
            out.push_back(w);
        }
        ++p;  // the list's 255
        if (degree >= Rotation::kNoPosition) return fail("record code: vertex " + S(q) + " has degree " + S(degree) + " >= 255");
    }
    if (p != b.size()) return fail("record code has " + S(static_cast<long>(b.size() - p)) + " trailing bytes");
    return {};
}

std::string check_sphere(const Rotation& r) {
    const int n = static_cast<int>(r.size());
    if (n < 4) return "fewer than 4 vertices";
    if (n > 255) return S(n) + " vertices (at most 255)";
    for (int v = 0; v < n; ++v) {
        const long d = static_cast<long>(r[v].size());
        if (d < 3) return "vertex " + S(v) + " has degree " + S(d) + " < 3";
        if (d >= n) return "vertex " + S(v) + " has degree " + S(d) + " >= n = " + S(n) + ": an edge is doubled";
    }
    // The face rule at every dart v->w (sphere.cpp, check_sphere, says why
    // it makes every face a triangle and every link a cycle): the neighbour
    // before v around w is the neighbour after w around v.
    for (int v = 0; v < n; ++v) {
        const Rotation::List l = r[v];
        for (int i = 0; i < static_cast<int>(l.size()); ++i) {
            const int w = l[i], x = step(l, i, 1, +1);
            if (w < 0 || w >= n) return "vertex " + S(v) + " lists " + S(w) + ", out of range";
            if (w == v) return "loop at vertex " + S(v);
            if (std::count(l.begin(), l.end(), w) > 1) return "double edge " + S(v) + "-" + S(w);
            const int j = index_of(r[w], v);
            if (j < 0) return "edge " + S(v) + "-" + S(w) + " is not listed at " + S(w);
            if (step(r[w], j, -1, +1) != x)
                return "the face left of " + S(v) + "->" + S(w) + " is not the triangle " + S(v) + ", " + S(w) + ", " + S(x);
        }
    }
    const std::vector<char> reached = flood(r, {0}, std::vector<char>(n, 1));
    if (std::count(reached.begin(), reached.end(), 1) != n) return "not connected";
    const long e = r.darts() / 2, f = r.darts() / 3;
    if (n - e + f != 2) return "Euler characteristic " + S(n - e + f);
    return {};
}

std::string cycle_sides(const Rotation& r, const std::vector<int>& c, std::vector<int>& side) {
    const int n = static_cast<int>(r.size()), k = static_cast<int>(c.size());
    side.assign(n, -1);
    if (k < 3) return "cycle of length " + S(k);
    std::vector<char> off(n, 1);  // off the cycle
    for (int v : c) {
        if (v < 0 || v >= n) return "cycle vertex " + S(v) + " out of range";
        if (!off[v]) return "cycle vertex " + S(v) + " repeated";
        off[v] = 0;
    }
    for (int i = 0; i < k; ++i)
        if (index_of(r[c[i]], c[(i + 1) % k]) < 0) return "cycle edge " + S(c[i]) + "-" + S(c[(i + 1) % k]) + " missing";
    // Around each cycle vertex, counter-clockwise from the next cycle
    // vertex: the neighbours before the previous one lie left, the rest right.
    std::vector<int> seeds[2];
    for (int i = 0; i < k; ++i) {
        const Rotation::List l = r[c[i]];
        const int from = index_of(l, c[(i + 1) % k]), prev = c[(i + k - 1) % k];
        for (int t = 1, s = 0; t < static_cast<int>(l.size()); ++t) {
            const int w = step(l, from, t, +1);
            if (w == prev) s = 1;
            else if (off[w]) seeds[s].push_back(w);
        }
    }
    const std::vector<char> left = flood(r, seeds[0], off), right = flood(r, seeds[1], off);
    for (int v = 0; v < n; ++v) {
        if (left[v] && right[v]) return "the cycle does not separate";
        side[v] = !off[v] ? 0 : left[v] ? 1 : right[v] ? 2 : -1;
    }
    return {};
}

std::string split_sides(const Rotation& r, const std::vector<int>& c, int& left, int& right) {
    std::vector<int> side;
    std::string e = cycle_sides(r, c, side);
    left = static_cast<int>(std::count(side.begin(), side.end(), 1));
    right = static_cast<int>(std::count(side.begin(), side.end(), 2));
    if (e.empty() && left + right + static_cast<int>(c.size()) != static_cast<int>(r.size())) e = "the cycle does not separate";
    return e;
}

void canonical_code(const Rotation& r, std::vector<uint8_t>& code) {
    std::vector<int> key[2];
    std::vector<std::pair<int, int>> roots[2];
    least_roots(r, key, roots);
    code.clear();
    for (int o = 0; o < 2; ++o) {
        if (key[o] != std::min(key[0], key[1])) continue;
        for (auto [v, i] : roots[o]) {
            std::vector<uint8_t> c = bfs_code(r, v, i, o ? -1 : 1);
            if (code.empty() || c < code) code = std::move(c);
        }
    }
}

void symmetry(const Rotation& r, long& aut, bool& chiral, std::vector<uint8_t>* code) {
    std::vector<int> key[2];
    std::vector<std::pair<int, int>> roots[2];
    least_roots(r, key, roots);
    std::vector<uint8_t> best[2];
    long count[2] = {0, 0};
    for (int o = 0; o < 2; ++o)
        for (auto [v, i] : roots[o]) {
            std::vector<uint8_t> c = bfs_code(r, v, i, o ? -1 : 1);
            if (best[o].empty() || c < best[o]) best[o] = std::move(c), count[o] = 1;
            else if (c == best[o]) ++count[o];
        }
    chiral = key[0] != key[1] || best[0] != best[1];
    aut = chiral ? count[0] : count[0] + count[1];
    if (code) *code = key[0] != key[1] ? best[key[0] < key[1] ? 0 : 1] : std::min(best[0], best[1]);
}

std::string check_least_root(const Rotation& r) {
    // The rotation is labelled breadth-first from dart (0, 0), so its own
    // code (its lists, 1-based, each ended by 0) is that root's code. It is
    // the canonical code exactly when that root is one that counts (least
    // degree, least key over both orientations) and no other root that
    // counts gives a smaller code.
    const size_t d = r[0].size();
    for (size_t v = 1; v < r.size(); ++v)
        if (r[v].size() < d) return "vertex " + S(static_cast<long>(v)) + " has a smaller degree than the root, vertex 0";
    std::vector<uint8_t> own;
    for (size_t q = 0; q < r.size(); ++q) {
        for (int w : r[q]) own.push_back(static_cast<uint8_t>(w + 1));
        own.push_back(0);
    }
    const std::vector<int> least = root_key(r, 0, 0, +1);
    for (int v = 0; v < static_cast<int>(r.size()); ++v) {
        if (r[v].size() != d) continue;
        for (int i = 0; i < static_cast<int>(d); ++i)
            for (int dir : {+1, -1}) {
                if (v == 0 && i == 0 && dir > 0) continue;  // the root itself
                const std::vector<int> key = root_key(r, v, i, dir);
                if (key < least || (key == least && bfs_code(r, v, i, dir) < own))
                    return "the root " + S(v) + "->" + S(r[v][i]) + (dir > 0 ? "" : " (mirrored)") +
                           " gives a smaller code than vertex 0's (not the canonical labelling)";
            }
    }
    return {};
}

}  // namespace plain
}  // namespace verify
