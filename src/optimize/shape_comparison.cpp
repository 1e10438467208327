#include "shape_comparison.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "boundary_features.h"
#include "error.h"
#include "hex_topology.h"

namespace hexnode {

using namespace vec3;

namespace {

V3 mid(const V3& a, const V3& b) { return {(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2}; }

struct Boundary {
    std::vector<V3> samples, feature_samples;
    std::vector<std::array<V3, 3>> triangles, feature_segments;
    double diagonal = 0;
};

Boundary boundary_of(const HexMesh& m, double angle) {
    Boundary b;
    const HexTopology t = hex_topology(m);
    const auto feature = feature_edges(m, t, angle);
    std::vector<char> on(m.points.size(), 0);
    for (auto& f : t.faces) {
        if (!f.boundary()) continue;
        const auto& q = f.v;
        b.triangles.push_back({m.points[q[0]], m.points[q[1]], m.points[q[2]]});
        b.triangles.push_back({m.points[q[0]], m.points[q[2]], m.points[q[3]]});
        for (int v : q) on[v] = 1;
    }
    if (b.triangles.empty()) throw InputError("the mesh has no boundary face");
    b.samples = boundary_samples(m, t);
    V3 lo{HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
    for (size_t v = 0; v < m.points.size(); ++v)
        if (on[v])
            for (int j = 0; j < 3; ++j) lo[j] = std::min(lo[j], m.points[v][j]), hi[j] = std::max(hi[j], m.points[v][j]);
    b.diagonal = std::sqrt(dot(sub(hi, lo), sub(hi, lo)));
    for (size_t e = 0; e < t.edges.size(); ++e) {
        if (!t.edges[e].boundary || !feature[e]) continue;
        const V3 &p = m.points[t.edges[e].a], &q = m.points[t.edges[e].b];
        b.feature_samples.push_back(mid(p, q));
        b.feature_segments.push_back({p, q, q});
    }
    return b;
}

double farthest(const std::vector<V3>& samples, const TriangleIndex& to) {
    double most = 0;
    for (auto& p : samples) most = std::max(most, to.distance(p));
    return most;
}

long kept(const std::vector<V3>& samples, const TriangleIndex& to, double within) {
    if (to.empty()) return 0;
    long k = 0;
    for (auto& p : samples) k += to.distance(p) <= within;
    return k;
}

}  // namespace

ShapeComparison compare_shapes(const HexMesh& a, const HexMesh& b, double angle, double tolerance) {
    if (!(angle > 0 && angle < 180)) throw InputError("feature angle " + std::to_string(angle) + " outside (0, 180) degrees");
    if (!(tolerance >= 0 && tolerance <= 1)) throw InputError("feature tolerance " + std::to_string(tolerance) + " outside 0..1");
    const Boundary x = boundary_of(a, angle), y = boundary_of(b, angle);
    ShapeComparison r;
    r.feature_angle = angle;
    r.tolerance = tolerance;
    r.diagonal = x.diagonal;
    const double d = x.diagonal > 0 ? x.diagonal : 1;
    const TriangleIndex tx(x.triangles), ty(y.triangles), fx(x.feature_segments), fy(y.feature_segments);
    r.a_to_b = farthest(x.samples, ty) / d;
    r.b_to_a = farthest(y.samples, tx) / d;
    r.a_features = static_cast<long>(x.feature_samples.size());
    r.b_features = static_cast<long>(y.feature_samples.size());
    r.a_features_kept = kept(x.feature_samples, fy, tolerance * d);
    r.b_features_kept = kept(y.feature_samples, fx, tolerance * d);
    return r;
}

}  // namespace hexnode
