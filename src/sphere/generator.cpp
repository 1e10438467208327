#include "generator.h"

#include <bit>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstring>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "canonical.h"
#include "error.h"

namespace hexnode {

uint64_t a000109(int n) {
    static const uint64_t v[] = {1,        1,         2,          5,          14,          50,
                                 233,      1249,      7595,       49566,      339722,      2406841,
                                 17490241, 129664753, 977526957ULL, 7475907149ULL, 57896349553ULL};
    if (n < 4 || n >= 4 + static_cast<int>(sizeof v / sizeof v[0])) return 0;
    return v[n - 4];
}

uint64_t GeneratorCounts::total() const {
    uint64_t s = 0;
    for (auto c : by_n) s += c;
    return s;
}

int GeneratedMap::max_degree() const {
    int m = 0;
    for (int v = 0; v < n; ++v) m = std::max<int>(m, deg[v]);
    return m;
}

Triangulation GeneratedMap::to_triangulation() const {
    Triangulation t;
    to_triangulation(t);
    return t;
}

void GeneratedMap::to_triangulation(Triangulation& out) const {
    thread_local std::vector<int> first, heads;
    first.assign(1, 0);
    heads.clear();
    for (int v = 0; v < n; ++v) {
        heads.insert(heads.end(), adj[v], adj[v] + deg[v]);
        first.push_back(static_cast<int>(heads.size()));
    }
    out.assign_rotation(first, heads);
}

void GeneratedMap::assign(const Triangulation& t) {
    if (t.n() > kGeneratorMaxN)
        throw std::logic_error("GeneratedMap: " + std::to_string(t.n()) + " vertices, more than " + std::to_string(kGeneratorMaxN));
    n = t.n();
    for (int v = 0; v < n; ++v) {
        const auto l = t.neighbours(v);
        deg[v] = static_cast<uint8_t>(l.size());
        nbr[v] = 0;
        for (size_t i = 0; i < l.size(); ++i) adj[v][i] = static_cast<uint8_t>(l[i]), nbr[v] |= uint64_t{1} << l[i];
    }
}

size_t GeneratedMap::planar_code_size() const {
    // n, then per vertex its list and a 0: 1 + n + darts, and a sphere
    // triangulation has 3n - 6 edges.
    return static_cast<size_t>(7 * n - 11);
}

char* GeneratedMap::write_planar_code(char* p) const {
    char* const end = p + planar_code_size();
    *p++ = static_cast<char>(n);
    for (int v = 0; v < n; ++v) {
        const int d = deg[v];
        // A list of d <= 16 entries, reversed and made 1-based a word at a
        // time: the first 16 entries of the row, byte-swapped as a 128-bit
        // number, shifted so that entry d-1 comes first, plus 1 in every
        // byte (entries are < 64: no carry), stored as 16 bytes. The bytes
        // past the list are overwritten by what follows; the last lists
        // (where 16 bytes could run past the code) go byte by byte.
        if constexpr (std::endian::native == std::endian::little) {
            if (d <= 16 && end - p >= 16) {
                uint64_t lo, hi;
                std::memcpy(&lo, adj[v], 8);
                std::memcpy(&hi, adj[v] + 8, 8);
                // Reversed row: byte k holds adj[v][15 - k].
                const unsigned __int128 r = static_cast<unsigned __int128>(__builtin_bswap64(lo)) << 64 | __builtin_bswap64(hi);
                const unsigned __int128 list = r >> (8 * (16 - d));  // byte j holds adj[v][d - 1 - j]
                const uint64_t ones = 0x0101010101010101ull;
                const uint64_t out_lo = static_cast<uint64_t>(list) + ones, out_hi = static_cast<uint64_t>(list >> 64) + ones;
                std::memcpy(p, &out_lo, 8);
                std::memcpy(p + 8, &out_hi, 8);
                p += d;
                *p++ = '\0';
                continue;
            }
        }
        for (int i = d - 1; i >= 0; --i) *p++ = static_cast<char>(adj[v][i] + 1);
        *p++ = '\0';
    }
    return p;
}

void GeneratedMap::append_planar_code(std::string& out) const {
    const size_t at = out.size();
    out.resize(at + planar_code_size());
    write_planar_code(out.data() + at);
}

int euler_max_n(int max_degree) {
    // Sum over the vertices of (6 - deg) = 12, and each vertex gives at
    // least 6 - D > 0: n <= 12 / (6 - D). D = 3: 4 (the tetrahedron),
    // D = 4: 6 (the octahedron), D = 5: 12 (the icosahedron).
    if (max_degree == 0 || max_degree >= 6) return kGeneratorMaxN;
    return 12 / (6 - max_degree);
}

void check_options(const GeneratorOptions& o) {
    kGeneratorN.check(o.max_n);
    OptionRange<int>{"GeneratorOptions::min_n", 4, o.max_n}.check(o.min_n, " (4..max_n)");
    if (o.max_degree != 0) kGeneratorMaxDegree.check(o.max_degree, " (0: no bound)");
    kGeneratorParts.check(o.parts);
    OptionRange<int>{"GeneratorOptions::part", 0, o.parts - 1}.check(o.part, " (0..parts - 1)");
    kThreads.check(o.threads);
}

namespace {

constexpr int MAXN = kGeneratorMaxN;
constexpr int MAXCODE = MAXN + 6 * MAXN;  // n + 2E < 7n

// One automorphism: vertex permutation (orientation is implied by the map).
using Perm = std::array<uint8_t, MAXN>;

struct Reduction {
    uint8_t x, k, j;  // vertex, degree, option
};

/// The generator state of one thread: the map being built in place plus
/// scratch space for codes.
class Engine {
public:
    Engine(const GeneratorOptions& o) : opt_(o), last_n_(std::min(o.max_n, euler_max_n(o.max_degree))) {}

    /// Depth-first generation; calls visit(level n) in DFS order for every
    /// accepted node. `on_split` decides at the split level whether this
    /// engine takes the subtree (index k in DFS order at that level).
    void run(const std::function<bool(uint64_t k)>& take_subtree, int split_level,
             const std::function<void(const GeneratedMap&)>& emit, bool emit_below_split) {
        take_ = &take_subtree;
        emit_ = &emit;
        split_level_ = split_level;
        emit_below_split_ = emit_below_split;
        split_index_ = 0;
        init_tetrahedron();
        std::vector<Perm> aut = tetra_automorphisms();
        extend(aut);
    }

    GeneratorCounts counts;
    /// If set, incremented (in batches) with the number of reports.
    std::atomic<uint64_t>* live = nullptr;

private:
    uint64_t unpublished_ = 0;
    const GeneratorOptions& opt_;
    const int last_n_;  ///< max_n, or less where Euler's formula leaves nothing beyond
    GeneratedMap g_;
    const std::function<bool(uint64_t)>* take_ = nullptr;
    const std::function<void(const GeneratedMap&)>* emit_ = nullptr;
    int split_level_ = 0;
    bool emit_below_split_ = true;
    uint64_t split_index_ = 0;

    // Scratch for codes.
    uint8_t best_[MAXCODE], cur_[MAXCODE];
    uint8_t num_[MAXN];
    uint8_t order_[MAXN], best_order_[MAXN];

    // ---- map mutation -------------------------------------------------
    // The mutators return the position they changed in v's rotation, and the
    // *_at forms take it: an expansion is undone at the positions it wrote
    // (its children undo theirs exactly), without searching again.
    int pos(int v, int w) const {
        const uint8_t* a = g_.adj[v];
        int i = 0;
        while (a[i] != w) ++i;
        return i;
    }
    void replace_at(int v, int p, int new_w) {
        g_.nbr[v] = (g_.nbr[v] & ~(1ULL << g_.adj[v][p])) | (1ULL << new_w);
        g_.adj[v][p] = static_cast<uint8_t>(new_w);
    }
    int replace(int v, int old_w, int new_w) {
        const int p = pos(v, old_w);
        replace_at(v, p, new_w);
        return p;
    }
    void insert_at(int v, int p, int w) {
        uint8_t* a = g_.adj[v];
        for (int i = g_.deg[v]; i > p; --i) a[i] = a[i - 1];
        a[p] = static_cast<uint8_t>(w);
        ++g_.deg[v];
        g_.nbr[v] |= 1ULL << w;
    }
    int insert_after(int v, int after, int w) {
        const int p = pos(v, after) + 1;
        insert_at(v, p, w);
        return p;
    }
    void remove_at(int v, int p) {
        uint8_t* a = g_.adj[v];
        g_.nbr[v] &= ~(1ULL << a[p]);
        for (int i = p + 1; i < g_.deg[v]; ++i) a[i - 1] = a[i];
        --g_.deg[v];
    }
    void remove(int v, int w) { remove_at(v, pos(v, w)); }
    void set_new_vertex(std::initializer_list<int> ccw) {
        int x = g_.n++;
        g_.deg[x] = 0;
        g_.nbr[x] = 0;
        for (int w : ccw) {
            g_.adj[x][g_.deg[x]++] = static_cast<uint8_t>(w);
            g_.nbr[x] |= 1ULL << w;
        }
    }
    /// adj[v][i mod deg v] for 0 <= i < 2 deg v (all callers stay below).
    int at(int v, int i) const {
        const int d = g_.deg[v];
        return g_.adj[v][i >= d ? i - d : i];
    }

    void init_tetrahedron() {
        g_.n = 4;
        const int r[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
        for (int v = 0; v < 4; ++v) {
            g_.deg[v] = 3;
            g_.nbr[v] = 0;
            for (int i = 0; i < 3; ++i) {
                g_.adj[v][i] = static_cast<uint8_t>(r[v][i]);
                g_.nbr[v] |= 1ULL << r[v][i];
            }
        }
    }

    std::vector<Perm> tetra_automorphisms() {
        // All 24 (or 12 rotations when oriented), found with the same codes.
        std::vector<Perm> aut;
        automorphisms_from_all_darts(aut);
        return aut;
    }

    // ---- codes ----------------------------------------------------------
    /// Code of the map from root (v, adj index i), ccw (mirror = false) or
    /// cw. If `bound` is given, stops as soon as the code exceeds it and
    /// returns +1; returns -1 if smaller (code fully written), 0 if equal.
    /// Without bound returns -1 and writes the code. Writes the BFS vertex
    /// order into order_.
    int code(int v0, int i0, bool mirror, const uint8_t* bound, uint8_t* out) {
        std::memset(num_, 0, g_.n);
        uint8_t start[MAXN];
        num_[v0] = 1;
        order_[0] = static_cast<uint8_t>(v0);
        start[0] = static_cast<uint8_t>(i0);
        int cnt = 1, len = 0;
        bool less = bound == nullptr;
        for (int q = 0; q < cnt; ++q) {
            const int v = order_[q], d = g_.deg[v];
            const uint8_t* a = g_.adj[v];
            int idx = start[q];
            for (int t = 0; t < d; ++t) {
                const int w = a[idx];
                if (!num_[w]) {
                    num_[w] = static_cast<uint8_t>(++cnt);
                    order_[cnt - 1] = static_cast<uint8_t>(w);
                    start[cnt - 1] = static_cast<uint8_t>(pos(w, v));
                }
                const uint8_t c = num_[w];
                out[len] = c;
                if (!less) {
                    if (c > bound[len]) return 1;
                    if (c < bound[len]) less = true;
                }
                ++len;
                if (mirror) idx = idx == 0 ? d - 1 : idx - 1;
                else idx = idx + 1 == d ? 0 : idx + 1;
            }
            out[len] = 0;
            if (!less && bound[len] != 0) less = true;  // 0 < any vertex number
            ++len;
        }
        return less ? -1 : 0;
    }

    int code_length() const { return g_.n + 6 * g_.n - 12; }

    /// Aut(g_) from scratch: codes from all darts. Used for the tetrahedron
    /// only.
    void automorphisms_from_all_darts(std::vector<Perm>& aut) {
        bool have = false;
        std::vector<std::pair<int, std::pair<int, bool>>> eq;
        for (int m = 0; m < (opt_.oriented ? 1 : 2); ++m)
            for (int v = 0; v < g_.n; ++v)
                for (int i = 0; i < g_.deg[v]; ++i) {
                    if (!have) {
                        code(v, i, m == 1, nullptr, best_);
                        std::memcpy(best_order_, order_, g_.n);
                        have = true;
                        eq.push_back({v, {i, m == 1}});
                        continue;
                    }
                    int c = code(v, i, m == 1, best_, cur_);
                    if (c < 0) {
                        std::memcpy(best_, cur_, code_length());
                        std::memcpy(best_order_, order_, g_.n);
                        eq.clear();
                    }
                    if (c <= 0) eq.push_back({v, {i, m == 1}});
                }
        aut.clear();
        for (auto& e : eq) {
            code(e.first, e.second.first, e.second.second, nullptr, cur_);
            Perm p{};
            for (int t = 0; t < g_.n; ++t) p[best_order_[t]] = order_[t];
            aut.push_back(p);
        }
    }

    // ---- reductions -----------------------------------------------------
    bool valid(const Reduction& r) const {
        const int x = r.x, k = r.k, j = r.j;
        if (g_.n <= 4) return false;
        auto p = [&](int i) { return at(x, j + i); };
        auto ok = [&](int v) { return g_.deg[v] >= 4; };
        if (k == 3) return ok(p(0)) && ok(p(1)) && ok(p(2));
        if (k == 4) return !(g_.nbr[p(0)] >> p(2) & 1) && ok(p(1)) && ok(p(3));
        return !(g_.nbr[p(0)] >> p(2) & 1) && !(g_.nbr[p(0)] >> p(3) & 1) && ok(p(1)) && ok(p(4));
    }

    /// The R3 invariant from the three neighbour degrees: sorted, packed.
    static uint32_t inv3(uint32_t a, uint32_t b, uint32_t c) {
        if (a < b) std::swap(a, b);
        if (b < c) std::swap(b, c);
        if (a < b) std::swap(a, b);
        return a << 12 | b << 6 | c;
    }

    /// The R4 invariant: degrees of the diagonal's ends (a, c), then of the
    /// two vertices that lose an edge (b, d); each pair sorted, packed.
    static uint32_t inv4(uint32_t a, uint32_t c, uint32_t b, uint32_t d) {
        return std::max(a, c) << 18 | std::min(a, c) << 12 | std::max(b, d) << 6 | std::min(b, d);
    }

    /// Larger is preferred. Packs neighbour degrees (6 bits each).
    uint32_t invariant(const Reduction& r) const {
        const int x = r.x, j = r.j;
        auto dg = [&](int i) -> uint32_t { return g_.deg[at(x, j + i)]; };
        if (r.k == 3) return inv3(dg(0), dg(1), dg(2));
        if (r.k == 4) return inv4(dg(0), dg(2), dg(1), dg(3));
        uint32_t a = dg(0), b = dg(1), e = dg(4), c = dg(2), d = dg(3);
        return a << 24 | std::max(b, e) << 18 | std::min(b, e) << 12 | std::max(c, d) << 6 | std::min(c, d);
    }

    /// The root darts (adjacency indices at r.x) of a reduction.
    int roots(const Reduction& r, int* idx) const {
        if (r.k == 3) {
            idx[0] = 0;
            idx[1] = 1;
            idx[2] = 2;
            return 3;
        }
        if (r.k == 4) {
            idx[0] = r.j;
            idx[1] = r.j + 2;
            return 2;
        }
        idx[0] = r.j;
        return 1;
    }

    bool any_valid_of_degree(int k) const {
        for (int v = 0; v < g_.n; ++v) {
            if (g_.deg[v] != k) continue;
            for (int j = 0; j < (k == 3 ? 1 : k == 4 ? 2 : 5); ++j)
                if (valid({static_cast<uint8_t>(v), static_cast<uint8_t>(k), static_cast<uint8_t>(j)})) return true;
        }
        return false;
    }

    /// Is r0 (the reduction undoing the last expansion) canonical? If so and
    /// `aut` is non-null, fill it with Aut(g_) (vertex permutations).
    bool canonical(const Reduction& r0, std::vector<Perm>* aut) {
        if (r0.k >= 4 && any_valid_of_degree(3)) return false;
        if (r0.k == 5 && any_valid_of_degree(4)) return false;
        const uint32_t inv0 = invariant(r0);
        Reduction ties[6 * MAXN];
        int nties = 0;
        const int options = r0.k == 3 ? 1 : r0.k == 4 ? 2 : 5;
        for (int v = 0; v < g_.n; ++v) {
            if (g_.deg[v] != r0.k) continue;
            for (int j = 0; j < options; ++j) {
                Reduction r{static_cast<uint8_t>(v), r0.k, static_cast<uint8_t>(j)};
                if (v == r0.x && j == r0.j) continue;
                if (!valid(r)) continue;
                uint32_t inv = invariant(r);
                if (inv > inv0) return false;
                if (inv == inv0) ties[nties++] = r;
            }
        }
        if (nties == 0 && aut == nullptr) return true;
        // Roots are compared by (degree sequence around x from the root,
        // then the sequence of those neighbours' degree sums, then the map
        // code): an isomorphism-invariant order in which the cheap keys
        // settle most comparisons.
        const int mirrors = opt_.oriented ? 1 : 2;
        int idx[3];
        struct Root {
            uint8_t v, i;
            bool m;
        };
        auto dseq = [&](const Root& r) {
            const int d = g_.deg[r.v];
            const uint8_t* a = g_.adj[r.v];
            uint32_t key = 0;
            int i = r.i;
            for (int t = 0; t < d; ++t) {
                key = key << 6 | g_.deg[a[i]];
                if (r.m) i = i == 0 ? d - 1 : i - 1;
                else i = i + 1 == d ? 0 : i + 1;
            }
            return key;
        };
        Root cand[6];
        int ncand = 0;
        uint32_t best_seq = UINT32_MAX;
        int nr = roots(r0, idx);
        for (int t = 0; t < nr; ++t)
            for (int m = 0; m < mirrors; ++m) {
                Root rt{r0.x, static_cast<uint8_t>(idx[t] % g_.deg[r0.x]), m == 1};
                uint32_t q = dseq(rt);
                if (q < best_seq) {
                    best_seq = q;
                    ncand = 0;
                }
                if (q == best_seq) cand[ncand++] = rt;
            }
        Root eq[6 * MAXN * 2];
        int neq = 0;
        bool have = false;
        auto consider = [&](const Root& rt, bool is_r0) {
            // Returns false when rt beats every root of r0 (r0 not canonical).
            if (!have) {
                code(rt.v, rt.i, rt.m, nullptr, best_);
                std::memcpy(best_order_, order_, g_.n);
                have = true;
                eq[neq++] = rt;
                return true;
            }
            int c = code(rt.v, rt.i, rt.m, best_, cur_);
            if (c < 0) {
                if (!is_r0) return false;
                std::memcpy(best_, cur_, code_length());
                std::memcpy(best_order_, order_, g_.n);
                neq = 0;
            }
            if (c <= 0) eq[neq++] = rt;
            return true;
        };
        // Roots of tied reductions with the same first key.
        Root tie_roots[6 * MAXN];
        int ntr = 0;
        for (int q = 0; q < nties; ++q) {
            nr = roots(ties[q], idx);
            for (int t = 0; t < nr; ++t)
                for (int m = 0; m < mirrors; ++m) {
                    Root rt{ties[q].x, static_cast<uint8_t>(idx[t] % g_.deg[ties[q].x]), m == 1};
                    uint32_t sq = dseq(rt);
                    if (sq < best_seq) return false;
                    if (sq == best_seq) tie_roots[ntr++] = rt;
                }
        }
        if (ncand + ntr > 1) {
            // Second key: the same sequence of the neighbours' degree sums.
            auto sseq = [&](const Root& r) {
                const int d = g_.deg[r.v];
                const uint8_t* a = g_.adj[r.v];
                uint64_t key = 0;
                int i = r.i;
                for (int t = 0; t < d; ++t) {
                    const uint8_t* b = g_.adj[a[i]];
                    uint32_t sum = 0;
                    for (int u = 0; u < g_.deg[a[i]]; ++u) sum += g_.deg[b[u]];
                    key = key << 12 | sum;
                    if (r.m) i = i == 0 ? d - 1 : i - 1;
                    else i = i + 1 == d ? 0 : i + 1;
                }
                return key;
            };
            uint64_t best2 = UINT64_MAX;
            uint64_t k2[6];
            for (int q = 0; q < ncand; ++q) best2 = std::min(best2, k2[q] = sseq(cand[q]));
            int keep = 0;
            for (int q = 0; q < ncand; ++q)
                if (k2[q] == best2) cand[keep++] = cand[q];
            ncand = keep;
            keep = 0;
            for (int q = 0; q < ntr; ++q) {
                const uint64_t k = sseq(tie_roots[q]);
                if (k < best2) return false;
                if (k == best2) tie_roots[keep++] = tie_roots[q];
            }
            ntr = keep;
        }
        if (ncand == 1 && ntr == 0) {
            // The canonical root is unique: Aut(g_) is trivial.
            if (aut) aut->clear();
            return true;
        }
        for (int q = 0; q < ncand; ++q) consider(cand[q], true);
        for (int q = 0; q < ntr; ++q)
            if (!consider(tie_roots[q], false)) return false;
        if (aut) {
            aut->clear();
            if (neq > 1) {
                for (int e = 0; e < neq; ++e) {
                    code(eq[e].v, eq[e].i, eq[e].m, nullptr, cur_);
                    Perm p{};
                    for (int t = 0; t < g_.n; ++t) p[best_order_[t]] = order_[t];
                    aut->push_back(p);
                }
            }
        }
        return true;
    }

    /// The sum over the vertices of max(0, deg - D): how far the map is from
    /// the bound. Every expansion adds one vertex and lowers at most one
    /// degree, by one (E3 and E4 only raise degrees; E5 lowers its centre
    /// by one), so the excess falls by at most one per vertex added: a map
    /// whose excess exceeds the vertices still to come has no descendant
    /// within the bound. Cost O(n).
    int degree_excess(int bound) const {
        int s = 0;
        for (int v = 0; v < g_.n; ++v) s += std::max(0, g_.deg[v] - bound);
        return s;
    }

    // ---- the search -----------------------------------------------------
    void report() {
        const int n = g_.n;
        if (n < opt_.min_n) return;
        const int md = g_.max_degree();
        if (opt_.max_degree && md > opt_.max_degree) return;
        count(n, md);
        if (*emit_) (*emit_)(g_);
    }

    void count(int n, int md) {
        ++counts.by_n[n];
        ++counts.by_n_degree[n][md];
        if (live && ++unpublished_ == 4096) {
            live->fetch_add(unpublished_, std::memory_order_relaxed);
            unpublished_ = 0;
        }
    }

    /// What extend() and report() do for a canonical child at the last
    /// level, for a child that is counted without being built (nothing is
    /// emitted): the split level's rule, the filters, the counts. md is the
    /// child's maximum degree.
    void count_unbuilt_child(int md) {
        const int n = g_.n + 1;
        if (n == split_level_) {
            if (!(*take_)(split_index_++)) return;
        } else if (n < split_level_ && !emit_below_split_) {
            return;
        }
        if (n < opt_.min_n || (opt_.max_degree && md > opt_.max_degree)) return;
        count(n, md);
    }

    /// Orbit-minimal under aut? key() gives a comparable tuple for an
    /// expansion; apply() its image.
    template <class Key>
    static bool minimal(const Key& k, const std::vector<Perm>& aut, Key (*image)(const Key&, const Perm&)) {
        for (const Perm& p : aut)
            if (image(k, p) < k) return false;
        return true;
    }

    using K3 = std::array<uint8_t, 3>;
    static K3 sort3(K3 a) {
        if (a[0] > a[1]) std::swap(a[0], a[1]);
        if (a[1] > a[2]) std::swap(a[1], a[2]);
        if (a[0] > a[1]) std::swap(a[0], a[1]);
        return a;
    }
    static K3 img_face(const K3& k, const Perm& p) { return sort3({p[k[0]], p[k[1]], p[k[2]]}); }
    static K3 img_edge(const K3& k, const Perm& p) {
        uint8_t a = p[k[0]], b = p[k[1]];
        return {std::min(a, b), std::max(a, b), 0};
    }
    static K3 img_e5(const K3& k, const Perm& p) {
        uint8_t a = p[k[1]], b = p[k[2]];
        return {p[k[0]], std::min(a, b), std::max(a, b)};
    }

    void extend(const std::vector<Perm>& aut) {
        const int n = g_.n;
        if (n == split_level_) {
            uint64_t k = split_index_++;
            if (!(*take_)(k)) return;
            report();
        } else if (n < split_level_) {
            if (emit_below_split_) report();
        } else {
            report();
        }
        if (n == last_n_) return;
        if (opt_.max_degree && degree_excess(opt_.max_degree) > opt_.max_n - n) return;
        const bool need_aut = n + 1 < opt_.max_n;
        std::vector<Perm> child_aut;
        std::vector<Perm>* ca = need_aut ? &child_aut : nullptr;
        const bool sym = !aut.empty();
        const int x = n;

        // Vertices with a valid R3 in this parent, and valid R4s. An E4 or E5
        // child keeps most of them valid, and a child with a valid R3 (for
        // E4/E5) or R4 (for E5) is never canonical: such expansions are
        // skipped without being applied. (The rules are spelled out below.)
        uint8_t v3[MAXN];
        int nv3 = 0;
        uint64_t v3mask = 0;
        Reduction r4[2 * MAXN];
        int nr4 = 0;
        // The four largest parent invariants of valid R3 vertices, largest
        // first: an E3 child excludes at most three vertices (a, b, c), so
        // the largest invariant among the others is one of these.
        struct TopR3 {
            uint32_t inv = 0;
            int v = -1;
        } top3[4];
        uint64_t deg3mask = 0;
        int max_deg = 0;
        for (int v = 0; v < n; ++v) {
            max_deg = std::max<int>(max_deg, g_.deg[v]);
            if (g_.deg[v] == 3) deg3mask |= 1ULL << v;
            if (g_.deg[v] == 3 && valid({uint8_t(v), 3, 0})) {
                v3[nv3++] = static_cast<uint8_t>(v);
                v3mask |= 1ULL << v;
                const uint8_t* p = g_.adj[v];
                TopR3 t{inv3(g_.deg[p[0]], g_.deg[p[1]], g_.deg[p[2]]), v};
                for (auto& slot : top3)
                    if (slot.v < 0 || t.inv > slot.inv) std::swap(slot, t);
            }
            if (g_.deg[v] == 4)
                for (int j = 0; j < 2; ++j)
                    if (valid({uint8_t(v), 4, uint8_t(j)})) r4[nr4++] = {uint8_t(v), 4, uint8_t(j)};
        }

        // At the last level an E3 child needs no automorphisms, and its
        // degree-3 vertices are x and the parent's away from a, b, c, so
        // canonical() can be read off the parent's degrees: the child is
        // rejected when another valid R3 has a larger invariant than x's,
        // and accepted when none ties with it (no code is compared then).
        // Only ties go to canonical(). With nothing to emit, an accepted
        // child is counted without being built.
        const bool last_level = n + 1 == last_n_;
        const bool count_only = last_level && !*emit_;
        // For that, each degree-3 vertex t of the parent, with its child
        // invariant for each set of its neighbours among a, b, c (bit q:
        // adj[t][q] is one of them, one degree higher in the child), or 0
        // where t is not a valid R3 of the child (a neighbour of degree 3):
        // eight sorts per vertex and parent instead of one per face.
        struct Deg3 {
            uint8_t v, p0, p1, p2;
            uint32_t inv[8];
        } d3[MAXN];
        int nd3 = 0;
        if (last_level)
            for (uint64_t m3 = deg3mask; m3; m3 &= m3 - 1) {
                Deg3& t = d3[nd3++];
                t.v = static_cast<uint8_t>(std::countr_zero(m3));
                t.p0 = g_.adj[t.v][0], t.p1 = g_.adj[t.v][1], t.p2 = g_.adj[t.v][2];
                for (int raised = 0; raised < 8; ++raised) {
                    const int c0 = g_.deg[t.p0] + (raised & 1), c1 = g_.deg[t.p1] + (raised >> 1 & 1), c2 = g_.deg[t.p2] + (raised >> 2);
                    t.inv[raised] = c0 < 4 || c1 < 4 || c2 < 4 ? 0 : inv3(c0, c1, c2);
                }
            }

        // E3: every face (a, b, c), listed once from its smallest vertex.
        for (int a = 0; a < n; ++a) {
            const int d = g_.deg[a];
            for (int i = 0; i < d; ++i) {
                const int b = g_.adj[a][i], c = g_.adj[a][i + 1 == d ? 0 : i + 1];
                if (b < a || c < a) continue;
                if (sym && !minimal<K3>(sort3({uint8_t(a), uint8_t(b), uint8_t(c)}), aut, img_face)) continue;
                // The child's degrees are the parent's, plus one at a, b, c. A
                // valid R3 vertex of the parent other than a, b, c stays valid;
                // if its invariant beats x's, the child is not canonical. Its
                // invariant is its parent one if it has no neighbour among
                // a, b, c, and only larger if it has: so the largest parent
                // invariant away from a, b, c decides for the first kind, and
                // only the vertices next to a, b or c are recomputed.
                if (nv3 && !last_level) {  // the last level decides below, from every degree-3 vertex
                    const uint64_t abc = 1ULL << a | 1ULL << b | 1ULL << c;
                    const uint32_t inv_x = inv3(g_.deg[a] + 1, g_.deg[b] + 1, g_.deg[c] + 1);
                    bool beaten = false;
                    for (const auto& t : top3) {
                        if (t.v < 0) break;
                        if (abc >> t.v & 1) continue;
                        beaten = t.inv > inv_x;
                        break;
                    }
                    auto cd = [&](int w) { return g_.deg[w] + static_cast<int>(abc >> w & 1); };
                    for (uint64_t near = v3mask & (g_.nbr[a] | g_.nbr[b] | g_.nbr[c]) & ~abc; near && !beaten; near &= near - 1) {
                        const uint8_t* p = g_.adj[std::countr_zero(near)];
                        beaten = inv3(cd(p[0]), cd(p[1]), cd(p[2])) > inv_x;
                    }
                    if (beaten) continue;
                }
                bool accepted = false;  // canonical, decided from the parent
                if (last_level) {
                    const uint64_t abc = 1ULL << a | 1ULL << b | 1ULL << c;
                    const uint32_t inv_x = inv3(g_.deg[a] + 1, g_.deg[b] + 1, g_.deg[c] + 1);
                    bool beaten = false, tie = false;
                    for (int q = 0; q < nd3 && !beaten; ++q) {
                        const Deg3& t = d3[q];
                        if (abc >> t.v & 1) continue;  // degree 4 in the child
                        const uint32_t inv = t.inv[(abc >> t.p0 & 1) | (abc >> t.p1 & 1) << 1 | (abc >> t.p2 & 1) << 2];
                        beaten = inv > inv_x;  // inv_x > 0: an invalid R3 (0) neither beats nor ties
                        tie = tie || inv == inv_x;
                    }
                    if (beaten) continue;
                    if (!tie && count_only) {
                        count_unbuilt_child(std::max({max_deg, g_.deg[a] + 1, g_.deg[b] + 1, g_.deg[c] + 1}));
                        continue;
                    }
                    accepted = !tie;
                }
                insert_at(a, i + 1, x);  // after b = adj[a][i]
                const int pb = insert_after(b, c, x), pc = insert_after(c, a, x);
                set_new_vertex({a, b, c});
                if (accepted || canonical({uint8_t(x), 3, 0}, ca)) extend(child_aut);
                --g_.n;
                remove_at(a, i + 1);
                remove_at(b, pb);
                remove_at(c, pc);
            }
        }
        // E4: every edge a-c (a < c); b = next ccw after c at a, d = previous.
        // An E4 destroys at most two valid R3 vertices (b and d): with three
        // or more, no E4 child is canonical.
        for (int a = 0; a < n && nv3 < 3; ++a) {
            const int da = g_.deg[a];
            for (int i = 0; i < da; ++i) {
                const int c = g_.adj[a][i];
                if (c < a) continue;
                if (sym && !minimal<K3>({uint8_t(a), uint8_t(c), 0}, aut, img_edge)) continue;
                const int b = g_.adj[a][i + 1 == da ? 0 : i + 1];
                const int d = g_.adj[a][i == 0 ? da - 1 : i - 1];
                // E4 raises only b and d (to degree >= 4); every other valid
                // R3 vertex stays valid (its neighbours' degrees do not drop).
                bool r3_survives = false;
                for (int q = 0; q < nv3 && !r3_survives; ++q) r3_survives = v3[q] != b && v3[q] != d;
                if (r3_survives) continue;
                // A valid R4 (v, j) of the parent with v none of a b c d stays
                // valid (its link is untouched, degrees only rise, no edge
                // appears between old vertices); if its invariant, with b and
                // d one degree higher, beats x's, the child is not canonical.
                if (nr4) {
                    auto cd = [&](int w) -> uint32_t { return g_.deg[w] + (w == b || w == d); };
                    const uint32_t inv_x = inv4(g_.deg[a], g_.deg[c], g_.deg[b] + 1, g_.deg[d] + 1);
                    bool beaten = false;
                    for (int q = 0; q < nr4 && !beaten; ++q) {
                        const int v = r4[q].x, j = r4[q].j;
                        if (v == a || v == b || v == c || v == d) continue;
                        beaten = inv4(cd(at(v, j)), cd(at(v, j + 2)), cd(at(v, j + 1)), cd(at(v, j + 3))) > inv_x;
                    }
                    if (beaten) continue;
                }
                replace_at(a, i, x);  // c = adj[a][i]
                const int pca = replace(c, a, x), pb = insert_after(b, a, x), pd = insert_after(d, c, x);
                set_new_vertex({a, d, c, b});
                // Undoing: x's neighbours a d c b, diagonal a-c = p0-p2.
                if (canonical({uint8_t(x), 4, 0}, ca)) extend(child_aut);
                --g_.n;
                remove_at(b, pb);
                remove_at(d, pd);
                replace_at(a, i, c);
                replace_at(c, pca, a);
            }
        }
        // E5: at a (degree >= 4), consecutive neighbours c, dd; b before c,
        // e after dd.
        for (int a = 0; a < n; ++a) {
            const int da = g_.deg[a];
            if (da < 4) continue;
            // A valid R3 vertex not adjacent to a survives every E5 at a.
            if (v3mask & ~g_.nbr[a]) continue;
            for (int i = 0; i < da; ++i) {
                auto nb = [&](int k) { return g_.adj[a][k >= da ? k - da : k]; };
                const int c = g_.adj[a][i], dd = nb(i + 1);
                if (sym && !minimal<K3>({uint8_t(a), uint8_t(std::min(c, dd)), uint8_t(std::max(c, dd))}, aut, img_e5))
                    continue;
                const int b = nb(i + da - 1), e = nb(i + 2);
                // E5 raises b and e, lowers a by one, replaces a by x (degree
                // 5) around c and dd. A valid R3 vertex v survives unless v is
                // b or e, or a drops to degree 3 and v is a's neighbour.
                bool survives = false;
                for (int q = 0; q < nv3 && !survives; ++q) {
                    const int v = v3[q];
                    if (v == b || v == e) continue;
                    survives = da >= 5 || v == c || v == dd || !(g_.nbr[a] >> v & 1);
                }
                // A valid R4 (v, j) survives when v is none of a b c dd e
                // (their degrees or links change) and a, if it drops to
                // degree 3, is not one of the two vertices that lose an edge.
                for (int q = 0; q < nr4 && !survives; ++q) {
                    const int v = r4[q].x;
                    if (v == a || v == b || v == c || v == dd || v == e) continue;
                    survives = da >= 5 || (at(v, r4[q].j + 1) != a && at(v, r4[q].j + 3) != a);
                }
                if (survives) continue;
                uint8_t saved[MAXN];
                std::memcpy(saved, g_.adj[a], da);
                const uint64_t saved_nbr = g_.nbr[a];
                replace_at(a, i, x);  // c = adj[a][i]
                remove(a, dd);
                const int pc = replace(c, a, x), pdd = replace(dd, a, x);
                const int pb = insert_after(b, c, x), pe = insert_after(e, a, x);
                set_new_vertex({a, b, c, dd, e});
                // Undoing: x's neighbours a b c dd e, apex a = p0.
                if (canonical({uint8_t(x), 5, 0}, ca)) extend(child_aut);
                --g_.n;
                remove_at(b, pb);
                remove_at(e, pe);
                replace_at(c, pc, a);
                replace_at(dd, pdd, a);
                std::memcpy(g_.adj[a], saved, da);  // exactly as before (no rotation)
                g_.deg[a] = static_cast<uint8_t>(da);
                g_.nbr[a] = saved_nbr;
            }
        }
    }
};

void init_counts(GeneratorCounts& c, int max_n) {
    c.by_n.assign(max_n + 1, 0);
    c.by_n_degree.assign(max_n + 1, std::vector<uint64_t>(max_n, 0));
}

void add_counts(GeneratorCounts& into, const GeneratorCounts& c) {
    for (size_t n = 0; n < c.by_n.size(); ++n) {
        into.by_n[n] += c.by_n[n];
        for (size_t d = 0; d < c.by_n_degree[n].size(); ++d) into.by_n_degree[n][d] += c.by_n_degree[n][d];
    }
}

}  // namespace

int split_level(const GeneratorOptions& o) {
    const uint64_t m = static_cast<uint64_t>(o.parts);
    int level = o.max_n;
    for (int n = 4; n < o.max_n; ++n)
        if (a000109(n) >= 2048 * m) {
            level = n;
            break;
        }
    const uint64_t all = a000109(o.max_n);  // 0 past the table: no cap
    if (m > 1 && all > 0)
        while (level > 4 && 16 * m * a000109(level) > all && a000109(level - 1) >= m) --level;
    return level;
}

GeneratorCounts generate(const GeneratorOptions& o, const GeneratorSink& sink,
                         const std::function<void(uint64_t)>& progress) {
    check_options(o);
    const int T = o.threads;
    // Parts: subtrees at the split level with index k, k % parts == part.
    // Threads: within a part, the subtrees j = k / parts are handed out as
    // tickets from one counter. A thread without a ticket draws the next one
    // when it reaches a subtree, so a thread that finishes early takes more;
    // the ticket it draws is never behind it (it drew every earlier one it
    // held, and the counter only grows), so every subtree is taken once.
    const int split = split_level(o);
    GeneratorCounts total;
    init_counts(total, o.max_n);
    std::mutex mu;
    std::condition_variable cv;
    int finished = 0;
    std::atomic<uint64_t> live{0}, tickets{0};
    std::exception_ptr failure;
    auto work = [&](int t) {
        try {
            Engine e(o);
            if (progress) e.live = &live;
            init_counts(e.counts, o.max_n);
            constexpr uint64_t kNone = UINT64_MAX;
            uint64_t ticket = kNone;
            std::function<bool(uint64_t)> take = [&](uint64_t k) {
                if (static_cast<int>(k % o.parts) != o.part) return false;
                if (ticket == kNone) ticket = tickets.fetch_add(1, std::memory_order_relaxed);
                if (k / o.parts != ticket) return false;
                ticket = kNone;
                return true;
            };
            std::function<void(const GeneratedMap&)> emit;
            if (sink) emit = sink;
            e.run(take, split, emit, o.part == 0 && t == 0);
            std::lock_guard<std::mutex> lock(mu);
            add_counts(total, e.counts);
        } catch (...) {
            std::lock_guard<std::mutex> lock(mu);
            if (!failure) failure = std::current_exception();
        }
        std::lock_guard<std::mutex> lock(mu);
        ++finished;
        cv.notify_all();
    };
    if (T == 1 && !progress) {
        work(0);
    } else {
        std::vector<std::thread> th;
        for (int t = 0; t < T; ++t) th.emplace_back(work, t);
        {
            std::unique_lock<std::mutex> lock(mu);
            while (finished < T) {
                cv.wait_for(lock, std::chrono::seconds(1));
                if (progress && finished < T) {
                    lock.unlock();
                    progress(live.load(std::memory_order_relaxed));
                    lock.lock();
                }
            }
        }
        for (auto& x : th) x.join();
    }
    if (failure) std::rethrow_exception(failure);
    return total;
}

GeneratorCounts generate_serialised(const GeneratorOptions& o,
                                    const std::function<void(const GeneratedMap&, std::string&)>& serialise,
                                    const std::function<void(const std::string&)>& write,
                                    const std::function<void(uint64_t)>& progress) {
    check_options(o);
    std::atomic<uint64_t> live{0};
    const int T = o.threads;
    const int split = split_level(o);
    // Slot s (the s-th subtree of this part, in DFS order) is filled by
    // thread s % T; the caller writes slots in order. Slot 0 also carries
    // everything reported above the split level.
    struct Slot {
        std::string data;
        bool done = false;
    };
    std::mutex mu;
    std::condition_variable cv;
    std::map<uint64_t, Slot> slots;
    uint64_t next_write = 0;
    const uint64_t window = 8ULL * T;
    std::atomic<int> finished{0};
    std::vector<uint64_t> last_slot(T, 0);
    GeneratorCounts total;
    init_counts(total, o.max_n);
    std::exception_ptr failure;

    auto work = [&](int t) {
        try {
            Engine e(o);
            e.live = &live;
            init_counts(e.counts, o.max_n);
            std::string buf;
            int64_t cur = -1;  // current slot of this thread
            auto flush = [&] {
                if (cur < 0) return;
                const size_t capacity = buf.capacity();
                {
                    std::lock_guard<std::mutex> lock(mu);
                    slots[cur].data.swap(buf);
                    slots[cur].done = true;
                    cv.notify_all();
                }
                buf.clear();
                buf.reserve(capacity);  // the next subtree's output grows without copying what it has
            };
            // Slot 0: the classes below the split level (part 0 only), from a
            // shallow pre-pass of thread 0. Slot s + 1: the s-th subtree of
            // this part.
            std::function<void(const GeneratedMap&)> emit;
            if (serialise) emit = [&](const GeneratedMap& g) { serialise(g, buf); };
            if (t == 0) {
                cur = 0;
                if (o.part == 0) {
                    std::function<bool(uint64_t)> none = [](uint64_t) { return false; };
                    e.run(none, split, emit, true);
                }
            }
            std::function<bool(uint64_t)> take = [&](uint64_t k) {
                if (static_cast<int>(k % o.parts) != o.part) return false;
                uint64_t s = k / o.parts + 1;
                if (static_cast<int>((s - 1) % T) != t) return false;
                if (static_cast<int64_t>(s) != cur) {
                    flush();
                    cur = static_cast<int64_t>(s);
                    std::unique_lock<std::mutex> lock(mu);
                    cv.wait(lock, [&] { return s < next_write + window; });
                }
                return true;
            };
            e.run(take, split, emit, false);
            flush();
            std::lock_guard<std::mutex> lock(mu);
            add_counts(total, e.counts);
        } catch (...) {
            std::lock_guard<std::mutex> lock(mu);
            if (!failure) failure = std::current_exception();
        }
        ++finished;
        cv.notify_all();
    };
    std::vector<std::thread> th;
    for (int t = 0; t < T; ++t) th.emplace_back(work, t);
    auto last = std::chrono::steady_clock::now();
    {
        std::unique_lock<std::mutex> lock(mu);
        for (;;) {
            if (progress && std::chrono::steady_clock::now() - last > std::chrono::seconds(1)) {
                last = std::chrono::steady_clock::now();
                lock.unlock();
                progress(live.load(std::memory_order_relaxed));
                lock.lock();
            }
            auto it = slots.find(next_write);
            if (it != slots.end() && it->second.done) {
                std::string data;
                data.swap(it->second.data);
                slots.erase(it);
                ++next_write;
                cv.notify_all();
                lock.unlock();
                write(data);
                lock.lock();
                continue;
            }
            if (finished == T) {
                // Slots never filled belong to no subtree (past the end).
                bool any = false;
                for (auto& [k, s] : slots)
                    if (s.done && k >= next_write) any = true;
                if (!any) break;
                // Write remaining in order, skipping absent indices.
                auto nx = slots.lower_bound(next_write);
                next_write = nx->first;
                continue;
            }
            cv.wait_for(lock, std::chrono::milliseconds(200));
        }
    }
    for (auto& x : th) x.join();
    if (failure) std::rethrow_exception(failure);
    return total;
}

std::vector<Triangulation> types_with_signature(const Signature& sig, int threads) {
    if (!sig.euler_consistent())
        throw InputError("signature " + sig.str() + " has no triangulation: sum of (6 - d) * count must be 12");
    if (sig.n() > 16) throw InputError("signature " + sig.str() + " has n = " + std::to_string(sig.n()) + " > 16: too many types to generate");
    GeneratorOptions g;
    g.min_n = g.max_n = sig.n();
    g.max_degree = std::max(3, sig.max_degree());
    g.threads = std::max(1, threads);
    std::vector<std::pair<std::string, Triangulation>> keyed;
    std::mutex mu;
    generate(g, [&](const GeneratedMap& m) {
        auto t = m.to_triangulation();
        if (!(signature_of(t) == sig)) return;
        auto cf = canonical_form(t);
        std::lock_guard<std::mutex> lock(mu);
        keyed.push_back({cf.key, t.relabelled(cf.canon)});
    });
    std::sort(keyed.begin(), keyed.end(), [](auto& a, auto& b) { return a.first < b.first; });
    std::vector<Triangulation> out;
    for (auto& k : keyed) out.push_back(std::move(k.second));
    return out;
}

}  // namespace hexnode
