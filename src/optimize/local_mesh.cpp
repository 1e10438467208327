#include "local_mesh.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

#include "tutte_embedding.h"
#include "error.h"
#include "mesh_optimizer.h"
#include "mesh_quality.h"

namespace hexnode {

namespace {
using vec3::V3;
using vec3::add;
using vec3::dot;
using vec3::scale;
V3 unit(V3 a) { return scale(a, 1.0 / std::sqrt(dot(a, a))); }
double det(const V3& a, const V3& b, const V3& c) {
    return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
}

/// The smallest det(u_a, u_b, u_c) over the faces: the volume of the
/// flattest face's tetrahedron with the centre (1/(2 sqrt 2) ~ 0.35 for the
/// octahedron's).
double flattest(const Triangulation& t, const std::vector<V3>& u) {
    double q = 1e300;
    for (auto& f : t.faces()) q = std::min(q, det(u[f[0]], u[f[1]], u[f[2]]));
    return q;
}

/// L-BFGS evaluations per continuation step when a local mesh is optimised.
constexpr int kLocalMeshEvaluations = 500;

/// The weight of the repulsion in the sweeps that even out a valid embedding.
constexpr double kRepulsion = 0.05;

int bad_faces(const Triangulation& t, const std::vector<V3>& u) {
    int bad = 0;
    for (auto& f : t.faces())
        if (!(det(u[f[0]], u[f[1]], u[f[2]]) > 1e-12)) ++bad;
    return bad;
}
}  // namespace

namespace {

/// How good a valid embedding is (larger is better).
using Quality = std::function<double(const std::vector<V3>&)>;

/// One attempt with `outer` as the outer face of the Tutte embedding;
/// returns the number of faces left inverted (0: success) and the vectors
/// (once valid, those of the sweeps' best `quality`).
int embed_from(const Triangulation& t, const std::array<int, 3>& outer, double alpha, const Quality& quality, std::vector<V3>& result) {
    const int n = t.n();
    auto faces = t.faces();
    // Tutte embedding (outer face traversed clockwise in the plane: seen from
    // the sphere's outside after the projection it turns counter-clockwise).
    auto p = tutte_embedding(t, outer);
    // Inverse stereographic projection; the scale puts the mean height near 0.
    auto lift = [&](double s) {
        std::vector<V3> u(n);
        for (int v = 0; v < n; ++v) {
            double x = p[v][0] * s, y = p[v][1] * s, r = x * x + y * y;
            u[v] = {2 * x / (r + 1), 2 * y / (r + 1), (1 - r) / (r + 1)};
        }
        return u;
    };
    double lo = 0.01, hi = 100;
    for (int it = 0; it < 60; ++it) {
        double mid = std::sqrt(lo * hi), z = 0;
        for (auto& x : lift(mid)) z += x[2];
        (z > 0 ? lo : hi) = mid;
    }
    auto u = lift(std::sqrt(lo * hi));
    // Orientation: if most faces are negative, mirror.
    long neg = 0;
    for (auto& f : faces) neg += det(u[f[0]], u[f[1]], u[f[2]]) < 0;
    if (2 * neg > static_cast<long>(faces.size()))
        for (auto& x : u) x[2] = -x[2];
    // One relaxation sweep: each vertex moves towards the normalised mean of
    // its neighbours, then all are re-centred on the sphere.
    auto sweep = [&](const std::vector<V3>& from, double repulsion) {
        std::vector<V3> nu(n);
        for (int v = 0; v < n; ++v) {
            V3 s{0, 0, 0};
            for (int w : t.neighbours(v)) s = add(s, from[w]);
            V3 target = add(scale(from[v], 1 - alpha), scale(unit(s), alpha));
            if (repulsion > 0) {
                // The push is at most `repulsion` long: near-coincident
                // vertices would otherwise be thrown across the sphere.
                V3 push{0, 0, 0};
                for (int w = 0; w < n; ++w) {
                    if (w == v) continue;
                    const V3 d = add(from[v], scale(from[w], -1));
                    const double r2 = std::max(dot(d, d), 1e-12);
                    push = add(push, scale(d, 1 / (n * r2 * std::sqrt(r2))));
                }
                const double len = std::sqrt(dot(push, push));
                target = add(target, scale(push, repulsion / std::max(len, 1.0)));
            }
            nu[v] = unit(target);
        }
        V3 c{0, 0, 0};
        for (auto& x : nu) c = add(c, x);
        c = scale(c, 1.0 / n);
        for (auto& x : nu) x = unit(add(x, scale(c, -1)));
        return nu;
    };
    // Relax, keeping the configuration with the fewest inverted faces seen.
    auto best = u;
    int best_bad = bad_faces(t, u);
    for (int it = 0; it < 3000 && best_bad > 0; ++it) {
        u = sweep(u, 0);
        int b = bad_faces(t, u);
        if (b < best_bad) best_bad = b, best = u;
    }
    // Once valid, even out the shapes: sweeps that also push every vertex
    // away from the others (an inverse-square repulsion, which the mean of
    // the neighbours alone lacks: it gathers the vertices into clusters),
    // keeping the best configuration.
    if (best_bad == 0) {
        u = best;
        double best_q = quality(u);
        for (int it = 0; it < 400; ++it) {
            u = sweep(u, kRepulsion);
            if (bad_faces(t, u) != 0) continue;
            const double q = quality(u);
            if (q > best_q) best_q = q, best = u;
        }
    }
    result = best;
    return best_bad;
}

}  // namespace

namespace {
/// Tries the outer faces in turn, largest degree sum first (a
/// well-connected outer face spreads the drawing best), with three
/// relaxation rates; the first valid embedding is returned.
std::vector<V3> embedding(const Triangulation& t, const Quality& quality) {
    auto faces = t.faces();
    std::stable_sort(faces.begin(), faces.end(), [&](auto& a, auto& b) {
        return t.degree(a[0]) + t.degree(a[1]) + t.degree(a[2]) > t.degree(b[0]) + t.degree(b[1]) + t.degree(b[2]);
    });
    int least = 1 << 30;
    for (double alpha : {0.5, 0.15, 0.9})
        for (size_t i = 0; i < faces.size() && i < 64; ++i) {
            std::vector<V3> u;
            int bad = embed_from(t, faces[i], alpha, quality, u);
            if (bad == 0) return u;
            least = std::min(least, bad);
        }
    throw InputError("no spherical embedding found (at best " + std::to_string(least) + " faces stay inverted)");
}

/// The star of t's node on the unit vectors u (see local_mesh.h).
HexMesh star(const Triangulation& t, const std::vector<V3>& u) {
    HexMesh m;
    m.points.push_back({0, 0, 0});
    for (auto& x : u) m.points.push_back(x);
    std::map<std::pair<int, int>, int> edge_point;
    auto ep = [&](int a, int b) {
        auto key = std::minmax(a, b);
        auto it = edge_point.find(key);
        if (it != edge_point.end()) return it->second;
        int id = static_cast<int>(m.points.size());
        m.points.push_back(scale(unit(add(u[a], u[b])), std::sqrt(2.0)));
        edge_point[key] = id;
        return id;
    };
    for (auto& f : t.faces()) {
        const int a = f[0], b = f[1], c = f[2];
        const int pf = static_cast<int>(m.points.size());
        m.points.push_back(scale(unit(add(add(u[a], u[b]), u[c])), std::sqrt(3.0)));
        // Corner 0 centre; frame (1, 3, 4) = (a, b, c); 2 = ab, 5 = ac, 7 = bc, 6 = face.
        std::array<int, 8> h{0, 1 + a, ep(a, b), 1 + b, 1 + c, ep(a, c), pf, ep(b, c)};
        m.hexes.push_back(h);
    }
    return m;
}
}  // namespace

std::vector<std::array<double, 3>> spherical_embedding(const Triangulation& t) {
    return embedding(t, [&](const std::vector<V3>& u) { return flattest(t, u); });
}

HexMesh local_mesh(const Triangulation& t, bool optimised) {
    auto m = star(t, embedding(t, [&](const std::vector<V3>& u) { return min_scaled_jacobian(star(t, u)); }));
    auto inv = inverted_hexes(m);
    if (!inv.empty()) throw InputError("local mesh: " + std::to_string(inv.size()) + " hexes would be inverted");
    if (optimised) {
        OptimizeOptions o;
        o.max_iterations = kLocalMeshEvaluations;
        optimize_mesh(m, o);  // never worse than its start, never inverted
    }
    return m;
}

}  // namespace hexnode
