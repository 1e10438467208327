#include "vertex_search.h"

#include <algorithm>
#include <utility>

#include "mesh_quality.h"

namespace hexnode {

namespace {
constexpr int kMovesPerStep = 1000;
}

bool search_vertices(HexMesh& m, const std::vector<int>& movable, const std::vector<std::vector<int>>& vertex_hexes, const std::vector<int>& hexes,
                     double scale, const VertexSearchOptions& o) {
    std::vector<std::pair<int, int>> moving;  // (hex, corner) changed by the vertex being moved
    for (int sweep = 0; sweep < o.sweeps; ++sweep) {
        if (o.stop_when_valid && min_scaled_jacobian(m, hexes) > 0) return true;
        bool improved = false;
        for (size_t i = 0; i < movable.size(); ++i) {
            const int x = movable[i];
            auto& p = m.points[x];
            moving.clear();
            double fixed = 1;  // the smallest corner x does not change
            for (int h : vertex_hexes[i]) {
                const auto& hx = m.hexes[h];
                const int at = static_cast<int>(std::find(hx.begin(), hx.end(), x) - hx.begin());
                for (int c = 0; c < 8; ++c) {
                    const auto& fr = kCornerFrame[c];
                    if (c == at || fr[0] == at || fr[1] == at || fr[2] == at) moving.emplace_back(h, c);
                    else fixed = std::min(fixed, corner_scaled_jacobian(m, h, c));
                }
            }
            double best = fixed;
            for (auto [h, c] : moving) best = std::min(best, corner_scaled_jacobian(m, h, c));
            if (best > o.ceiling) continue;
            // Whether x's trial position beats best (then best is its minimum).
            // The corner that rejected the last trial is tried first (it
            // likely rejects the next): the order changes only how soon a
            // trial is rejected, not whether.
            auto better = [&] {
                const double bar = best + 1e-12;
                if (fixed <= bar) return false;
                double q = fixed;
                for (size_t k = 0; k < moving.size(); ++k) {
                    q = std::min(q, corner_scaled_jacobian(m, moving[k].first, moving[k].second));
                    if (q <= bar) {
                        std::swap(moving[0], moving[k]);
                        return false;
                    }
                }
                best = q;
                return true;
            };
            for (double step = 0.25 * scale; step > 1e-4 * scale && fixed > best + 1e-12; step /= 2) {
                bool moved = true;
                // A projected trial may gain ever less (its steps along the
                // constraint shrink): with a constraint, at most
                // kMovesPerStep moves per step.
                for (int moves = 0; moved && (!o.constrain || moves < kMovesPerStep); ++moves) {
                    moved = false;
                    for (int axis = 0; axis < 3; ++axis)
                        for (double sgn : {1.0, -1.0}) {
                            const vec3::V3 old = p;
                            p[axis] += sgn * step;
                            if (o.constrain) p = o.constrain(x, p);
                            if ((!o.admissible || o.admissible(x, p)) && better()) {
                                moved = improved = true;
                            } else {
                                p = old;
                            }
                        }
                }
            }
        }
        if (!improved) break;
    }
    return min_scaled_jacobian(m, hexes) > 0;
}

}  // namespace hexnode
