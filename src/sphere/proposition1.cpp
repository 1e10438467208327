#include "proposition1.h"

#include <algorithm>

#include "cycles.h"
#include "generator.h"

namespace hexnode {

Prop1Result proposition1(const Triangulation& t) {
    Prop1Result first;
    const int n = t.n();
    // Scratch for every pair: blocked[w] == stamp marks u's umbrella, and
    // prev[w] (valid when seen[w] == stamp) the BFS tree.
    std::vector<int> blocked(n, -1), seen(n, -1), prev(n, -1), queue, path;
    queue.reserve(n);
    int stamp = 0;
    for (int u = 0; u < n; ++u) {
        const int d = t.degree(u);
        if (d < 6) continue;
        if (first.status == Prop1Status::not_applicable) first.status = Prop1Status::no_path;
        const auto link = t.neighbours(u);
        for (int i = 0; i < d; ++i)
            for (int j = i + 3; j < d; ++j) {
                if (d - (j - i) < 3) continue;  // link distance min(j-i, d-(j-i)) >= 3
                const int a = link[i], b = link[j];
                // BFS from a to b avoiding u and the link except a, b.
                ++stamp;
                blocked[u] = stamp;
                for (int w : link) blocked[w] = stamp;
                blocked[a] = blocked[b] = -1;
                queue.assign(1, a);
                seen[a] = stamp;
                prev[a] = a;
                for (size_t q = 0; q < queue.size() && seen[b] != stamp; ++q) {
                    const int v = queue[q];
                    for (int w : t.neighbours(v)) {
                        if (blocked[w] == stamp || seen[w] == stamp) continue;
                        if (v == a && w == b) continue;  // handled below as a direct edge
                        seen[w] = stamp;
                        prev[w] = v;
                        queue.push_back(w);
                    }
                }
                path.clear();
                if (t.adjacent(a, b)) {
                    path = {a, b};
                } else if (seen[b] == stamp) {
                    for (int v = b; v != a; v = prev[v]) path.push_back(v);
                    path.push_back(a);
                    std::reverse(path.begin(), path.end());
                } else {
                    continue;
                }
                Prop1Result r;
                r.u = u;
                r.a = a;
                r.b = b;
                r.cycle.push_back(u);
                r.cycle.insert(r.cycle.end(), path.begin(), path.end());
                r.status = is_shrinking(t, r.cycle) ? Prop1Status::found : Prop1Status::found_not_shrinking;
                if (r.status == Prop1Status::found) return r;
                if (!first.found()) first = r;
            }
    }
    return first;
}

bool proposition1_shrinking(const GeneratedMap& m, std::vector<int>& cycle, std::pair<int, int>& sides) {
    const int n = m.n;
    auto bit = [](int v) { return uint64_t{1} << v; };
    int prev[kGeneratorMaxN], queue[kGeneratorMaxN];
    for (int u = 0; u < n; ++u) {
        const int d = m.deg[u];
        if (d < 6) continue;
        const uint8_t* link = m.adj[u];
        const uint64_t umbrella = m.nbr[u] | bit(u);
        for (int i = 0; i < d; ++i)
            for (int j = i + 3; j < d; ++j) {
                if (d - (j - i) < 3) continue;  // link distance min(j-i, d-(j-i)) >= 3
                const int a = link[i], b = link[j];
                // BFS from a to b avoiding u and the link except a, b.
                const uint64_t blocked = umbrella & ~bit(a) & ~bit(b);
                uint64_t seen = bit(a);
                int tail = 0;
                queue[tail++] = a;
                prev[a] = a;
                for (int q = 0; q < tail && !(seen & bit(b)); ++q) {
                    const int v = queue[q];
                    for (int x = 0; x < m.deg[v]; ++x) {
                        const int w = m.adj[v][x];
                        if ((blocked | seen) & bit(w)) continue;
                        if (v == a && w == b) continue;  // handled below as a direct edge
                        seen |= bit(w);
                        prev[w] = v;
                        queue[tail++] = w;
                    }
                }
                cycle.clear();
                cycle.push_back(u);
                if (m.nbr[a] & bit(b)) {
                    cycle.push_back(a);
                    cycle.push_back(b);
                } else if (seen & bit(b)) {
                    for (int v = b; v != a; v = prev[v]) cycle.push_back(v);
                    cycle.push_back(a);
                    std::reverse(cycle.begin() + 1, cycle.end());
                } else {
                    continue;
                }
                sides = cycle_sides(m, cycle.data(), static_cast<int>(cycle.size()));
                if (sides.first >= 2 && sides.second >= 2) return true;
            }
    }
    cycle.clear();
    return false;
}

}  // namespace hexnode
