#include "untangler.h"

#include <nlopt.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "error.h"
#include "mesh_quality.h"

namespace hexnode {

namespace {

using namespace vec3;

/// The hex's twelve edges as corner pairs (the bottom, the top, the sides).
constexpr int kEdge[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};

/// F of the header over the vertices `movable`, with the targets fixed at
/// construction from m's positions then.
class Problem {
public:
    Problem(HexMesh& m, const std::vector<int>& movable, const std::vector<int>& hexes, double target) : m_(m), hexes_(hexes) {
        const int nv = static_cast<int>(m.points.size());
        for (int h : hexes)
            if (h < 0 || h >= static_cast<int>(m.hexes.size()))
                throw InputError("untangle: hex " + std::to_string(h) + " out of range (the mesh has " + std::to_string(m.hexes.size()) + ")");
        std::vector<char> used(nv, 0);
        for (int h : hexes)
            for (int v : m.hexes[h]) used[v] = 1;
        var_.assign(nv, -1);
        for (int v : movable) {
            if (v < 0 || v >= nv) throw InputError("untangle: vertex " + std::to_string(v) + " out of range (the mesh has " + std::to_string(nv) + ")");
            if (used[v] && var_[v] < 0) {
                var_[v] = static_cast<int>(vars_.size());
                vars_.push_back(v);
            }
        }
        for (int h : hexes) {
            double mean = 0;
            for (auto& e : kEdge) mean += std::sqrt(dot(sub(m.points[m.hexes[h][e[0]]], m.points[m.hexes[h][e[1]]]),
                                                       sub(m.points[m.hexes[h][e[0]]], m.points[m.hexes[h][e[1]]])));
            mean /= 12;
            tau_.push_back(target * mean * mean * mean);
        }
    }

    int size() const { return 3 * static_cast<int>(vars_.size()); }
    const std::vector<int>& variables() const { return vars_; }
    std::vector<double> x() const { return gather_positions(m_, vars_); }
    void set(const std::vector<double>& x) { scatter_positions(m_, vars_, x); }

    /// F at x and (when grad is not empty) its gradient by variable.
    double value(const std::vector<double>& x, std::vector<double>& grad) {
        set(x);
        ++evaluations;
        const bool want = !grad.empty();
        if (want) std::fill(grad.begin(), grad.end(), 0.0);
        double f = 0;
        for (size_t i = 0; i < hexes_.size(); ++i) {
            const auto& hx = m_.hexes[hexes_[i]];
            const double tau = tau_[i];
            if (!(tau > 0)) continue;  // a hex collapsed to a point at the start: no scale to aim at
            for (int c = 0; c < 8; ++c) {
                const V3& o = m_.points[hx[c]];
                const std::array<V3, 3> e{sub(m_.points[hx[kCornerFrame[c][0]]], o), sub(m_.points[hx[kCornerFrame[c][1]]], o),
                                          sub(m_.points[hx[kCornerFrame[c][2]]], o)};
                const double gap = tau - dot(e[0], cross(e[1], e[2]));
                if (gap <= 0) continue;
                f += gap * gap / (tau * tau);
                if (!want) continue;
                const double w = -2 * gap / (tau * tau);  // d f / d J
                const std::array<V3, 3> dj{cross(e[1], e[2]), cross(e[2], e[0]), cross(e[0], e[1])};
                const int vo = var_[hx[c]];
                for (int k = 0; k < 3; ++k) {
                    const int vk = var_[hx[kCornerFrame[c][k]]];
                    for (int j = 0; j < 3; ++j) {
                        if (vk >= 0) grad[3 * vk + j] += w * dj[k][j];
                        if (vo >= 0) grad[3 * vo + j] -= w * dj[k][j];
                    }
                }
            }
        }
        return f;
    }

    long evaluations = 0;

private:
    HexMesh& m_;
    const std::vector<int>& hexes_;
    std::vector<int> var_, vars_;
    std::vector<double> tau_;
};

double objective(const std::vector<double>& x, std::vector<double>& grad, void* data) {
    return static_cast<Problem*>(data)->value(x, grad);
}

}  // namespace

UntangleResult untangle(HexMesh& m, const std::vector<int>& movable, const std::vector<int>& hexes, const UntangleOptions& o) {
    if (!(o.target > 0 && o.target <= 1)) throw InputError("untangle: the target must lie in (0, 1]");
    if (o.max_evaluations < 1 || o.max_evaluations > 1000000)
        throw InputError("untangle: max_evaluations " + std::to_string(o.max_evaluations) + " outside 1..1000000");
    Problem pr(m, movable, hexes, o.target);
    UntangleResult r;
    r.before = r.after = min_scaled_jacobian(m, hexes);
    if (pr.size() > 0 && r.before <= 0) {
        const std::vector<double> start = pr.x();
        std::vector<double> x = start;
        nlopt::opt opt(nlopt::LD_LBFGS, static_cast<unsigned>(pr.size()));
        opt.set_min_objective(objective, &pr);
        opt.set_stopval(0);
        opt.set_ftol_rel(1e-12);
        opt.set_maxeval(o.max_evaluations);
        double f = 0;
        try {
            opt.optimize(x, f);
        } catch (const std::runtime_error&) {
            // a failed line search or round-off: x holds the best point
        }
        pr.set(x);
        const double q = min_scaled_jacobian(m, hexes);
        if (q > r.before) r.after = q;
        else pr.set(start);
    }
    r.ok = r.after > 0;
    r.evaluations = pr.evaluations;
    return r;
}

double untangling_objective(const HexMesh& reference, const HexMesh& at, const std::vector<int>& movable, const std::vector<int>& hexes,
                            double target, std::vector<double>& gradient) {
    if (at.points.size() != reference.points.size() || at.hexes != reference.hexes)
        throw InputError("untangling_objective: the two meshes differ in connectivity");
    HexMesh m = reference;
    Problem pr(m, movable, hexes, target);
    const std::vector<double> x = gather_positions(at, pr.variables());
    std::vector<double> g(pr.size());
    m.points = at.points;  // the fixed vertices where `at` has them
    const double f = pr.value(x, g);
    gradient.assign(3 * m.points.size(), 0.0);
    for (size_t i = 0; i < pr.variables().size(); ++i)
        for (int j = 0; j < 3; ++j) gradient[3 * pr.variables()[i] + j] = g[3 * i + j];
    return f;
}

}  // namespace hexnode
