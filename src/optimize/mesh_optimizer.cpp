#include "mesh_optimizer.h"

#include <nlopt.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <memory>
#include <vector>

#include "boundary_surface.h"
#include "error.h"
#include "hex_topology.h"
#include "mesh_quality.h"

namespace hexnode {

namespace {

using namespace vec3;

double length2(const V3& a, const V3& b) { return dot(sub(a, b), sub(a, b)); }

// The collapse guard (see the header): edges may shrink to kShrink of their
// reference length for free; below, each costs kGuard (log(l / t))^2.
constexpr double kShrink = 0.25;
constexpr double kGuard = 1.0;
// The sliding boundary (see the header): the weight of a vertex's move off
// its tangent plane, in mean edge lengths squared, and the angle between a
// boundary face's normal and the vertex normal above which the vertex is
// a feature (fixed).
constexpr double kSlide = 100.0;
constexpr double kFeatureCos = 0.8660254037844387;  // cos 30 degrees

class Problem {
public:
    Problem(HexMesh& m, const OptimizeOptions& o) : m_(m) {
        const int nv = static_cast<int>(m.points.size());
        var_.assign(nv, -1);
        std::vector<char> used(nv, 0);
        for (auto& h : m.hexes)
            for (int v : h) used[v] = 1;
        const HexTopology topo = hex_topology(m);
        std::vector<char> fixed(nv, 0);
        if (o.fixed_boundary) fixed.assign(topo.boundary_vertex.begin(), topo.boundary_vertex.end());
        boundary_ = topo.boundary_vertex;
        start_ = m.points;
        if (o.sliding_boundary && !o.fixed_boundary) {
            // Each boundary face's unit normal (the cross product of its
            // diagonals), summed per vertex; then the features.
            normal_.assign(nv, V3{0, 0, 0});
            std::vector<std::vector<V3>> at(nv);
            for (auto& f : topo.faces) {
                if (!f.boundary()) continue;
                const auto& q = f.v;
                V3 n = cross(sub(m.points[q[2]], m.points[q[0]]), sub(m.points[q[3]], m.points[q[1]]));
                const double l = std::sqrt(dot(n, n));
                if (l <= 0) continue;
                for (double& x : n) x /= l;
                for (int v : q) at[v].push_back(n);
            }
            surface_ = std::make_unique<BoundarySurface>(m);
            for (int v = 0; v < nv; ++v) {
                if (!boundary_[v] || at[v].empty()) continue;
                V3 n{0, 0, 0};
                for (auto& x : at[v])
                    for (int j = 0; j < 3; ++j) n[j] += x[j];
                const double l = std::sqrt(dot(n, n));
                bool feature = l <= 0;
                if (!feature) {
                    for (double& x : n) x /= l;
                    for (auto& x : at[v]) feature = feature || dot(x, n) < kFeatureCos;
                }
                if (feature) {
                    fixed[v] = 1;
                    ++fixed_features;
                } else {
                    normal_[v] = n;
                }
            }
            sliding_ = true;
        }
        // The collapse guard's thresholds: a quarter of the input length, or
        // of the mean input length when that is shorter.
        double mean = 0;
        for (auto& e : topo.edges) mean += std::sqrt(length2(m.points[e.a], m.points[e.b]));
        mean /= std::max<size_t>(1, topo.edges.size());
        for (auto& e : topo.edges) {
            const double l = std::sqrt(length2(m.points[e.a], m.points[e.b]));
            guard_.push_back({e.a, e.b, kShrink * std::min(l, mean), l});
        }
        for (int v = 0; v < nv; ++v)
            if (used[v] && !fixed[v]) {
                var_[v] = static_cast<int>(vars_.size());
                vars_.push_back(v);
            }
        // The normalisation: centroid and RMS radius of the used vertices.
        long k = 0;
        for (int v = 0; v < nv; ++v)
            if (used[v]) {
                for (int j = 0; j < 3; ++j) c0_[j] += m.points[v][j];
                ++k;
            }
        for (int j = 0; j < 3; ++j) c0_[j] /= k;
        for (int v = 0; v < nv; ++v)
            if (used[v]) r0_ += dot(sub(m.points[v], c0_), sub(m.points[v], c0_));
        r0_ = std::sqrt(r0_ / k);
        used_ = used;
        count_ = k;
        mean_edge_ = mean;
    }

    int size() const { return static_cast<int>(vars_.size()) * 3; }
    const std::vector<int>& variables() const { return vars_; }
    std::vector<double> x() const { return gather_positions(m_, vars_); }
    void set(const std::vector<double>& x) { scatter_positions(m_, vars_, x); }

    /// The soft-min of every corner's scaled Jacobian minus the
    /// normalisation penalty, and its gradient.
    double value(const std::vector<double>& x, std::vector<double>& grad, double p) {
        set(x);
        ++evaluations;
        const size_t nh = m_.hexes.size();
        sj_.resize(8 * nh);
        double lo = 2;
        for (size_t h = 0; h < nh; ++h)
            for (int c = 0; c < 8; ++c) lo = std::min(lo, sj_[8 * h + c] = corner_scaled_jacobian(m_, static_cast<int>(h), c));
        double sum = 0;
        for (double s : sj_) sum += std::exp(-p * (s - lo));
        double f = lo - std::log(sum) / p;
        const bool want = !grad.empty();
        if (want) std::fill(grad.begin(), grad.end(), 0.0);
        if (want)
            for (size_t h = 0; h < nh; ++h)
                for (int c = 0; c < 8; ++c) {
                    const double w = std::exp(-p * (sj_[8 * h + c] - lo)) / sum;  // d S_p / d SJ_c
                    if (w < 1e-300) continue;
                    corner_gradient(static_cast<int>(h), c, w, grad);
                }
        // Penalty: keep the centroid and the RMS radius.
        V3 cen{0, 0, 0};
        for (size_t v = 0; v < m_.points.size(); ++v)
            if (used_[v])
                for (int j = 0; j < 3; ++j) cen[j] += m_.points[v][j] / count_;
        double r2 = 0;
        for (size_t v = 0; v < m_.points.size(); ++v)
            if (used_[v]) r2 += dot(sub(m_.points[v], cen), sub(m_.points[v], cen));
        const double r = std::sqrt(r2 / count_);
        const V3 dc = sub(cen, c0_);
        const double dr = r - r0_;
        constexpr double mu = 1.0;
        f -= mu * (dot(dc, dc) + dr * dr) / (r0_ * r0_);
        // Collapse guard: C^1 in x (the penalty and its slope vanish at l = t).
        for (auto& g : guard_) {
            const V3 d = sub(m_.points[g.a], m_.points[g.b]);
            const double l = std::sqrt(dot(d, d));
            if (l >= g.threshold) continue;
            if (l <= 0) return -HUGE_VAL;  // a collapsed edge: the worst value
            const double lg = std::log(l / g.threshold);
            f -= kGuard * lg * lg;
            if (!want) continue;
            const double dl = -kGuard * 2 * lg / l;  // d f / d l
            const int va = var_[g.a], vb = var_[g.b];
            for (int j = 0; j < 3; ++j) {
                if (va >= 0) grad[3 * va + j] += dl * d[j] / l;
                if (vb >= 0) grad[3 * vb + j] -= dl * d[j] / l;
            }
        }
        if (sliding_) {
            // Sliding boundary: the move along each vertex normal costs.
            const double h2 = mean_edge_ * mean_edge_;
            for (size_t i = 0; i < vars_.size(); ++i) {
                const int v = vars_[i];
                if (!boundary_[v]) continue;
                const V3& n = normal_[v];
                const double off = dot(n, sub(m_.points[v], start_[v]));
                f -= kSlide * off * off / h2;
                if (want)
                    for (int j = 0; j < 3; ++j) grad[3 * i + j] -= kSlide * 2 * off / h2 * n[j];
            }
        }
        if (want)
            for (size_t i = 0; i < vars_.size(); ++i) {
                const V3& q = m_.points[vars_[i]];
                for (int j = 0; j < 3; ++j) {
                    const double dcen = 2 * dc[j] / count_;                         // d |dc|^2 / d q_j
                    const double drr = 2 * dr * (q[j] - cen[j]) / (count_ * r);     // d dr^2 / d q_j
                    grad[3 * i + j] -= mu * (dcen + drr) / (r0_ * r0_);
                }
            }
        return f;
    }

    /// The shortest edge relative to its input length (1 = none shorter).
    double shortest_edge_ratio() const {
        double r = 1;
        for (auto& g : guard_)
            if (g.input > 0) r = std::min(r, std::sqrt(length2(m_.points[g.a], m_.points[g.b])) / g.input);
        return r;
    }

    /// The largest move of a boundary vertex from the input, over the
    /// input's bounding box diagonal. Cost O(vertices).
    double boundary_drift() const {
        const double diag = input_diagonal();
        double most = 0;
        for (size_t v = 0; v < start_.size(); ++v)
            if (boundary_[v]) most = std::max(most, std::sqrt(length2(start_[v], m_.points[v])));
        return diag > 0 ? most / diag : 0;
    }

    /// With a sliding boundary: the largest distance of a boundary vertex
    /// from the input's boundary triangles, over the bounding box diagonal
    /// (0 otherwise). Cost O(boundary vertices x boundary faces).
    double surface_distance() const {
        if (!sliding_) return 0;
        const double diag = input_diagonal();
        double most = 0;
        for (size_t v = 0; v < start_.size(); ++v) {
            if (!boundary_[v] || length2(start_[v], m_.points[v]) == 0) continue;
            most = std::max(most, surface_->distance(m_.points[v]));
        }
        return diag > 0 ? most / diag : 0;
    }

    /// The input's bounding box diagonal. Cost O(vertices).
    double input_diagonal() const {
        std::array<double, 3> lo = start_.front(), hi = lo;
        for (auto& p : start_)
            for (int j = 0; j < 3; ++j) lo[j] = std::min(lo[j], p[j]), hi[j] = std::max(hi[j], p[j]);
        return std::sqrt(length2(lo, hi));
    }

    long evaluations = 0;
    long fixed_features = 0;  ///< boundary vertices fixed as corners or sharp edges (sliding boundary)

private:
    HexMesh& m_;
    std::vector<char> boundary_;
    std::vector<std::array<double, 3>> start_;  // the input positions
    std::vector<int> var_, vars_;
    std::vector<char> used_;
    long count_ = 0;
    V3 c0_{0, 0, 0};
    double r0_ = 0;
    std::vector<double> sj_;
    struct Guard {
        int a, b;
        double threshold, input;  ///< free above threshold; the input length
    };
    std::vector<Guard> guard_;
    bool sliding_ = false;
    std::vector<V3> normal_;                  // per boundary vertex (sliding boundary)
    std::unique_ptr<BoundarySurface> surface_;  // the input's boundary (sliding boundary)
    double mean_edge_ = 1;

    /// Adds w * d SJ(h, c) / d x to grad.
    void corner_gradient(int h, int c, double w, std::vector<double>& grad) const {
        const auto& x = m_.hexes[h];
        const V3& o = m_.points[x[c]];
        std::array<V3, 3> e;
        std::array<double, 3> len2;
        double len = 1;
        for (int k = 0; k < 3; ++k) {
            e[k] = sub(m_.points[x[kCornerFrame[c][k]]], o);
            len2[k] = dot(e[k], e[k]);
            len *= std::sqrt(len2[k]);
        }
        if (len <= 0) return;
        const double det = dot(e[0], cross(e[1], e[2]));
        const double sj = det / len;
        const std::array<V3, 3> ddet{cross(e[1], e[2]), cross(e[2], e[0]), cross(e[0], e[1])};
        V3 at_o{0, 0, 0};
        for (int k = 0; k < 3; ++k) {
            V3 g;
            for (int j = 0; j < 3; ++j) g[j] = ddet[k][j] / len - sj * e[k][j] / len2[k];
            const int vi = var_[x[kCornerFrame[c][k]]];
            for (int j = 0; j < 3; ++j) {
                if (vi >= 0) grad[3 * vi + j] += w * g[j];
                at_o[j] -= g[j];
            }
        }
        const int vo = var_[x[c]];
        if (vo >= 0)
            for (int j = 0; j < 3; ++j) grad[3 * vo + j] += w * at_o[j];
    }
};

struct Call {
    Problem* problem;
    double p;
};

double objective(const std::vector<double>& x, std::vector<double>& grad, void* data) {
    auto* c = static_cast<Call*>(data);
    return c->problem->value(x, grad, c->p);
}


}  // namespace

double optimizer_objective(const HexMesh& reference, const HexMesh& at, double p, std::vector<double>& gradient) {
    if (at.points.size() != reference.points.size() || at.hexes != reference.hexes)
        throw InputError("optimizer_objective: the two meshes differ in connectivity");
    HexMesh m = reference;
    Problem pr(m, {});
    const std::vector<double> x = gather_positions(at, pr.variables());
    std::vector<double> g(x.size());
    const double f = pr.value(x, g, p);
    gradient.assign(3 * m.points.size(), 0.0);
    for (size_t i = 0; i < pr.variables().size(); ++i)
        for (int j = 0; j < 3; ++j) gradient[3 * pr.variables()[i] + j] = g[3 * i + j];
    return f;
}

double optimizer_objective(const HexMesh& m, double p, std::vector<double>& gradient) { return optimizer_objective(m, m, p, gradient); }

OptimizeResult optimize_mesh(HexMesh& m, const OptimizeOptions& o) {
    if (m.hexes.empty()) throw InputError("the mesh has no hexes");
    kOptimizeMaxIterations.check(o.max_iterations);
    if (!(o.tolerance > 0 && o.tolerance < 1)) throw InputError("OptimizeOptions::tolerance = " + std::to_string(o.tolerance) + " outside (0, 1)");
    const auto t0 = std::chrono::steady_clock::now();
    OptimizeResult r;
    r.before = r.after = min_scaled_jacobian(m);
    r.baseline_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    Problem pr(m, o);
    if (pr.size() == 0) return r;
    std::vector<double> best = pr.x(), x = best;
    for (double p : {20.0, 60.0, 200.0, 600.0, 2000.0}) {
        // NLopt's L-BFGS stops with a generic failure when its line search
        // fails (the soft-min is stiff at large p); a restart from where it
        // stopped, with fresh curvature memory, usually goes on. Restarts
        // end when one gains less than the tolerance or the budget is spent.
        Call call{&pr, p};
        const long budget_end = pr.evaluations + o.max_iterations;
        double f_last = -HUGE_VAL;
        while (pr.evaluations < budget_end) {
            nlopt::opt opt(nlopt::LD_LBFGS, static_cast<unsigned>(pr.size()));
            opt.set_max_objective(objective, &call);
            opt.set_ftol_rel(o.tolerance);
            opt.set_maxeval(static_cast<int>(budget_end - pr.evaluations));
            double f = -HUGE_VAL;
            bool stalled = false;
            try {
                const auto status = opt.optimize(x, f);
                stalled = status != nlopt::MAXEVAL_REACHED;  // converged by its own test
            } catch (const nlopt::roundoff_limited&) {
                // converged as far as floating point allows: keep x
                f = opt.last_optimum_value();
            } catch (const std::runtime_error&) {
                // line search failure (or a non-finite value): restart from x
                f = opt.last_optimum_value();
            }
            if (stalled || !(f > f_last + o.tolerance * std::abs(f))) break;
            f_last = f;
        }
        ++r.steps;
        pr.set(x);
        const double q = min_scaled_jacobian(m);
        if (q > r.after) {
            r.after = q;
            best = x;
        }
        if (o.progress) o.progress("optimize: p = " + std::to_string(static_cast<int>(p)) + ", min scaled Jacobian " + std::to_string(q));
    }
    pr.set(best);
    r.shortest_edge_ratio = pr.shortest_edge_ratio();
    r.boundary_drift = pr.boundary_drift();
    r.surface_distance = pr.surface_distance();
    r.fixed_features = pr.fixed_features;
    r.evaluations = pr.evaluations;
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
}

}  // namespace hexnode
