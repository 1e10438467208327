#include "sphere.h"

#include <algorithm>
#include <cstdint>
#include <map>
#include <set>

namespace verify {

namespace {
std::string S(long x) { return std::to_string(x); }

int index_of(const std::vector<int>& l, int w) {
    for (size_t i = 0; i < l.size(); ++i)
        if (l[i] == w) return static_cast<int>(i);
    return -1;
}

/// at[v * n + w] = the index of w in r[v], or -1: the rotation's positions
/// for O(1) lookups (n^2 entries, rebuilt per triangulation). Precondition:
/// none (a neighbour out of range is left out).
void positions(const Rotation& r, std::vector<int>& at) {
    const int n = static_cast<int>(r.size());
    at.assign(static_cast<size_t>(n) * n, -1);
    for (int v = 0; v < n; ++v)
        for (size_t i = 0; i < r[v].size(); ++i)
            if (r[v][i] >= 0 && r[v][i] < n) at[static_cast<size_t>(v) * n + r[v][i]] = static_cast<int>(i);
}

/// BFS code from root (v, i) in orientation dir (+1 ccw, -1 cw), bounded by
/// `best` (stops early when larger). Returns -1 smaller, 0 equal, 1 larger
/// (then `code` is partial). `at` is positions(r); r is a valid
/// triangulation (check_sphere), so every code has n + darts entries.
int bfs_code(const Rotation& r, const std::vector<int>& at, int v0, int i0, int dir, std::vector<uint8_t>& code,
             const std::vector<uint8_t>* best) {
    const int n = static_cast<int>(r.size());
    // Scratch kept between calls (this runs once per root and orientation),
    // used through plain pointers: a thread_local is looked up per access.
    thread_local std::vector<int> num_s, order_s, start_s;
    num_s.assign(n, 0);
    order_s.resize(n);
    start_s.resize(n);
    int *num = num_s.data(), *order = order_s.data(), *start = start_s.data();
    size_t len = static_cast<size_t>(n);
    for (auto& l : r) len += l.size();
    code.resize(len);
    uint8_t* out = code.data();
    const uint8_t* b = best ? best->data() : nullptr;
    if (best && best->size() != len) b = nullptr;  // not a code of this map: no bound
    bool less = b == nullptr;
    int seen = 1;
    order[0] = v0;
    start[0] = i0;
    num[v0] = 1;
    size_t p = 0;
    for (int q = 0; q < seen; ++q) {
        const int v = order[q], d = static_cast<int>(r[v].size());
        const int* rv = r[v].data();
        for (int t = 0, j = start[q]; t < d; ++t, j = dir > 0 ? (j + 1 == d ? 0 : j + 1) : (j == 0 ? d - 1 : j - 1)) {
            const int w = rv[j];
            if (!num[w]) {
                order[seen] = w;
                start[seen] = at[static_cast<size_t>(w) * n + v];
                num[w] = ++seen;
            }
            out[p] = static_cast<uint8_t>(num[w]);
            if (!less) {
                if (out[p] > b[p]) return 1;
                if (out[p] < b[p]) less = true;
            }
            ++p;
        }
        out[p] = 0;
        if (!less && b[p] != 0) less = true;
        ++p;
    }
    code.resize(p);  // n + darts for a connected map
    return less ? -1 : 0;
}
}  // namespace

std::string decode_planar_code(std::string_view b, Rotation& out) {
    if (b.empty()) return "empty planar code";
    const int n = static_cast<unsigned char>(b[0]);
    if (n < 4) return "planar code with n = " + S(n);
    out.resize(n);  // the lists keep their storage when out is reused
    size_t p = 1;
    for (int v = 0; v < n; ++v) {
        out[v].clear();
        for (;;) {
            if (p >= b.size()) return "planar code truncated at vertex " + S(v + 1);
            int w = static_cast<unsigned char>(b[p++]);
            if (w == 0) break;
            if (w > n) return "planar code: neighbour " + S(w) + " of vertex " + S(v + 1) + " > n = " + S(n);
            out[v].push_back(w - 1);
        }
        std::reverse(out[v].begin(), out[v].end());  // clockwise -> counter-clockwise
    }
    if (p != b.size()) return "planar code has " + S(static_cast<long>(b.size() - p)) + " trailing bytes";
    return "";
}

std::string check_sphere(const Rotation& r) {
    const int n = static_cast<int>(r.size());
    if (n < 4) return "fewer than 4 vertices";
    long darts = 0;
    for (int v = 0; v < n; ++v) {
        if (r[v].size() < 3) return "vertex " + S(v) + " has degree " + S(static_cast<long>(r[v].size())) + " < 3";
        for (int w : r[v]) {
            if (w < 0 || w >= n) return "vertex " + S(v) + " lists " + S(w) + ", out of range";
            if (w == v) return "loop at vertex " + S(v);
        }
        darts += static_cast<long>(r[v].size());
    }
    thread_local std::vector<int> at_s;  // at[v * n + w]: the index of w in r[v], or -1
    positions(r, at_s);
    const int* at = at_s.data();  // plain pointers below: a thread_local is looked up per access
    auto pos = [at, n](int v, int w) { return at[static_cast<size_t>(v) * n + w]; };
    for (int v = 0; v < n; ++v)
        for (size_t i = 0; i < r[v].size(); ++i) {
            const int w = r[v][i];
            if (pos(v, w) != static_cast<int>(i)) return "double edge " + S(v) + "-" + S(w);  // listed again later
            if (pos(w, v) < 0) return "edge " + S(v) + "-" + S(w) + " is not listed at " + S(w);
        }
    // Faces: the face left of v->w continues w->x, x preceding v around w.
    // Each face is walked once, from its first dart not yet walked (dart
    // (v, i) is number first[v] + i).
    thread_local std::vector<int> first_s;
    thread_local std::vector<char> walked_s;
    first_s.assign(n + 1, 0);
    int* first = first_s.data();
    for (int v = 0; v < n; ++v) first[v + 1] = first[v] + static_cast<int>(r[v].size());
    walked_s.assign(darts, 0);
    char* walked = walked_s.data();
    for (int v = 0; v < n; ++v) {
        const int d = static_cast<int>(r[v].size());
        for (int i = 0; i < d; ++i) {
            // Link: consecutive neighbours adjacent.
            if (pos(r[v][i], r[v][i + 1 == d ? 0 : i + 1]) < 0) return "the link of " + S(v) + " is not a cycle";
            if (walked[first[v] + i]) continue;
            int a = v, b = r[v][i], j = i;
            int len = 0;
            do {
                walked[first[a] + j] = 1;
                j = pos(b, a);
                j = j == 0 ? static_cast<int>(r[b].size()) - 1 : j - 1;
                a = b;
                b = r[a][j];
                ++len;
            } while (!(a == v && b == r[v][i]) && len <= darts);
            if (len != 3) return "the face left of " + S(v) + "->" + S(r[v][i]) + " has " + S(len) + " sides";
        }
    }
    thread_local std::vector<int> stack_s, seen_s;
    std::vector<int>& stack = stack_s;
    stack.assign(1, 0);
    seen_s.assign(n, 0);
    int* seen = seen_s.data();
    seen[0] = 1;
    int reached = 1;
    while (!stack.empty()) {
        int v = stack.back();
        stack.pop_back();
        for (int w : r[v])
            if (!seen[w]) seen[w] = 1, ++reached, stack.push_back(w);
    }
    if (reached != n) return "not connected";
    const long e = darts / 2, f = darts / 3;
    if (n - e + f != 2) return "Euler characteristic " + S(n - e + f);
    return "";
}

int max_degree(const Rotation& r) {
    size_t m = 0;
    for (auto& l : r) m = std::max(m, l.size());
    return static_cast<int>(m);
}

std::string signature(const Rotation& r) {
    std::vector<int> c(std::max(3, max_degree(r) - 2), 0);
    for (auto& l : r) ++c[l.size() - 3];
    std::string s = "(";
    for (size_t i = 0; i < c.size(); ++i) {
        if (i) s += ',';
        s += S(c[i]);
    }
    return s + ")";
}

std::string type_class(const Rotation& r) {
    std::vector<size_t> odd;
    for (auto& l : r)
        if (l.size() != 4) odd.push_back(l.size());
    if (odd.empty()) return "regular";
    if (odd.size() >= 3) return "node";
    if (odd.size() == 2 && odd[0] == odd[1]) return "curve";
    return "anomaly";
}

std::string graph6(const Rotation& r) {
    const int n = static_cast<int>(r.size());
    std::string s;
    if (n < 63) s += static_cast<char>(63 + n);
    else s += {static_cast<char>(126), static_cast<char>(63 + (n >> 12 & 63)), static_cast<char>(63 + (n >> 6 & 63)),
               static_cast<char>(63 + (n & 63))};
    int acc = 0, bits = 0;
    for (int j = 1; j < n; ++j)
        for (int i = 0; i < j; ++i) {
            acc = acc << 1 | (index_of(r[i], j) >= 0);
            if (++bits == 6) s += static_cast<char>(63 + acc), acc = bits = 0;
        }
    if (bits) s += static_cast<char>(63 + (acc << (6 - bits)));
    return s;
}

namespace {
/// side[v] = 0 on the cycle c, 1 left of it, 2 right of it; "" or the
/// problem (not a simple cycle of r, or it does not separate). pos[v] = the
/// index of v in c, or -1.
std::string label_sides(const Rotation& r, const std::vector<int>& c, std::vector<int>& pos, std::vector<int>& side) {
    const int n = static_cast<int>(r.size()), k = static_cast<int>(c.size());
    if (k < 3) return "cycle of length " + S(k);
    pos.assign(n, -1);
    side.assign(n, -1);
    for (int i = 0; i < k; ++i) {
        if (c[i] < 0 || c[i] >= n) return "cycle vertex " + S(c[i]) + " out of range";
        if (pos[c[i]] >= 0) return "cycle vertex " + S(c[i]) + " repeated";
        pos[c[i]] = i;
        side[c[i]] = 0;
    }
    for (int i = 0; i < k; ++i)
        if (index_of(r[c[i]], c[(i + 1) % k]) < 0) return "cycle edge " + S(c[i]) + "-" + S(c[(i + 1) % k]) + " missing";
    // Wedges: left of the cycle at c_i runs ccw from c_{i+1} to c_{i-1}.
    thread_local std::vector<int> stack;
    stack.clear();
    auto wedge = [&](int v, int from, int to, int s) {
        const int d = static_cast<int>(r[v].size());
        for (int j = (index_of(r[v], from) + 1) % d; r[v][j] != to; j = (j + 1) % d)
            if (side[r[v][j]] == -1) side[r[v][j]] = s, stack.push_back(r[v][j]);
    };
    for (int i = 0; i < k; ++i) {
        wedge(c[i], c[(i + 1) % k], c[(i + k - 1) % k], 1);
        wedge(c[i], c[(i + k - 1) % k], c[(i + 1) % k], 2);
    }
    while (!stack.empty()) {
        int v = stack.back();
        stack.pop_back();
        for (int w : r[v]) {
            if (side[w] == -1) side[w] = side[v], stack.push_back(w);
            else if (side[w] > 0 && side[w] != side[v]) return "the cycle does not separate";
        }
    }
    return "";
}
}  // namespace

std::string split_sides(const Rotation& r, const std::vector<int>& c, int& left, int& right) {
    thread_local std::vector<int> pos, side;
    std::string e = label_sides(r, c, pos, side);
    left = right = 0;
    for (int s : side) left += s == 1, right += s == 2;
    if (e.empty() && left + right + static_cast<int>(c.size()) != static_cast<int>(r.size())) e = "the cycle does not separate";
    return e;
}

std::string split(const Rotation& r, const std::vector<int>& c, Rotation& left, Rotation& right) {
    const int n = static_cast<int>(r.size()), k = static_cast<int>(c.size());
    std::vector<int> pos, side;
    if (std::string e = label_sides(r, c, pos, side); !e.empty()) return e;
    for (int s = 1; s <= 2; ++s) {
        Rotation& out = s == 1 ? left : right;
        std::vector<int> map(n, -1);
        int m = 0;
        for (int v = 0; v < n; ++v)
            if (side[v] == 0 || side[v] == s) map[v] = m++;
        const int apex = m;
        out.resize(m + 1);  // the lists keep their storage when out is reused
        for (auto& l : out) l.clear();
        for (int v = 0; v < n; ++v) {
            if (map[v] < 0) continue;
            if (side[v] == s) {
                for (int w : r[v]) out[map[v]].push_back(map[w]);
                continue;
            }
            const int i = pos[v], nx = c[(i + 1) % k], pv = c[(i + k - 1) % k];
            const int from = s == 1 ? nx : pv, to = s == 1 ? pv : nx;
            const int d = static_cast<int>(r[v].size());
            for (int j = index_of(r[v], from);; j = (j + 1) % d) {
                out[map[v]].push_back(map[r[v][j]]);
                if (r[v][j] == to) break;
            }
            out[map[v]].push_back(apex);
        }
        for (int i = 0; i < k; ++i) out[apex].push_back(map[c[s == 1 ? k - 1 - i : i]]);
    }
    return "";
}

std::string relabel(const Rotation& r, const std::vector<int>& map, Rotation& out) {
    const int n = static_cast<int>(r.size());
    if (static_cast<int>(map.size()) != n) return "vertex map has " + S(static_cast<long>(map.size())) + " entries for " + S(n) + " vertices";
    std::vector<int> used(n, 0);
    for (int v = 0; v < n; ++v) {
        if (map[v] < 0 || map[v] >= n || used[map[v]]++) return "vertex map is not a permutation (entry " + S(v) + ")";
    }
    out.resize(n);
    for (auto& l : out) l.clear();
    for (int v = 0; v < n; ++v)
        for (int w : r[v]) out[map[v]].push_back(map[w]);
    return "";
}

bool same_map_up_to_reversal(const Rotation& a, const Rotation& b) {
    if (a.size() != b.size()) return false;
    // dir = +1: a[v] is a cyclic rotation of b[v]; dir = -1: of b[v] reversed.
    auto matches = [&](int dir) {
        for (size_t v = 0; v < a.size(); ++v) {
            const auto &x = a[v], &y = b[v];
            const int d = static_cast<int>(x.size());
            if (static_cast<int>(y.size()) != d) return false;
            const int s = index_of(x, y[0]);
            if (s < 0) return false;
            for (int i = 1; i < d; ++i)
                if (x[((s + dir * i) % d + d) % d] != y[i]) return false;
        }
        return true;
    };
    return matches(1) || matches(-1);
}

/// The least BFS codes of r, best[0] over counter-clockwise roots and
/// best[1] over clockwise ones, and how many roots attain each. The roots
/// tried in orientation dir are the darts (v, i) such that v has the least
/// degree and the degrees of v's neighbours, read from r[v][i] in direction
/// dir, form the least sequence. An isomorphism maps these roots onto the
/// other map's (a reflection swaps the two orientations' sets), so the
/// least codes are invariants; and since a code determines the map from its
/// root, the roots attaining best[o] are one orbit of the automorphisms
/// that keep the orientation: count[o] = their number. (Before this
/// filter, every dart at a vertex of least degree was tried: a code from a
/// vertex of degree d begins 2, 3, ..., d + 1, 0, so a larger degree loses
/// at entry d; the filter is what makes it fast, not what makes it right.)
void least_codes(const Rotation& r, std::vector<uint8_t> best[2], long count[2]) {
    const int n = static_cast<int>(r.size());
    size_t dmin = r.empty() ? 0 : r[0].size();
    for (auto& l : r) dmin = std::min(dmin, l.size());
    const int d = static_cast<int>(dmin);
    thread_local std::vector<int> at;
    thread_local std::vector<uint8_t> cur;
    thread_local std::vector<std::pair<int, int>> roots;
    positions(r, at);
    // A root's key: the degrees of its d neighbours in order, one byte each,
    // the first the most significant, so that comparing keys as numbers is
    // comparing the sequences. d <= 5 in a sphere triangulation (Euler's
    // formula: some degree is at most 5) and degrees < n <= 255 fit; for a
    // larger d (no sphere) every dart at a vertex of degree d is a root,
    // which still gives an isomorphism invariant.
    const int keyed = d <= 8 ? d : 0;
    for (int o = 0; o < 2; ++o) {
        const int dir = o ? -1 : 1;
        roots.clear();
        uint64_t least = ~uint64_t{0};
        for (int v = 0; v < n; ++v) {
            if (static_cast<int>(r[v].size()) != d) continue;
            for (int i = 0; i < d; ++i) {
                uint64_t key = 0;
                for (int t = 0; t < keyed; ++t) key = key << 8 | static_cast<uint8_t>(r[r[v][((i + dir * t) % d + d) % d]].size());
                if (key < least) least = key, roots.clear();
                if (key == least) roots.emplace_back(v, i);
            }
        }
        best[o].clear();
        count[o] = 0;
        for (auto [v, i] : roots) {
            const int c = bfs_code(r, at, v, i, dir, cur, best[o].empty() ? nullptr : &best[o]);
            if (best[o].empty() || c < 0) best[o] = cur, count[o] = 0;
            if (c <= 0) ++count[o];
        }
    }
}

std::vector<uint8_t> canonical_code(const Rotation& r) {
    std::vector<uint8_t> best[2];
    long count[2];
    least_codes(r, best, count);
    // All codes have the same length: the smaller of the two is the least.
    return std::min(best[0], best[1]);
}

void symmetry(const Rotation& r, long& aut, bool& chiral, std::vector<uint8_t>* code) {
    std::vector<uint8_t> best[2];
    long count[2];
    least_codes(r, best, count);
    chiral = best[0] != best[1];
    aut = chiral ? count[0] : count[0] + count[1];
    if (code) *code = std::min(best[0], best[1]);
}

uint64_t code_hash(const std::vector<uint8_t>& c) {
    uint64_t h = 1469598103934665603ull;
    for (uint8_t x : c) h = (h ^ x) * 1099511628211ull;
    h ^= h >> 33;
    h *= 0xff51afd7ed558ccdull;
    h ^= h >> 33;
    return h;
}

}  // namespace verify
