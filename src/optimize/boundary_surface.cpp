#include "boundary_surface.h"

#include <algorithm>
#include <cmath>

#include "error.h"
#include "hex_topology.h"

namespace hexnode {

using namespace vec3;

namespace {
double length2(const V3& a, const V3& b) { return dot(sub(a, b), sub(a, b)); }
V3 along(const V3& o, const V3& d, double t) { return {o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2]}; }
}  // namespace

V3 closest_point_on_triangle(const V3& p, const V3& a, const V3& b, const V3& c) {
    // The Voronoi regions of the corners, then of the edges, else the
    // inside (barycentric coordinates from the same dot products).
    const V3 ab = sub(b, a), ac = sub(c, a), ap = sub(p, a);
    const double d1 = dot(ab, ap), d2 = dot(ac, ap);
    if (d1 <= 0 && d2 <= 0) return a;
    const V3 bp = sub(p, b);
    const double d3 = dot(ab, bp), d4 = dot(ac, bp);
    if (d3 >= 0 && d4 <= d3) return b;
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) return along(a, ab, d1 / (d1 - d3));
    const V3 cp = sub(p, c);
    const double d5 = dot(ab, cp), d6 = dot(ac, cp);
    if (d6 >= 0 && d5 <= d6) return c;
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) return along(a, ac, d2 / (d2 - d6));
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) return along(b, sub(c, b), (d4 - d3) / ((d4 - d3) + (d5 - d6)));
    const double sum = va + vb + vc;
    if (!(sum > 0)) return a;  // degenerate (not reached: a flat triangle falls in an edge's region)
    const double v = vb / sum, w = vc / sum;
    return {a[0] + ab[0] * v + ac[0] * w, a[1] + ab[1] * v + ac[1] * w, a[2] + ab[2] * v + ac[2] * w};
}

BoundarySurface::BoundarySurface(const HexMesh& m) {
    const HexTopology t = hex_topology(m);
    std::vector<char> on(m.points.size(), 0);
    for (auto& f : t.faces) {
        if (!f.boundary()) continue;
        const auto& q = f.v;
        tri_.push_back({m.points[q[0]], m.points[q[1]], m.points[q[2]]});
        tri_.push_back({m.points[q[0]], m.points[q[2]], m.points[q[3]]});
        for (int v : q) on[v] = 1;
    }
    if (tri_.empty()) throw InputError("the mesh has no boundary face");
    V3 lo{HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
    for (size_t v = 0; v < m.points.size(); ++v)
        if (on[v])
            for (int j = 0; j < 3; ++j) lo[j] = std::min(lo[j], m.points[v][j]), hi[j] = std::max(hi[j], m.points[v][j]);
    diagonal_ = std::sqrt(length2(lo, hi));
}

V3 BoundarySurface::closest(const V3& p) const {
    V3 best = tri_.front()[0];
    double d = HUGE_VAL;
    for (auto& t : tri_) {
        const V3 c = closest_point_on_triangle(p, t[0], t[1], t[2]);
        const double e = length2(c, p);
        if (e < d) d = e, best = c;
    }
    return best;
}

double BoundarySurface::distance(const V3& p) const { return std::sqrt(length2(closest(p), p)); }

double BoundarySurface::farthest(const HexMesh& m) const {
    if (m.hexes.empty()) return 0;
    const HexTopology t = hex_topology(m);
    double far = 0;
    for (size_t v = 0; v < m.points.size(); ++v)
        if (t.boundary_vertex[v]) far = std::max(far, distance(m.points[v]));
    return diagonal_ > 0 ? far / diagonal_ : 0;
}

}  // namespace hexnode
