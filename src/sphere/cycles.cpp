#include "cycles.h"

#include <algorithm>
#include <cstdint>

#include "error.h"
#include "generator.h"

namespace hexnode {

long for_each_simple_cycle(const Triangulation& t, int min_length, int max_length,
                           const std::function<bool(const std::vector<int>&)>& visit) {
    const int n = t.n();
    min_length = std::max(min_length, 3);
    max_length = std::min(max_length, n);
    std::vector<int> path;
    std::vector<char> on(n, 0);
    long count = 0;
    bool stop = false;
    std::function<void(int)> dfs = [&](int v) {
        const int s = path[0];
        for (int w : t.neighbours(v)) {
            if (stop) return;
            if (w == s) {
                const int len = static_cast<int>(path.size());
                if (len >= min_length && path[1] < path.back()) {
                    ++count;
                    if (!visit(path)) stop = true;
                }
                continue;
            }
            if (w < s || on[w] || static_cast<int>(path.size()) >= max_length) continue;
            on[w] = 1;
            path.push_back(w);
            dfs(w);
            path.pop_back();
            on[w] = 0;
        }
    };
    for (int s = 0; s < n && !stop; ++s) {
        path.assign(1, s);
        on[s] = 1;
        dfs(s);
        on[s] = 0;
    }
    return count;
}

std::pair<int, int> cycle_sides(const Triangulation& t, const std::vector<int>& cycle) {
    const int n = t.n(), k = static_cast<int>(cycle.size());
    thread_local std::vector<int> side, stack;  // scratch: this runs once per type in prove
    side.assign(n, -1);
    stack.clear();
    for (int c : cycle) side[c] = 0;
    for (int i = 0; i < k; ++i) {
        int c = cycle[i], nx = cycle[(i + 1) % k], pv = cycle[(i + k - 1) % k];
        int d = t.find_dart(c, nx), e = t.find_dart(c, pv);
        if (d < 0 || e < 0) throw InputError("cycle_sides: not a cycle of the triangulation");
        for (int f = t.next_ccw(d); t.head(f) != pv; f = t.next_ccw(f))
            if (side[t.head(f)] == -1) side[t.head(f)] = 1, stack.push_back(t.head(f));
        for (int f = t.next_ccw(e); t.head(f) != nx; f = t.next_ccw(f))
            if (side[t.head(f)] == -1) side[t.head(f)] = 2, stack.push_back(t.head(f));
    }
    while (!stack.empty()) {
        int v = stack.back();
        stack.pop_back();
        for (int w : t.neighbours(v))
            if (side[w] == -1) side[w] = side[v], stack.push_back(w);
    }
    int a = 0, b = 0;
    for (int v = 0; v < n; ++v) a += side[v] == 1, b += side[v] == 2;
    return {a, b};
}

std::pair<int, int> cycle_sides(const GeneratedMap& m, const int* cycle, int k) {
    auto bit = [](int v) { return uint64_t{1} << v; };
    uint64_t on = 0;
    for (int i = 0; i < k; ++i) on |= bit(cycle[i]);
    // Seeds: at cycle vertex c, the neighbours strictly counter-clockwise
    // from the next cycle vertex to the previous one are left (1), those
    // from the previous to the next are right (2); a vertex seeded twice
    // keeps its first side, as cycle_sides on the triangulation does.
    uint64_t left = 0, right = 0;
    for (int i = 0; i < k; ++i) {
        const int c = cycle[i], nx = cycle[(i + 1) % k], pv = cycle[(i + k - 1) % k], d = m.deg[c];
        const uint8_t* a = m.adj[c];
        int at_nx = -1, at_pv = -1;
        for (int j = 0; j < d; ++j) {
            if (a[j] == nx) at_nx = j;
            if (a[j] == pv) at_pv = j;
        }
        if (at_nx < 0 || at_pv < 0) return {-1, -1};
        for (int j = (at_nx + 1) % d; j != at_pv; j = (j + 1) % d)
            if (!((on | left | right) & bit(a[j]))) left |= bit(a[j]);
        for (int j = (at_pv + 1) % d; j != at_nx; j = (j + 1) % d)
            if (!((on | left | right) & bit(a[j]))) right |= bit(a[j]);
    }
    // Flood each side through the vertices off the cycle (a simple cycle of
    // a sphere triangulation leaves the two sides apart).
    const uint64_t all = m.n >= 64 ? ~uint64_t{0} : bit(m.n) - 1, off = all & ~on;
    auto flood = [&](uint64_t side, uint64_t other) {
        for (uint64_t front = side; front;) {
            uint64_t next = 0;
            for (uint64_t f = front; f; f &= f - 1) next |= m.nbr[__builtin_ctzll(f)];
            front = next & off & ~side & ~other;
            side |= front;
        }
        return side;
    };
    left = flood(left, right);
    right = flood(right, left);
    return {__builtin_popcountll(left), __builtin_popcountll(right)};
}

std::vector<int> normal_cycle(const std::vector<int>& c) {
    const int k = static_cast<int>(c.size());
    int s = static_cast<int>(std::min_element(c.begin(), c.end()) - c.begin());
    std::vector<int> fwd(k), bwd(k);
    for (int i = 0; i < k; ++i) {
        fwd[i] = c[(s + i) % k];
        bwd[i] = c[(s - i + k) % k];
    }
    return std::min(fwd, bwd);
}

bool is_shrinking(const Triangulation& t, const std::vector<int>& cycle) {
    auto [a, b] = cycle_sides(t, cycle);
    return a >= 2 && b >= 2;
}

}  // namespace hexnode
