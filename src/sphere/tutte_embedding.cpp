#include "tutte_embedding.h"

#include <algorithm>
#include <cmath>

namespace hexnode {

std::vector<std::array<double, 2>> tutte_embedding(const Triangulation& t, const std::array<int, 3>& outer) {
    const int n = t.n();
    std::vector<std::array<double, 2>> p(n, {0, 0});
    std::vector<char> fixed(n, 0);
    const double pi = std::acos(-1.0);
    for (int i = 0; i < 3; ++i) {
        p[outer[i]] = {std::cos(pi / 2 - 2 * pi * i / 3), std::sin(pi / 2 - 2 * pi * i / 3)};
        fixed[outer[i]] = 1;
    }
    for (int it = 0; it < 20000; ++it) {
        double moved = 0;
        for (int v = 0; v < n; ++v) {
            if (fixed[v]) continue;
            std::array<double, 2> s{0, 0};
            for (int w : t.neighbours(v)) s[0] += p[w][0], s[1] += p[w][1];
            std::array<double, 2> q{s[0] / t.degree(v), s[1] / t.degree(v)};
            moved = std::max(moved, std::abs(q[0] - p[v][0]) + std::abs(q[1] - p[v][1]));
            p[v] = q;
        }
        if (moved < 1e-13) break;
    }
    return p;
}

}  // namespace hexnode
