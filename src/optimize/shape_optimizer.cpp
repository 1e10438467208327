#include "shape_optimizer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <utility>
#include <vector>

#include "boundary_surface.h"
#include "error.h"
#include "hex_topology.h"
#include "mesh_optimizer.h"
#include "mesh_quality.h"
#include "untangler.h"
#include "vertex_search.h"

namespace hexnode {

namespace {
constexpr double kMinGain = 1e-4;  // a round that raises the minimum less ends the rounds
constexpr double kChord = 0.001;   // a boundary edge's midpoint may move this far off the surface (over the diagonal)

/// The elliptic untangler over `movable`, the boundary vertices among them
/// held on their constraints c.
UntangleResult untangle_on(HexMesh& m, const BoundaryFeatures& f, const std::vector<VertexConstraint>& c, const std::vector<int>& movable) {
    UntangleOptions u;
    u.constrained = [&](int x) { return c[x].kind != VertexConstraint::Kind::free; };
    u.constrain = [&](int x, const vec3::V3& p) { return f.project(c[x], p); };
    std::vector<int> all(m.hexes.size());
    for (size_t h = 0; h < m.hexes.size(); ++h) all[h] = static_cast<int>(h);
    return untangle(m, movable, all, u);
}

/// Steps boundary vertex x along its constraint c: in steps of a quarter of
/// `scale` down to a sixty-fourth, along the axes, each projected onto c, a
/// step kept where `value` falls, `allowed` holds and every hex at x keeps
/// at least `floor`, until `value` is at most `enough`. Returns the value
/// reached; `steps` counts the steps kept. Cost: at most 5 x 6 trials per
/// step kept, each a projection, `value`, `allowed` and x's hexes.
double step_vertex(HexMesh& m, const HexTopology& t, const BoundaryFeatures& f, const VertexConstraint& c, int x,
                   const std::function<double(const vec3::V3&)>& value, const std::function<bool(const vec3::V3&)>& allowed, double floor,
                   double scale, double enough, long& steps) {
    double now = value(m.points[x]);
    for (double h = scale / 4; h > scale / 100 && now > enough; h /= 2)
        for (bool moved = true; moved && now > enough;) {
            moved = false;
            for (int dir = 0; dir < 6 && !moved; ++dir) {
                vec3::V3 p = m.points[x];
                p[dir / 2] += dir % 2 ? -h : h;
                p = f.project(c, p);
                const double k = value(p);
                if (k >= now || !allowed(p)) continue;
                const vec3::V3 old = m.points[x];
                m.points[x] = p;
                if (min_scaled_jacobian(m, t.vertex_hexes[x]) >= floor) now = k, moved = true, ++steps;
                else m.points[x] = old;
            }
        }
    return now;
}

constexpr double kRestoreMargin = 0.5;  // degrees past the feature angle that a restored edge is brought to

/// The restoration (after the rounds): an edge of m's feature curves (its
/// two boundary quads on two patches, or on a crease of one: its ends on
/// the crease and its midpoint within kChord of it) whose quads meet below
/// the feature angle, as where a sheet's placement tilted one, is opened to
/// the angle plus kRestoreMargin where small moves can: each vertex of its
/// two quads but the corners in turn steps (step_vertex) while it opens the
/// edge, `admissible` holds and no edge restored before closes below the
/// angle. Returns the edges it opened past the angle. Cost per such edge:
/// step_vertex for at most 6 vertices.
long restore_curve_edges(HexMesh& m, const HexTopology& t, const BoundaryFeatures& f, const std::vector<VertexConstraint>& c,
                         const std::function<bool(int, const vec3::V3&)>& admissible, double floor, double scale) {
    const double below = std::cos(f.feature_angle() * M_PI / 180), target = std::cos((f.feature_angle() + kRestoreMargin) * M_PI / 180);
    const auto own = face_owners(t);
    auto patch = [&](int face) { return m.face_patch[own[face].first][own[face].second]; };
    std::vector<std::vector<std::pair<int, int>>> restored_at(m.points.size());  // the quads of the edges restored so far, at each of their vertices
    long restored = 0;
    for (size_t e = 0; e < t.edges.size(); ++e) {
        if (!t.edges[e].boundary) continue;
        const auto two = boundary_faces_at(t, static_cast<int>(e));
        if (two[0] < 0) continue;
        if (patch(two[0]) == patch(two[1])) {  // inside a patch: restored only along one of its creases
            const int a = t.edges[e].a, b = t.edges[e].b;
            const auto& ca = c[a].kind == VertexConstraint::Kind::curve ? c[a] : c[b];
            if (ca.kind != VertexConstraint::Kind::curve || ca.a != ca.b || ca.a != patch(two[0])) continue;
            const vec3::V3 mid = vec3::scale(vec3::add(m.points[a], m.points[b]), 0.5), on = vec3::sub(f.project(ca, mid), mid);
            if (std::sqrt(vec3::dot(on, on)) > kChord * f.diagonal()) continue;
        }
        const auto &q = t.faces[two[0]].v, &w = t.faces[two[1]].v;
        double cosine = quads_cosine(m, q, w);
        if (cosine <= below) continue;
        std::vector<int> around(q.begin(), q.end());
        around.insert(around.end(), w.begin(), w.end());
        std::sort(around.begin(), around.end());
        around.erase(std::unique(around.begin(), around.end()), around.end());
        long steps = 0;
        for (int x : around) {
            if (c[x].kind == VertexConstraint::Kind::corner) continue;
            auto keeps = [&](const vec3::V3& p) {
                if (!admissible(x, p)) return false;
                for (auto [g, r] : restored_at[x])
                    if (quads_cosine(m, t.faces[g].v, t.faces[r].v, x, p) > below) return false;
                return true;
            };
            cosine = step_vertex(m, t, f, c[x], x, [&](const vec3::V3& p) { return quads_cosine(m, q, w, x, p); }, keeps, floor, scale, target, steps);
            if (cosine <= target) break;
        }
        if (cosine <= below) {
            ++restored;
            for (int x : around) restored_at[x].emplace_back(two[0], two[1]);
        }
    }
    return restored;
}

constexpr double kCoverFrom = 0.004;  // a reference boundary sample this far from m's boundary (over the diagonal) is covered again
constexpr double kCoverTo = 0.003;    // to this distance, where moves can

/// The cover (after the restoration): each boundary sample of the reference
/// (its vertices, edge midpoints and triangle centroids, as the comparison
/// takes them) farther than kCoverFrom of the diagonal from m's boundary (a
/// sheet's placement moved the vertex that stood there, and the faces
/// around it now cut a bend of the surface) has m's four boundary vertices
/// nearest to it, corners excepted, step (step_vertex) while the quads at
/// the moving vertex come nearer to it and `admissible` holds, until they
/// pass within kCoverTo of it. Two passes (a second sees the surface the
/// first left). Returns the steps kept. Cost per pass: a grid over m's
/// boundary triangles, one query per reference sample, and per far one a
/// scan of m's boundary vertices and step_vertex for 4 of them.
long cover_reference_samples(HexMesh& m, const HexTopology& t, const BoundaryFeatures& f, const std::vector<VertexConstraint>& c,
                              const std::function<bool(int, const vec3::V3&)>& admissible, double floor, double scale) {
    const double from = kCoverFrom * f.diagonal(), to = kCoverTo * f.diagonal();
    // The distance from r to the quads at x (cut along a diagonal, as the
    // comparison cuts them), with x standing at p.
    auto near_quads = [&](const vec3::V3& r, int x, const vec3::V3& p) {
        double d = HUGE_VAL;
        for (int g : t.vertex_faces[x]) {
            if (!t.faces[g].boundary()) continue;
            std::array<vec3::V3, 4> q;
            for (int k = 0; k < 4; ++k) q[k] = t.faces[g].v[k] == x ? p : m.points[t.faces[g].v[k]];
            for (const auto& tri : {std::array{0, 1, 2}, std::array{0, 2, 3}}) {
                const vec3::V3 z = vec3::sub(closest_point_on_triangle(r, q[tri[0]], q[tri[1]], q[tri[2]]), r);
                d = std::min(d, std::sqrt(vec3::dot(z, z)));
            }
        }
        return d;
    };
    long steps = 0;
    for (int pass = 0; pass < 2; ++pass) {
        std::vector<std::array<vec3::V3, 3>> triangles;
        for (const auto& face : t.faces)
            if (face.boundary())
                for (const auto& tri : {std::array{0, 1, 2}, std::array{0, 2, 3}})
                    triangles.push_back({m.points[face.v[tri[0]]], m.points[face.v[tri[1]]], m.points[face.v[tri[2]]]});
        const TriangleIndex surface(std::move(triangles));
        for (const vec3::V3& r : f.samples()) {
            double d = surface.distance(r);
            if (d <= from) continue;
            std::vector<std::pair<double, int>> nearest;  // m's movable boundary vertices by their distance from r
            for (size_t x = 0; x < m.points.size(); ++x)
                if (t.boundary_vertex[x] && c[x].kind != VertexConstraint::Kind::corner) {
                    const vec3::V3 z = vec3::sub(m.points[x], r);
                    nearest.emplace_back(vec3::dot(z, z), static_cast<int>(x));
                }
            const size_t tried = std::min<size_t>(4, nearest.size());
            std::partial_sort(nearest.begin(), nearest.begin() + static_cast<long>(tried), nearest.end());
            for (size_t i = 0; i < tried && d > to; ++i) {
                const int x = nearest[i].second;
                d = std::min(d, step_vertex(m, t, f, c[x], x, [&](const vec3::V3& p) { return near_quads(r, x, p); },
                                            [&](const vec3::V3& p) { return admissible(x, p); }, floor, scale, to, steps));
            }
        }
    }
    return steps;
}
}  // namespace

UntangleResult untangle_keeping_shape(HexMesh& m, const BoundaryFeatures& f) {
    if (m.hexes.empty()) throw InputError("untangle: the mesh has no hexes");
    const HexTopology t = hex_topology(m);
    const auto c = f.constraints(m, t, nullptr, nullptr, true);
    std::vector<int> movable;
    for (size_t v = 0; v < m.points.size(); ++v)
        if (!t.vertex_hexes[v].empty() && c[v].kind != VertexConstraint::Kind::corner) movable.push_back(static_cast<int>(v));
    return untangle_on(m, f, c, movable);
}

UntangleResult untangle_interior(HexMesh& m) {
    if (m.hexes.empty()) throw InputError("untangle: the mesh has no hexes");
    const HexTopology t = hex_topology(m);
    std::vector<int> interior, all(m.hexes.size());
    for (size_t v = 0; v < m.points.size(); ++v)
        if (!t.boundary_vertex[v] && !t.vertex_hexes[v].empty()) interior.push_back(static_cast<int>(v));
    for (size_t h = 0; h < all.size(); ++h) all[h] = static_cast<int>(h);
    return untangle(m, interior, all);
}

ShapeOptimizeResult optimize_keeping_shape(HexMesh& m, const BoundaryFeatures& f, const ShapeOptimizeOptions& o) {
    if (m.hexes.empty()) throw InputError("optimize: the mesh has no hexes");
    if (o.rounds < 1 || o.rounds > 100) throw InputError("shape optimisation: rounds = " + std::to_string(o.rounds) + " outside 1..100");
    if (o.sweeps < 1 || o.sweeps > 1000) throw InputError("shape optimisation: sweeps = " + std::to_string(o.sweeps) + " outside 1..1000");
    if (o.max_iterations < 0 || o.max_iterations > 1000000)
        throw InputError("shape optimisation: max_iterations = " + std::to_string(o.max_iterations) + " outside 0..1000000");
    const auto t0 = std::chrono::steady_clock::now();
    ShapeOptimizeResult r;
    const HexTopology t = hex_topology(m);
    const auto c = f.constraints(m, t, nullptr, nullptr, true);  // the curves' turns pinned
    std::vector<int> movable;
    std::vector<std::vector<int>> at;
    std::vector<int> all(m.hexes.size());
    for (size_t h = 0; h < m.hexes.size(); ++h) all[h] = static_cast<int>(h);
    double scale = 0;
    for (auto& e : t.edges) scale += std::sqrt(vec3::dot(vec3::sub(m.points[e.a], m.points[e.b]), vec3::sub(m.points[e.a], m.points[e.b])));
    scale /= std::max<size_t>(1, t.edges.size());
    for (size_t v = 0; v < m.points.size(); ++v) {
        if (t.vertex_hexes[v].empty()) continue;
        switch (c[v].kind) {
            case VertexConstraint::Kind::corner: ++r.corners_fixed; break;
            case VertexConstraint::Kind::curve: ++r.curve_vertices; break;
            case VertexConstraint::Kind::surface: ++r.surface_vertices; break;
            case VertexConstraint::Kind::free: break;
        }
        if (c[v].kind == VertexConstraint::Kind::corner) continue;
        movable.push_back(static_cast<int>(v));
        at.push_back(t.vertex_hexes[v]);
    }
    // Put every boundary vertex on its constraint, undoing a move that
    // inverts one of its hexes.
    for (size_t v = 0; v < m.points.size(); ++v) {
        if (c[v].kind == VertexConstraint::Kind::free || t.vertex_hexes[v].empty()) continue;
        const auto old = m.points[v];
        const double before = min_scaled_jacobian(m, t.vertex_hexes[v]);
        m.points[v] = f.project(c[v], old);
        if (min_scaled_jacobian(m, t.vertex_hexes[v]) <= 0 && before > 0) m.points[v] = old;
    }
    r.before = min_scaled_jacobian(m);
    if (r.before <= 0) {
        // Inverted hexes: untangle first.
        const UntangleResult ur = untangle_on(m, f, c, movable);
        r.untangled = ur.ok;
        if (o.progress) o.progress(std::string("shape optimisation: ") + (ur.ok ? "untangled" : "could not untangle") + " the inverted hexes");
    }
    double best = min_scaled_jacobian(m);
    auto kept = m.points;
    VertexSearchOptions s;
    s.ceiling = 2;  // every vertex tries
    s.sweeps = o.sweeps;
    s.stop_when_valid = false;
    s.constrain = [&](int x, const vec3::V3& p) { return f.project(c[x], p); };
    // The chords: a boundary vertex may not take the midpoint of one of its
    // boundary edges farther from the reference's surface than kChord of
    // its diagonal, or than it was at the start where it was farther.
    std::vector<std::vector<std::pair<int, double>>> chords(m.points.size());  // boundary neighbour, allowed distance
    for (auto& e : t.edges) {
        if (!e.boundary) continue;
        const auto& a = m.points[e.a];
        const auto& b = m.points[e.b];
        const double d = f.distance({(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2});
        const double allowed = std::max(kChord * f.diagonal(), d);
        chords[e.a].emplace_back(e.b, allowed);
        chords[e.b].emplace_back(e.a, allowed);
    }
    // The feature curves: a boundary vertex may not make an edge of one
    // (both ends on the reference's feature curves or corners) that meets
    // the feature angle at the start (its two quads' normals that far
    // apart, feature_edges) meet it no more. Sliding a vertex along a
    // curved patch tilts its quads: bone lost 3 of its 173 feature samples
    // that way, the edges in place, their angles below 30 degrees. (Every
    // edge that meets the angle guarded, those off the curves too: cactus
    // 0.780 -> 0.762.)
    const double sharp = std::cos(f.feature_angle() * M_PI / 180);
    std::vector<std::vector<std::pair<int, int>>> keep_sharp(m.points.size());  // the two boundary faces of each such edge at a quad of x
    {
        auto on_curve = [&](int v) { return c[v].kind == VertexConstraint::Kind::curve || c[v].kind == VertexConstraint::Kind::corner; };
        const auto feature = feature_edges(m, t, f.feature_angle());
        for (size_t e = 0; e < t.edges.size(); ++e) {
            if (!feature[e] || !on_curve(t.edges[e].a) || !on_curve(t.edges[e].b)) continue;
            const auto two = boundary_faces_at(t, static_cast<int>(e));  // as feature_edges found them
            std::vector<int> touched;  // the vertices of either quad
            for (int g : two) touched.insert(touched.end(), t.faces[g].v.begin(), t.faces[g].v.end());
            std::sort(touched.begin(), touched.end());
            touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
            for (int x : touched) keep_sharp[x].emplace_back(two[0], two[1]);
        }
    }
    s.admissible = [&](int x, const vec3::V3& p) {
        for (auto [y, allowed] : chords[x]) {
            const auto& q = m.points[y];
            if (f.distance({(p[0] + q[0]) / 2, (p[1] + q[1]) / 2, (p[2] + q[2]) / 2}) > allowed) return false;
        }
        for (auto [g, h] : keep_sharp[x])
            if (quads_cosine(m, t.faces[g].v, t.faces[h].v, x, p) > sharp) return false;
        return true;
    };
    auto say = [&](const std::string& what) {
        if (!o.progress) return;
        char buf[160];
        std::snprintf(buf, sizeof buf, "shape optimisation round %d/%d: %s, minimum scaled Jacobian %.4f", r.rounds, o.rounds, what.c_str(),
                      min_scaled_jacobian(m));
        o.progress(buf);
    };
    for (int round = 0; round < o.rounds; ++round) {
        ++r.rounds;
        search_vertices(m, movable, at, all, scale, s);
        say("vertex search");
        if (o.max_iterations > 0) {
            OptimizeOptions lb;
            lb.fixed_boundary = true;
            lb.max_iterations = o.max_iterations;
            optimize_mesh(m, lb);
            say("interior L-BFGS");
        }
        const double q = min_scaled_jacobian(m);
        const bool gained = q > best + kMinGain;
        if (q > best) best = q, kept = m.points;
        if (!gained) break;
    }
    m.points = kept;
    r.after = best;
    if (o.restore && best > 0 && !m.face_patch.empty()) {
        r.edges_restored = restore_curve_edges(m, t, f, c, s.admissible, best, scale);
        r.cover_steps = cover_reference_samples(m, t, f, c, s.admissible, best, scale);
    }
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
}

}  // namespace hexnode
