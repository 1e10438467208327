#include "untangler.h"

#include <nlopt.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "error.h"
#include "mesh_quality.h"

namespace hexnode {

namespace {

using namespace vec3;

/// Steps without D_min rising by 1e-3 after which the untangler gives up.
constexpr int kStalledSteps = 5;

/// chi(D, eps); for D < 0 as eps^2 / (2 (r - D)), r = sqrt(eps^2 + D^2),
/// the same number without the cancellation of D + r.
double chi(double d, double eps) {
    const double r = std::sqrt(eps * eps + d * d);
    return d >= 0 ? 0.5 * (d + r) : 0.5 * eps * eps / (r - d);
}

/// d chi / d D = (1 + D / r) / 2, for D < 0 as eps^2 / (2 r (r - D)).
double chi_slope(double d, double eps) {
    const double r = std::sqrt(eps * eps + d * d);
    return d >= 0 ? 0.5 * (1 + d / r) : 0.5 * eps * eps / (r * (r - d));
}

double length(const V3& a) { return std::sqrt(dot(a, a)); }

/// F_eps of the header over the movable vertices, each moving in its
/// tangent space (the identity for a free vertex) from a base position.
class Problem {
public:
    Problem(HexMesh& m, const std::vector<int>& movable, const std::vector<int>& hexes, double theta) : m_(m), hexes_(hexes), theta_(theta) {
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
        scale_.assign(vars_.size(), 0);
        std::vector<int> count(vars_.size(), 0);
        for (int h : hexes) {
            double mean = 0;
            for (auto& e : kHexEdge) mean += length(sub(m.points[m.hexes[h][e[0]]], m.points[m.hexes[h][e[1]]]));
            mean /= 12;
            inverse_size_.push_back(mean > 0 ? 1 / mean : 0);
            for (int v : m.hexes[h])
                if (var_[v] >= 0) scale_[var_[v]] += mean, ++count[var_[v]];
        }
        for (size_t i = 0; i < vars_.size(); ++i) scale_[i] /= std::max(1, count[i]);
        base_.resize(vars_.size());
        basis_.resize(vars_.size());
        offset_.resize(vars_.size() + 1);
    }

    const std::vector<int>& variables() const { return vars_; }

    /// Each vertex's base position (its position now, put on its
    /// constraint) and tangent basis; then the variables are all 0.
    void linearise(const UntangleOptions& o) {
        int n = 0;
        for (size_t i = 0; i < vars_.size(); ++i) {
            const int v = vars_[i];
            auto& b = basis_[i];
            b.clear();
            offset_[i] = n;
            if (!o.constrain || (o.constrained && !o.constrained(v))) {
                base_[i] = m_.points[v];
                b = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
            } else {
                base_[i] = o.constrain(v, m_.points[v]);
                const double step = 1e-3 * scale_[i];
                for (int j = 0; j < 3 && step > 0; ++j) {
                    V3 p = base_[i];
                    p[j] += step;
                    V3 d = sub(o.constrain(v, p), base_[i]);
                    for (const V3& u : b) d = sub(d, scale(u, dot(d, u)));  // Gram-Schmidt
                    if (const double l = length(d); l > 0.1 * step) b.push_back(scale(d, 1 / l));
                }
            }
            n += static_cast<int>(b.size());
        }
        offset_[vars_.size()] = n;
        size_ = n;
    }

    int size() const { return size_; }

    void set(const std::vector<double>& u) {
        for (size_t i = 0; i < vars_.size(); ++i) {
            V3 p = base_[i];
            for (size_t k = 0; k < basis_[i].size(); ++k) p = add(p, scale(basis_[i][k], u[offset_[i] + k]));
            m_.points[vars_[i]] = p;
        }
    }

    /// Mark the judged corners that no move of the variables can make
    /// positive: those whose four vertices are all fixed, with D <= 0, and
    /// those with two fixed vertices at one point (D stays 0). They are
    /// left out of F and of D_min, so that the rest is untangled; returns
    /// how many there are.
    long mark_stuck() {
        stuck_.assign(8 * hexes_.size(), 0);
        long n = 0;
        for (size_t i = 0; i < hexes_.size(); ++i) {
            const auto& hx = m_.hexes[hexes_[i]];
            for (int c = 0; c < 8; ++c) {
                const std::array<int, 4> w{hx[c], hx[kCornerFrame[c][0]], hx[kCornerFrame[c][1]], hx[kCornerFrame[c][2]]};
                bool all_fixed = true, coincide = false;
                for (int a = 0; a < 4; ++a) {
                    all_fixed = all_fixed && var_[w[a]] < 0;
                    for (int b = a + 1; b < 4; ++b) coincide = coincide || (var_[w[a]] < 0 && var_[w[b]] < 0 && m_.points[w[a]] == m_.points[w[b]]);
                }
                const V3& o = m_.points[w[0]];
                const bool flat = dot(sub(m_.points[w[1]], o), cross(sub(m_.points[w[2]], o), sub(m_.points[w[3]], o))) <= 0;
                if (coincide || (all_fixed && flat)) stuck_[8 * i + c] = 1, ++n;
            }
        }
        return n;
    }

    /// The smallest scaled Jacobian of the judged corners not stuck.
    double min_free_scaled_jacobian() const {
        double q = 2;
        for (size_t i = 0; i < hexes_.size(); ++i)
            for (int c = 0; c < 8; ++c)
                if (!stuck_[8 * i + c]) q = std::min(q, corner_scaled_jacobian(m_, hexes_[i], c));
        return q;
    }

    /// The smallest D over the judged corners at the mesh's positions now.
    double min_determinant() const {
        double d = std::numeric_limits<double>::infinity();
        for (size_t i = 0; i < hexes_.size(); ++i) {
            const auto& hx = m_.hexes[hexes_[i]];
            const double s = inverse_size_[i];
            for (int c = 0; c < 8; ++c) {
                if (!stuck_.empty() && stuck_[8 * i + c]) continue;
                const V3& o = m_.points[hx[c]];
                const V3 e0 = sub(m_.points[hx[kCornerFrame[c][0]]], o), e1 = sub(m_.points[hx[kCornerFrame[c][1]]], o),
                         e2 = sub(m_.points[hx[kCornerFrame[c][2]]], o);
                d = std::min(d, dot(e0, cross(e1, e2)) * s * s * s);
            }
        }
        return d;
    }

    /// F_eps at u and (when grad is not empty) its gradient by variable.
    double value(const std::vector<double>& u, std::vector<double>& grad) {
        set(u);
        ++evaluations;
        const bool want = !grad.empty();
        if (want) {
            std::fill(grad.begin(), grad.end(), 0.0);
            g_.assign(vars_.size(), V3{0, 0, 0});
        }
        double f = 0;
        for (size_t i = 0; i < hexes_.size(); ++i) {
            const auto& hx = m_.hexes[hexes_[i]];
            const double s = inverse_size_[i];
            if (!(s > 0)) continue;  // a hex collapsed to a point at the start: no scale to aim at
            for (int c = 0; c < 8; ++c) {
                if (!stuck_.empty() && stuck_[8 * i + c]) continue;
                const V3& o = m_.points[hx[c]];
                const std::array<V3, 3> e{scale(sub(m_.points[hx[kCornerFrame[c][0]]], o), s),
                                          scale(sub(m_.points[hx[kCornerFrame[c][1]]], o), s),
                                          scale(sub(m_.points[hx[kCornerFrame[c][2]]], o), s)};
                const std::array<V3, 3> cof{cross(e[1], e[2]), cross(e[2], e[0]), cross(e[0], e[1])};  // d D / d e_k
                const double d = dot(e[0], cof[0]);
                const double frob = dot(e[0], e[0]) + dot(e[1], e[1]) + dot(e[2], e[2]);
                const double x = chi(d, eps), x23 = std::cbrt(x * x);
                f += (1 - theta_) * frob / x23 + theta_ * (d * d + 1) / x;
                if (!want) continue;
                const double slope = chi_slope(d, eps);
                const double df_dd = -(1 - theta_) * (2.0 / 3.0) * frob / (x23 * x) * slope + theta_ * (2 * d / x - (d * d + 1) * slope / (x * x));
                const double df_dfrob = (1 - theta_) / x23;
                const int vo = var_[hx[c]];
                for (int k = 0; k < 3; ++k) {
                    // d F / d e_k, then by the chain rule through e_k = (p_k - p_o) s
                    const V3 de = scale(add(scale(e[k], 2 * df_dfrob), scale(cof[k], df_dd)), s);
                    if (const int vk = var_[hx[kCornerFrame[c][k]]]; vk >= 0) g_[vk] = add(g_[vk], de);
                    if (vo >= 0) g_[vo] = sub(g_[vo], de);
                }
            }
        }
        if (want)
            for (size_t i = 0; i < vars_.size(); ++i)
                for (size_t k = 0; k < basis_[i].size(); ++k) grad[offset_[i] + k] = dot(g_[i], basis_[i][k]);
        return f;
    }

    double eps = 1;
    long evaluations = 0;

private:
    HexMesh& m_;
    const std::vector<int>& hexes_;
    double theta_;
    std::vector<int> var_, vars_;
    std::vector<double> inverse_size_, scale_;
    std::vector<V3> base_, g_;
    std::vector<std::vector<V3>> basis_;
    std::vector<int> offset_;
    int size_ = 0;
    std::vector<char> stuck_;  // by judged corner (8 i + c): left out (mark_stuck)
};

double objective(const std::vector<double>& x, std::vector<double>& grad, void* data) {
    return static_cast<Problem*>(data)->value(x, grad);
}

/// Minimise F_eps from u by L-BFGS for at most `evaluations`; u is the
/// best point found.
void minimise(Problem& pr, std::vector<double>& u, int evaluations) {
    nlopt::opt opt(nlopt::LD_LBFGS, static_cast<unsigned>(u.size()));
    opt.set_min_objective(objective, &pr);
    opt.set_ftol_rel(1e-9);
    opt.set_maxeval(evaluations);
    double f = 0;
    try {
        opt.optimize(u, f);
    } catch (const std::runtime_error&) {
        // a failed line search or round-off: u holds the best point
    }
}

}  // namespace

UntangleResult untangle(HexMesh& m, const std::vector<int>& movable, const std::vector<int>& hexes, const UntangleOptions& o) {
    if (o.max_steps < 1 || o.max_steps > 10000) throw InputError("untangle: max_steps " + std::to_string(o.max_steps) + " outside 1..10000");
    if (o.evaluations_per_step < 1 || o.evaluations_per_step > 1000000)
        throw InputError("untangle: evaluations_per_step " + std::to_string(o.evaluations_per_step) + " outside 1..1000000");
    if (!(o.theta >= 0 && o.theta < 1)) throw InputError("untangle: theta must lie in [0, 1)");
    Problem pr(m, movable, hexes, o.theta);
    UntangleResult r;
    r.before = r.after = min_scaled_jacobian(m, hexes);
    if (pr.variables().empty() || r.before > 0) {
        r.ok = r.after > 0;
        return r;
    }
    pr.mark_stuck();
    const double free_before = pr.min_free_scaled_jacobian();
    const auto start = m.points;
    double d = pr.min_determinant();
    double best_d = d;
    int stalled = 0;  // steps since D_min last rose by 1e-3
    pr.eps = std::sqrt(1e-12 + 0.04 * std::min(d, 0.0) * std::min(d, 0.0));
    std::vector<double> unused;
    for (r.steps = 1; r.steps <= o.max_steps; ++r.steps) {
        pr.linearise(o);
        std::vector<double> u(pr.size(), 0.0);
        if (u.empty()) break;
        const double f0 = pr.value(u, unused);
        minimise(pr, u, o.evaluations_per_step);
        const double f1 = pr.value(u, unused);
        if (o.constrain)
            for (int v : pr.variables())
                if (!o.constrained || o.constrained(v)) m.points[v] = o.constrain(v, m.points[v]);
        d = pr.min_determinant();
        if (d > 0 && pr.min_free_scaled_jacobian() > 0) break;
        if (!(f1 < f0) && pr.eps < 1) {
            // No descent at all: the barrier is too stiff for the line
            // search (measured: a start with corners at D = 0 and
            // eps = 1e-6). Soften it tenfold and try again.
            pr.eps = std::min(10 * pr.eps, 1.0);
            continue;
        }
        if (d > best_d + 1e-3) best_d = d, stalled = 0;
        else if (++stalled == kStalledSteps) break;
        const double sigma = std::max(1 - f1 / f0, 0.1);
        const double mu = (1 - sigma) * chi(d, pr.eps);
        if (d < mu) pr.eps = std::max(2 * std::sqrt(mu * (mu - d)), 1e-12);
    }
    r.steps = std::min(r.steps, o.max_steps);
    r.evaluations = pr.evaluations;
    // Kept where the corners that can move got better (the stuck ones are
    // as they were, up to a moved origin's flat corner).
    if (pr.min_free_scaled_jacobian() > free_before) r.after = min_scaled_jacobian(m, hexes);
    else m.points = start;
    r.ok = r.after > 0;
    return r;
}

double untangling_objective(const HexMesh& reference, const HexMesh& at, const std::vector<int>& movable, const std::vector<int>& hexes,
                            double eps, std::vector<double>& gradient) {
    if (at.points.size() != reference.points.size() || at.hexes != reference.hexes)
        throw InputError("untangling_objective: the two meshes differ in connectivity");
    if (!(eps > 0)) throw InputError("untangling_objective: eps must be positive");
    HexMesh m = reference;
    Problem pr(m, movable, hexes, 1.0 / 128);
    m.points = at.points;  // every vertex where `at` has it; the variables are offsets from there
    pr.linearise({});
    pr.eps = eps;
    std::vector<double> g(pr.size());
    const double f = pr.value(std::vector<double>(pr.size(), 0.0), g);
    gradient.assign(3 * m.points.size(), 0.0);
    for (size_t i = 0; i < pr.variables().size(); ++i)
        for (int j = 0; j < 3; ++j) gradient[3 * pr.variables()[i] + j] = g[3 * i + j];
    return f;
}

}  // namespace hexnode
