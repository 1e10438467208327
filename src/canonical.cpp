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

std::vector<uint16_t> map_code(const Triangulation& t, int root, bool mirror) {
    const int n = t.n();
    std::vector<int> num(n, 0);
    std::vector<int> start;
    start.reserve(n);
    std::vector<uint16_t> code;
    code.reserve(n + t.num_darts());
    num[t.tail(root)] = 1;
    start.push_back(root);
    int next = 2;
    for (size_t i = 0; i < start.size(); ++i) {
        const int d0 = start[i];
        int d = d0;
        do {
            int w = t.head(d);
            if (!num[w]) {
                num[w] = next++;
                start.push_back(t.twin(d));
            }
            code.push_back(static_cast<uint16_t>(num[w]));
            d = mirror ? t.prev_ccw(d) : t.next_ccw(d);
        } while (d != d0);
        code.push_back(0);
    }
    return code;
}

MapSymmetry map_symmetry(const Triangulation& t) {
    MapSymmetry s;
    std::vector<std::vector<uint16_t>> codes[2];
    for (int m = 0; m < 2; ++m)
        for (int d = 0; d < t.num_darts(); ++d) codes[m].push_back(map_code(t, d, m == 1));
    auto min0 = *std::min_element(codes[0].begin(), codes[0].end());
    auto min1 = *std::min_element(codes[1].begin(), codes[1].end());
    s.oriented_code = min0;
    s.code = std::min(min0, min1);
    s.rotations = std::count(codes[0].begin(), codes[0].end(), min0);
    s.automorphisms = s.rotations;
    if (min1 == min0) s.automorphisms += std::count(codes[1].begin(), codes[1].end(), min1);
    s.chiral = s.automorphisms == s.rotations;
    return s;
}

std::vector<std::vector<int>> automorphisms(const Triangulation& t, bool oriented) {
    // Codes from every root; roots with the minimal code map onto each other.
    const int n = t.n();
    std::vector<std::pair<int, bool>> best_roots;
    std::vector<uint16_t> best;
    for (int m = 0; m < (oriented ? 1 : 2); ++m)
        for (int d = 0; d < t.num_darts(); ++d) {
            auto c = map_code(t, d, m == 1);
            if (best.empty() || c < best) {
                best = c;
                best_roots.clear();
            }
            if (c == best) best_roots.push_back({d, m == 1});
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
