#include "proposition1.h"

#include <algorithm>
#include <deque>

#include "cycles.h"

namespace hexnode {

Prop1Result proposition1(const Triangulation& t) {
    Prop1Result first;
    const int n = t.n();
    for (int u = 0; u < n; ++u) {
        const int d = t.degree(u);
        if (d < 6) continue;
        if (first.status == Prop1Status::not_applicable) first.status = Prop1Status::no_path;
        auto link = t.neighbours(u);
        for (int i = 0; i < d; ++i)
            for (int j = i + 3; j < d; ++j) {
                if (d - (j - i) < 3) continue;  // link distance min(j-i, d-(j-i)) >= 3
                const int a = link[i], b = link[j];
                // BFS from a to b avoiding u and the link except a, b.
                std::vector<int> blocked(n, 0), prev(n, -1);
                blocked[u] = 1;
                for (int w : link) blocked[w] = 1;
                blocked[a] = blocked[b] = 0;
                std::deque<int> q{a};
                prev[a] = a;
                while (!q.empty() && prev[b] < 0) {
                    int v = q.front();
                    q.pop_front();
                    for (int w : t.neighbours(v)) {
                        if (blocked[w] || prev[w] >= 0) continue;
                        if (v == a && w == b) continue;  // handled below as a direct edge
                        prev[w] = v;
                        q.push_back(w);
                    }
                }
                std::vector<int> path;
                if (t.adjacent(a, b)) {
                    path = {a, b};
                } else if (prev[b] >= 0) {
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

}  // namespace hexnode
