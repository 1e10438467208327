#include "canonical.h"

#include <algorithm>

#include "error.h"
#include "graph6.h"

#define _Thread_local thread_local
extern "C" {
#include <nauty/gtools.h>
#include <nauty/nauty.h>
}
#undef _Thread_local

namespace hexnode {

namespace {

std::vector<graph> dense_graph(const std::vector<std::vector<int>>& adj, int m) {
    const int n = static_cast<int>(adj.size());
    std::vector<graph> g(static_cast<size_t>(m) * n, 0);
    for (int v = 0; v < n; ++v)
        for (int w : adj[v]) ADDONEEDGE(g.data(), v, w, m);
    return g;
}

std::string strip(char* s) {
    std::string r(s);
    while (!r.empty() && (r.back() == '\n' || r.back() == '\r')) r.pop_back();
    return r;
}

}  // namespace

CanonicalForm canonical_form(const Triangulation& t) {
    const int n = t.n();
    if (n < 1 || n > 65536) throw InputError("canonical_form: n = " + std::to_string(n) + " outside 1..65536");
    const int m = SETWORDSNEEDED(n);
    nauty_check(WORDSIZE, m, n, NAUTYVERSIONID);
    auto adj = t.rotation();
    auto g = dense_graph(adj, m);
    std::vector<graph> canon(static_cast<size_t>(m) * n, 0);
    std::vector<int> lab(n), ptn(n), orbits(n);
    DEFAULTOPTIONS_GRAPH(options);
    options.getcanon = TRUE;
    statsblk stats;
    densenauty(g.data(), lab.data(), ptn.data(), orbits.data(), &options, &stats, m, n, canon.data());
    CanonicalForm f;
    f.key = strip(ntog6(canon.data(), m, n));
    f.canon.assign(n, 0);
    for (int i = 0; i < n; ++i) f.canon[lab[i]] = i;
    double order = stats.grpsize1;
    for (int i = 0; i < stats.grpsize2; ++i) order *= 10.0;
    f.aut_order = static_cast<long>(order + 0.5);
    f.orbits = orbits;
    return f;
}

std::string canonical_key(const Triangulation& t) { return canonical_form(t).key; }

std::string canonical_key_of_graph6(const std::string& g6) {
    auto adj = adjacency_from_graph6(g6);
    const int n = static_cast<int>(adj.size());
    if (n < 1) throw InputError("canonical_key_of_graph6: empty graph");
    const int m = SETWORDSNEEDED(n);
    auto g = dense_graph(adj, m);
    std::vector<graph> h(static_cast<size_t>(m) * n, 0);
    fcanonise(g.data(), m, n, h.data(), nullptr, FALSE);
    return strip(ntog6(h.data(), m, n));
}

namespace {

/// Breadth-first map codes from many roots of one triangulation, on scratch
/// arrays allocated once. compare() builds a code only as far as it agrees
/// with a reference: most roots differ from the least code within the first
/// few vertices, so ranking all 2E roots costs far less than 2E full codes.
class MapCoder {
public:
    explicit MapCoder(const Triangulation& t) : t_(t), num_(t.n(), 0) { start_.reserve(t.n()); }

    /// The full code from (root, mirror), as map_code() defines it.
    void code(int root, bool mirror, std::vector<uint16_t>& out) {
        out.clear();
        out.reserve(t_.n() + t_.num_darts());
        walk(root, mirror, [&](uint16_t c) {
            out.push_back(c);
            return true;
        });
    }

    /// Sign of code(root, mirror) - ref, lexicographically (every code of t
    /// has the same length n + 2E); stops at the first difference.
    int compare(int root, bool mirror, const std::vector<uint16_t>& ref) {
        size_t i = 0;
        int sign = 0;
        walk(root, mirror, [&](uint16_t c) {
            if (c != ref[i]) {
                sign = c < ref[i] ? -1 : 1;
                return false;
            }
            ++i;
            return true;
        });
        return sign;
    }

private:
    /// Emits the code's entries in order while emit returns true.
    template <class Emit>
    void walk(int root, bool mirror, Emit&& emit) {
        std::fill(num_.begin(), num_.end(), 0);
        start_.clear();
        num_[t_.tail(root)] = 1;
        start_.push_back(root);
        int next = 2;
        for (size_t i = 0; i < start_.size(); ++i) {
            const int d0 = start_[i];
            int d = d0;
            do {
                const int w = t_.head(d);
                if (!num_[w]) {
                    num_[w] = next++;
                    start_.push_back(t_.twin(d));
                }
                if (!emit(static_cast<uint16_t>(num_[w]))) return;
                d = mirror ? t_.prev_ccw(d) : t_.next_ccw(d);
            } while (d != d0);
            if (!emit(0)) return;
        }
    }

    const Triangulation& t_;
    std::vector<int> num_;
    std::vector<int> start_;
};

/// The least code over all roots in one sense, and the roots attaining it.
struct LeastCode {
    std::vector<uint16_t> code;
    std::vector<int> roots;
};

LeastCode least_code(MapCoder& coder, int num_darts, bool mirror) {
    LeastCode best;
    coder.code(0, mirror, best.code);
    best.roots.push_back(0);
    for (int d = 1; d < num_darts; ++d) {
        const int c = coder.compare(d, mirror, best.code);
        if (c < 0) {
            coder.code(d, mirror, best.code);
            best.roots.assign(1, d);
        } else if (c == 0) {
            best.roots.push_back(d);
        }
    }
    return best;
}

}  // namespace

std::vector<uint16_t> map_code(const Triangulation& t, int root, bool mirror) {
    std::vector<uint16_t> code;
    MapCoder(t).code(root, mirror, code);
    return code;
}

MapSymmetry map_symmetry(const Triangulation& t) {
    MapSymmetry s;
    MapCoder coder(t);
    const LeastCode ccw = least_code(coder, t.num_darts(), false), cw = least_code(coder, t.num_darts(), true);
    s.oriented_code = ccw.code;
    s.code = std::min(ccw.code, cw.code);
    s.rotations = static_cast<long>(ccw.roots.size());
    s.automorphisms = s.rotations + (cw.code == ccw.code ? static_cast<long>(cw.roots.size()) : 0);
    s.chiral = s.automorphisms == s.rotations;
    return s;
}

std::vector<std::vector<int>> automorphisms(const Triangulation& t, bool oriented) {
    // Roots with the least code map onto each other.
    const int n = t.n();
    MapCoder coder(t);
    const LeastCode ccw = least_code(coder, t.num_darts(), false);
    std::vector<std::pair<int, bool>> best_roots;
    for (int d : ccw.roots) best_roots.push_back({d, false});
    if (!oriented) {
        const LeastCode cw = least_code(coder, t.num_darts(), true);
        if (cw.code < ccw.code) best_roots.clear();
        if (cw.code <= ccw.code)
            for (int d : cw.roots) best_roots.push_back({d, true});
    }
    // BFS order from a root: the vertex numbering the code uses.
    auto order = [&](int root, bool mirror) {
        std::vector<int> num(n, -1), ord;
        std::vector<int> start{root};
        num[t.tail(root)] = 0;
        ord.push_back(t.tail(root));
        for (size_t i = 0; i < start.size(); ++i) {
            int d0 = start[i], d = d0;
            do {
                int w = t.head(d);
                if (num[w] < 0) {
                    num[w] = static_cast<int>(ord.size());
                    ord.push_back(w);
                    start.push_back(t.twin(d));
                }
                d = mirror ? t.prev_ccw(d) : t.next_ccw(d);
            } while (d != d0);
        }
        return ord;
    };
    auto base = order(best_roots[0].first, best_roots[0].second);
    std::vector<std::vector<int>> out;
    for (auto [d, m] : best_roots) {
        auto o = order(d, m);
        std::vector<int> p(n);
        for (int i = 0; i < n; ++i) p[base[i]] = o[i];
        out.push_back(p);
    }
    return out;
}

}  // namespace hexnode
