#include "split.h"

#include <algorithm>

#include "error.h"

namespace hexnode {

namespace {

void check_cycle(const Triangulation& t, const std::vector<int>& c) {
    const int k = static_cast<int>(c.size());
    if (k < 3) throw InputError("a split cycle needs at least 3 vertices, got " + std::to_string(k));
    std::vector<char> on(t.n(), 0);
    for (int i = 0; i < k; ++i) {
        if (c[i] < 0 || c[i] >= t.n())
            throw InputError("cycle vertex " + std::to_string(c[i]) + " (position " + std::to_string(i + 1) +
                             ") is outside 0.." + std::to_string(t.n() - 1));
        if (on[c[i]])
            throw InputError("cycle vertex " + std::to_string(c[i]) + " occurs twice: the cycle is not simple");
        on[c[i]] = 1;
    }
    for (int i = 0; i < k; ++i)
        if (!t.adjacent(c[i], c[(i + 1) % k]))
            throw InputError("cycle vertices " + std::to_string(c[i]) + " and " + std::to_string(c[(i + 1) % k]) +
                             " (positions " + std::to_string(i + 1) + ", " + std::to_string((i + 1) % k + 1) +
                             ") are not adjacent: no such edge");
}

}  // namespace

bool is_vertex_link(const Triangulation& t, const std::vector<int>& cycle) {
    const int k = static_cast<int>(cycle.size());
    if (k < 3) return false;
    for (int v = 0; v < t.n(); ++v) {
        if (t.degree(v) != k) continue;
        bool all = true;
        for (int c : cycle)
            if (c == v || !t.adjacent(v, c)) {
                all = false;
                break;
            }
        if (all) return true;
    }
    return false;
}

SplitResult split(const Triangulation& t, const std::vector<int>& cycle) {
    check_cycle(t, cycle);
    const int n = t.n(), k = static_cast<int>(cycle.size());
    // side[v]: 0 on the cycle, 1 left (D1), 2 right (D2).
    std::vector<int> side(n, -1), pos(n, -1);
    for (int i = 0; i < k; ++i) {
        side[cycle[i]] = 0;
        pos[cycle[i]] = i;
    }
    // Wedges: at c_i, left side = ccw from c_{i+1} to c_{i-1};
    // right side = ccw from c_{i-1} to c_{i+1}.
    std::vector<int> stack;
    auto seed = [&](int from_dart, int stop_vertex, int s) {
        for (int d = t.next_ccw(from_dart); t.head(d) != stop_vertex; d = t.next_ccw(d)) {
            int w = t.head(d);
            if (side[w] == -1) {
                side[w] = s;
                stack.push_back(w);
            }
        }
    };
    for (int i = 0; i < k; ++i) {
        int c = cycle[i], nx = cycle[(i + 1) % k], pv = cycle[(i + k - 1) % k];
        seed(t.find_dart(c, nx), pv, 1);
        seed(t.find_dart(c, pv), nx, 2);
    }
    while (!stack.empty()) {
        int v = stack.back();
        stack.pop_back();
        for (int w : t.neighbours(v)) {
            if (side[w] == -1) {
                side[w] = side[v];
                stack.push_back(w);
            } else if (side[w] != 0 && side[w] != side[v]) {
                throw InputError("internal: the cycle does not separate the sphere (vertex " + std::to_string(w) + ")");
            }
        }
    }
    SplitResult r;
    r.k = k;
    auto build = [&](int s, Triangulation& out, std::vector<int>& map, int& apex) {
        map.assign(n, -1);
        int m = 0;
        for (int v = 0; v < n; ++v)
            if (side[v] == 0 || side[v] == s) map[v] = m++;
        apex = m;
        std::vector<std::vector<int>> rot(m + 1);
        for (int v = 0; v < n; ++v) {
            if (map[v] < 0) continue;
            auto& l = rot[map[v]];
            if (side[v] == s) {
                for (int w : t.neighbours(v)) l.push_back(map[w]);
                continue;
            }
            int i = pos[v];
            int nx = cycle[(i + 1) % k], pv = cycle[(i + k - 1) % k];
            int from = s == 1 ? nx : pv, to = s == 1 ? pv : nx;
            int d = t.find_dart(v, from);
            for (;; d = t.next_ccw(d)) {
                l.push_back(map[t.head(d)]);
                if (t.head(d) == to) break;
            }
            l.push_back(apex);
        }
        for (int i = 0; i < k; ++i) rot[apex].push_back(map[cycle[s == 1 ? k - 1 - i : i]]);
        out = Triangulation::from_rotation(rot);
    };
    build(1, r.t1, r.map1, r.apex1);
    build(2, r.t2, r.map2, r.apex2);
    return r;
}

GlueResult glue(const Triangulation& t1, int apex1, int a1, const Triangulation& t2, int apex2, int a2) {
    if (apex1 < 0 || apex1 >= t1.n()) throw InputError("glue: apex1 = " + std::to_string(apex1) + " out of range");
    if (apex2 < 0 || apex2 >= t2.n()) throw InputError("glue: apex2 = " + std::to_string(apex2) + " out of range");
    const int k = t1.degree(apex1);
    if (t2.degree(apex2) != k)
        throw InputError("glue: the apexes have degrees " + std::to_string(k) + " and " +
                         std::to_string(t2.degree(apex2)) + "; +_k needs equal degrees");
    int d1 = t1.find_dart(apex1, a1), d2 = t2.find_dart(apex2, a2);
    if (d1 < 0) throw InputError("glue: vertex " + std::to_string(a1) + " is not a neighbour of apex1 = " + std::to_string(apex1));
    if (d2 < 0) throw InputError("glue: vertex " + std::to_string(a2) + " is not a neighbour of apex2 = " + std::to_string(apex2));
    // Cycle positions: c_i = i-th ccw neighbour of apex2 from a2
    //                      = i-th cw neighbour of apex1 from a1.
    std::vector<int> c1(k), c2(k);
    for (int i = 0, e1 = d1, e2 = d2; i < k; ++i, e1 = t1.prev_ccw(e1), e2 = t2.next_ccw(e2)) {
        c1[i] = t1.head(e1);
        c2[i] = t2.head(e2);
    }
    GlueResult g;
    g.from1.assign(t1.n(), -1);
    g.from2.assign(t2.n(), -1);
    int m = 0;
    for (int v = 0; v < t1.n(); ++v)
        if (v != apex1) g.from1[v] = m++;
    std::vector<int> pos2(t2.n(), -1);
    for (int i = 0; i < k; ++i) {
        pos2[c2[i]] = i;
        g.from2[c2[i]] = g.from1[c1[i]];
    }
    for (int v = 0; v < t2.n(); ++v)
        if (v != apex2 && pos2[v] < 0) g.from2[v] = m++;
    std::vector<std::vector<int>> rot(m);
    for (int v = 0; v < t1.n(); ++v) {
        if (v == apex1) continue;
        auto& l = rot[g.from1[v]];
        int d = t1.find_dart(v, apex1);
        if (d < 0) {
            for (int w : t1.neighbours(v)) l.push_back(g.from1[w]);
            continue;
        }
        for (int e = t1.next_ccw(d); e != d; e = t1.next_ccw(e)) l.push_back(g.from1[t1.head(e)]);
    }
    for (int i = 0; i < k; ++i) {
        // At c_i, T1 gave the wedge c_{i+1} .. c_{i-1}; T2's wedge runs
        // c_{i-1} .. c_{i+1}: append its interior.
        const int v = c2[i];
        int d = t2.find_dart(v, apex2);
        int e = t2.next_ccw(d);
        if (t2.head(e) != c2[(i + k - 1) % k])
            throw InputError("glue: the link of apex2 is not traversed consistently at vertex " + std::to_string(v));
        auto& l = rot[g.from2[v]];
        for (e = t2.next_ccw(e); t2.head(t2.next_ccw(e)) != apex2; e = t2.next_ccw(e)) l.push_back(g.from2[t2.head(e)]);
        g.cycle.push_back(g.from2[v]);
    }
    for (int v = 0; v < t2.n(); ++v) {
        if (v == apex2 || pos2[v] >= 0) continue;
        auto& l = rot[g.from2[v]];
        for (int w : t2.neighbours(v)) l.push_back(g.from2[w]);
    }
    try {
        g.t = Triangulation::from_rotation(rot);
        g.t.validate();
    } catch (const InputError& e) {
        throw InputError(std::string("glue: the result is not a valid triangulation: ") + e.what());
    } catch (const ValidationError& e) {
        throw InputError(std::string("glue: the result is not a valid triangulation: ") + e.what());
    }
    return g;
}

}  // namespace hexnode
