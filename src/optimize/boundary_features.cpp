#include "boundary_features.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>
#include <string>

#include "boundary_surface.h"
#include "error.h"

namespace hexnode {

using namespace vec3;

namespace {

double length2(const V3& a, const V3& b) { return dot(sub(a, b), sub(a, b)); }

/// A boundary quad's unit outward normal (the cross product of its
/// diagonals), with vertex x at p (x = -1: none moved); zero for a
/// degenerate quad.
V3 quad_normal(const HexMesh& m, const std::array<int, 4>& q, int x = -1, const V3& p = {0, 0, 0}) {
    auto at = [&](int i) -> const V3& { return q[i] == x ? p : m.points[q[i]]; };
    V3 n = cross(sub(at(2), at(0)), sub(at(3), at(1)));
    const double l = std::sqrt(dot(n, n));
    if (l > 0)
        for (double& x : n) x /= l;
    return n;
}


/// The square of x's distance from the interval [a, b].
double box_gap2(double x, double a, double b) {
    const double d = x < a ? a - x : x > b ? x - b : 0.0;
    return d * d;
}

int find_root(std::vector<int>& parent, int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
}

}  // namespace

// ---------------------------------------------------------------------------
// TriangleIndex

TriangleIndex::TriangleIndex(std::vector<std::array<V3, 3>> triangles) : tri_(std::move(triangles)) {
    if (tri_.empty()) return;
    V3 hi;
    lo_ = hi = tri_[0][0];
    double size = 0;  // the mean longest edge, for the cell size
    for (auto& t : tri_) {
        for (auto& p : t)
            for (int j = 0; j < 3; ++j) lo_[j] = std::min(lo_[j], p[j]), hi[j] = std::max(hi[j], p[j]);
        size += std::sqrt(std::max({length2(t[0], t[1]), length2(t[1], t[2]), length2(t[2], t[0])}));
    }
    size /= static_cast<double>(tri_.size());
    const double diag = std::sqrt(length2(lo_, hi));
    // About two triangles across a cell, at most 64 cells along an axis.
    double c = std::max({2 * size, diag / 64, 1e-12});
    for (int j = 0; j < 3; ++j) {
        dim_[j] = std::max(1, std::min(64, static_cast<int>(std::ceil((hi[j] - lo_[j]) / c))));
        cell_[j] = std::max((hi[j] - lo_[j]) / dim_[j], 1e-12);
    }
    cells_.assign(static_cast<size_t>(dim_[0]) * dim_[1] * dim_[2], {});
    box_.reserve(tri_.size());
    for (size_t i = 0; i < tri_.size(); ++i) {
        V3 a = tri_[i][0], b = a;
        for (auto& p : tri_[i])
            for (int j = 0; j < 3; ++j) a[j] = std::min(a[j], p[j]), b[j] = std::max(b[j], p[j]);
        box_.push_back({a, b});
        const auto ca = cell_of(a), cb = cell_of(b);
        for (int x = ca[0]; x <= cb[0]; ++x)
            for (int y = ca[1]; y <= cb[1]; ++y)
                for (int z = ca[2]; z <= cb[2]; ++z) cells_[(static_cast<size_t>(x) * dim_[1] + y) * dim_[2] + z].push_back(static_cast<int>(i));
    }
}

std::array<int, 3> TriangleIndex::cell_of(const V3& p) const {
    std::array<int, 3> c;
    for (int j = 0; j < 3; ++j) c[j] = std::clamp(static_cast<int>(std::floor((p[j] - lo_[j]) / cell_[j])), 0, dim_[j] - 1);
    return c;
}

V3 TriangleIndex::closest(const V3& p) const {
    if (tri_.empty()) return p;
    // Rings of cells around p's (clamped) cell c, nearest first. A cell or
    // a triangle whose box is no nearer than the best so far is skipped (a
    // box is never farther than what it holds). Every cell beyond ring r
    // lies past one of the faces of ring r's block, so once the best is
    // nearer than the nearest such face, the rest cannot beat it.
    const auto c = cell_of(p);
    double best = HUGE_VAL;
    V3 at = p;
    auto visit = [&](int x, int y, int z) {
        const std::array<int, 3> k{x, y, z};
        double d = 0;
        for (int j = 0; j < 3; ++j) {
            const double a = lo_[j] + k[j] * cell_[j];
            d += box_gap2(p[j], a, a + cell_[j]);
        }
        if (d >= best) return;
        for (int i : cells_[(static_cast<size_t>(x) * dim_[1] + y) * dim_[2] + z]) {
            const auto& [blo, bhi] = box_[i];
            if (box_gap2(p[0], blo[0], bhi[0]) + box_gap2(p[1], blo[1], bhi[1]) + box_gap2(p[2], blo[2], bhi[2]) >= best) continue;
            const auto& t = tri_[i];
            const V3 q = closest_point_on_triangle(p, t[0], t[1], t[2]);
            if (const double e = length2(p, q); e < best) best = e, at = q;
        }
    };
    for (int r = 0;; ++r) {
        // The cells at Chebyshev distance r from c, within the grid.
        const int x0 = std::max(0, c[0] - r), x1 = std::min(dim_[0] - 1, c[0] + r);
        const int y0 = std::max(0, c[1] - r), y1 = std::min(dim_[1] - 1, c[1] + r);
        const int z0 = std::max(0, c[2] - r), z1 = std::min(dim_[2] - 1, c[2] + r);
        for (int x = x0; x <= x1; ++x)
            for (int y = y0; y <= y1; ++y) {
                if (std::abs(x - c[0]) == r || std::abs(y - c[1]) == r) {
                    for (int z = z0; z <= z1; ++z) visit(x, y, z);
                } else {
                    if (c[2] - r >= 0) visit(x, y, c[2] - r);
                    if (r > 0 && c[2] + r < dim_[2]) visit(x, y, c[2] + r);
                }
            }
        double reach = HUGE_VAL;  // p's distance to the nearest face of ring r's block with cells beyond it
        for (int j = 0; j < 3; ++j) {
            if (c[j] - r > 0) reach = std::min(reach, p[j] - (lo_[j] + (c[j] - r) * cell_[j]));
            if (c[j] + r < dim_[j] - 1) reach = std::min(reach, lo_[j] + (c[j] + r + 1) * cell_[j] - p[j]);
        }
        if (reach == HUGE_VAL || (reach > 0 && best <= reach * reach)) break;
    }
    return at;
}

double TriangleIndex::distance(const V3& p) const { return std::sqrt(length2(p, closest(p))); }

// ---------------------------------------------------------------------------
// Feature edges, patches, constraints

std::vector<V3> boundary_samples(const HexMesh& m, const HexTopology& t) {
    std::vector<V3> s;
    std::vector<char> on(m.points.size(), 0);
    for (const auto& f : t.faces) {
        if (!f.boundary()) continue;
        const V3 &p0 = m.points[f.v[0]], &p1 = m.points[f.v[1]], &p2 = m.points[f.v[2]], &p3 = m.points[f.v[3]];
        for (const auto& [u, w] : {std::pair(&p1, &p2), std::pair(&p2, &p3)})  // the two triangles' centroids
            s.push_back({(p0[0] + (*u)[0] + (*w)[0]) / 3, (p0[1] + (*u)[1] + (*w)[1]) / 3, (p0[2] + (*u)[2] + (*w)[2]) / 3});
        for (int v : f.v) on[v] = 1;
    }
    for (size_t v = 0; v < m.points.size(); ++v)
        if (on[v]) s.push_back(m.points[v]);
    for (const auto& e : t.edges)
        if (e.boundary) s.push_back(scale(add(m.points[e.a], m.points[e.b]), 0.5));
    return s;
}

std::vector<std::pair<int, int>> face_owners(const HexTopology& t) {
    std::vector<std::pair<int, int>> own(t.faces.size(), {-1, -1});
    for (size_t h = 0; h < t.hex_faces.size(); ++h)
        for (int lf = 0; lf < 6; ++lf) {
            const int f = t.hex_faces[h][lf];
            if (t.faces[f].boundary()) own[f] = {static_cast<int>(h), lf};
        }
    return own;
}

std::array<int, 2> boundary_faces_at(const HexTopology& t, int e) {
    std::array<int, 2> two{-1, -1};
    int k = 0;
    for (int f : t.edges[e].faces)
        if (t.faces[f].boundary() && k < 2) two[k++] = f;
    return k == 2 ? two : std::array<int, 2>{-1, -1};
}

double quads_cosine(const HexMesh& m, const std::array<int, 4>& q, const std::array<int, 4>& r, int x, const V3& p) {
    return dot(quad_normal(m, q, x, p), quad_normal(m, r, x, p));
}

std::vector<char> feature_edges(const HexMesh& m, const HexTopology& t, double angle_degrees) {
    const double limit = std::cos(angle_degrees * M_PI / 180);
    std::vector<char> feature(t.edges.size(), 0);
    for (size_t e = 0; e < t.edges.size(); ++e) {
        if (!t.edges[e].boundary) continue;
        const auto two = boundary_faces_at(t, static_cast<int>(e));
        if (two[0] < 0) continue;
        feature[e] = quads_cosine(m, t.faces[two[0]].v, t.faces[two[1]].v) <= limit;
    }
    return feature;
}

BoundaryFeatures::BoundaryFeatures(const HexMesh& m, double angle) : angle_(angle) {
    if (!(angle > 0 && angle < 180)) throw InputError("feature angle " + std::to_string(angle) + " outside (0, 180) degrees");
    const HexTopology t = hex_topology(m);
    const auto feature = feature_edges(m, t, angle);
    // Patches: boundary faces joined across edges that are not features.
    std::vector<int> parent(t.faces.size());
    std::iota(parent.begin(), parent.end(), 0);
    bool any = false;
    for (size_t e = 0; e < t.edges.size(); ++e) {
        if (!t.edges[e].boundary || feature[e]) continue;
        const auto two = boundary_faces_at(t, static_cast<int>(e));
        if (two[0] >= 0) parent[find_root(parent, two[0])] = find_root(parent, two[1]);
    }
    std::vector<int> patch_of(t.faces.size(), -1), id_of_root(t.faces.size(), -1);
    int patches = 0;
    for (size_t f = 0; f < t.faces.size(); ++f) {
        if (!t.faces[f].boundary()) continue;
        any = true;
        int& id = id_of_root[find_root(parent, static_cast<int>(f))];
        if (id < 0) id = patches++;
        patch_of[f] = id;
    }
    if (!any) throw InputError("the mesh has no boundary face");
    face_patch_.assign(m.hexes.size(), {-1, -1, -1, -1, -1, -1});
    for (size_t h = 0; h < m.hexes.size(); ++h)
        for (int lf = 0; lf < 6; ++lf) face_patch_[h][lf] = patch_of[t.hex_faces[h][lf]];
    // Each patch's triangles, each curve's segments, the corners.
    std::vector<std::vector<std::array<V3, 3>>> tris(patches);
    std::vector<std::set<int>> at(m.points.size());
    for (size_t f = 0; f < t.faces.size(); ++f) {
        if (patch_of[f] < 0) continue;
        const auto& q = t.faces[f].v;
        tris[patch_of[f]].push_back({m.points[q[0]], m.points[q[1]], m.points[q[2]]});
        tris[patch_of[f]].push_back({m.points[q[0]], m.points[q[2]], m.points[q[3]]});
        for (int v : q) at[v].insert(patch_of[f]);
    }
    std::vector<std::array<V3, 3>> all;
    for (auto& x : tris) all.insert(all.end(), x.begin(), x.end());
    surface_ = std::make_unique<TriangleIndex>(std::move(all));
    for (auto& x : tris) patch_index_.push_back(std::make_unique<TriangleIndex>(std::move(x)));
    std::map<std::pair<int, int>, std::vector<std::array<V3, 3>>> segs;
    for (size_t e = 0; e < t.edges.size(); ++e) {
        if (!feature[e]) continue;
        const auto two = boundary_faces_at(t, static_cast<int>(e));
        int a = patch_of[two[0]], b = patch_of[two[1]];  // a == b: a crease inside patch a
        if (a > b) std::swap(a, b);
        const V3 &p = m.points[t.edges[e].a], &q = m.points[t.edges[e].b];
        segs[{a, b}].push_back({p, q, q});
        ++curve_edges_;
    }
    // Turns: a curve vertex where its two feature edges meet at the feature
    // angle or more from straight is a corner of that curve.
    std::map<int, std::vector<int>> feature_at;  // vertex -> the other ends of its separating or crease feature edges
    for (size_t e = 0; e < t.edges.size(); ++e)
        if (feature[e]) feature_at[t.edges[e].a].push_back(t.edges[e].b), feature_at[t.edges[e].b].push_back(t.edges[e].a);
    const double straight = std::cos(angle * M_PI / 180);
    for (auto& [v, ends] : feature_at) {
        if (ends.size() != 2 || at[v].size() >= 3) continue;
        const V3 d0 = sub(m.points[v], m.points[ends[0]]), d1 = sub(m.points[ends[1]], m.points[v]);
        const double l = std::sqrt(dot(d0, d0) * dot(d1, d1));
        if (l > 0 && dot(d0, d1) / l <= straight) turns_.push_back({std::vector<int>(at[v].begin(), at[v].end()), m.points[v]});
    }
    for (auto& [k, s] : segs) curve_index_[k] = std::make_unique<TriangleIndex>(std::move(s));
    V3 lo{HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
    for (size_t v = 0; v < m.points.size(); ++v) {
        if (at[v].empty()) continue;
        for (int j = 0; j < 3; ++j) lo[j] = std::min(lo[j], m.points[v][j]), hi[j] = std::max(hi[j], m.points[v][j]);
        if (at[v].size() >= 3) corners_.push_back({std::vector<int>(at[v].begin(), at[v].end()), m.points[v]});
    }
    diagonal_ = std::sqrt(length2(lo, hi));
    on_crease_ = 1e-9 * diagonal_;
    samples_ = boundary_samples(m, t);
}

bool BoundaryFeatures::on_crease(int patch, const V3& p) const {
    auto it = curve_index_.find({patch, patch});
    return it != curve_index_.end() && it->second->distance(p) <= on_crease_;
}

void BoundaryFeatures::label(HexMesh& m) const {
    if (m.hexes.size() != face_patch_.size())
        throw InputError("label: the mesh has " + std::to_string(m.hexes.size()) + " hexes, the reference " + std::to_string(face_patch_.size()));
    m.face_patch = face_patch_;
}

std::vector<VertexConstraint> BoundaryFeatures::constraints(const HexMesh& m) const { return constraints(m, hex_topology(m)); }

std::vector<VertexConstraint> BoundaryFeatures::constraints(const HexMesh& m, const HexTopology& t, const std::vector<V3>* where,
                                                            std::vector<std::vector<int>>* patches, bool pin_turns) const {
    const auto& pos = where ? *where : m.points;
    if (m.face_patch.size() != m.hexes.size())
        throw InputError("constraints: the mesh's boundary faces carry no patch labels (" + std::to_string(m.face_patch.size()) + " for " +
                         std::to_string(m.hexes.size()) + " hexes)");
    std::vector<std::vector<int>> at(m.points.size());
    for (size_t h = 0; h < m.hexes.size(); ++h)
        for (int lf = 0; lf < 6; ++lf) {
            const int f = t.hex_faces[h][lf], p = m.face_patch[h][lf];
            if (!t.faces[f].boundary() || p < 0) continue;
            for (int v : t.faces[f].v) at[v].push_back(p);
        }
    std::vector<VertexConstraint> c(m.points.size());
    for (size_t v = 0; v < m.points.size(); ++v) {
        auto& s = at[v];
        std::sort(s.begin(), s.end());
        s.erase(std::unique(s.begin(), s.end()), s.end());
        auto& x = c[v];
        if (s.empty()) continue;
        if (s.size() == 1) {
            x.kind = VertexConstraint::Kind::surface;
            x.a = s[0];
            if (on_crease(s[0], pos[v])) x.kind = VertexConstraint::Kind::curve, x.b = s[0];
        } else if (s.size() == 2 && curve_index_.count({s[0], s[1]})) {
            x.kind = VertexConstraint::Kind::curve;
            x.a = s[0], x.b = s[1];
        } else {
            // A corner: the reference's with the same patches nearest to v;
            // else v stays where it is.
            x.kind = VertexConstraint::Kind::corner;
            x.at = pos[v];
            double best = HUGE_VAL;
            for (auto& k : corners_)
                if (k.patches == s)
                    if (double d = length2(k.at, pos[v]); d < best) best = d, x.at = k.at;
        }
        if (pin_turns && x.kind == VertexConstraint::Kind::curve)
            for (auto& k : turns_)  // at a turn of its curve: a corner
                if (k.patches == s && length2(k.at, pos[v]) <= on_crease_ * on_crease_) {
                    x.kind = VertexConstraint::Kind::corner;
                    x.at = k.at;
                    break;
                }
    }
    if (patches) *patches = std::move(at);
    return c;
}

VertexConstraint BoundaryFeatures::off_corner(const std::vector<int>& patches, const V3& p) const {
    VertexConstraint best;
    double d = HUGE_VAL;
    for (size_t i = 0; i < patches.size(); ++i)
        for (size_t j = i + 1; j < patches.size(); ++j)
            if (auto it = curve_index_.find({patches[i], patches[j]}); it != curve_index_.end())
                if (const double x = it->second->distance(p); x < d) {
                    d = x;
                    best.kind = VertexConstraint::Kind::curve, best.a = patches[i], best.b = patches[j];
                }
    if (best.kind == VertexConstraint::Kind::curve) return best;
    for (int a : patches)
        if (const double x = patch_index_.at(a)->distance(p); x < d) {
            d = x;
            best.kind = VertexConstraint::Kind::surface, best.a = a;
        }
    return best;
}

V3 BoundaryFeatures::project(const VertexConstraint& c, const V3& p) const {
    switch (c.kind) {
        case VertexConstraint::Kind::free: return p;
        case VertexConstraint::Kind::surface: return patch_index_.at(c.a)->closest(p);
        case VertexConstraint::Kind::curve: return curve_index_.at({c.a, c.b})->closest(p);
        case VertexConstraint::Kind::corner: return c.at;
    }
    return p;
}

void inherit_face_patches(HexMesh& out, const HexTopology& t, int old_vertices, int old_hexes) {
    out.face_patch.resize(out.hexes.size(), {-1, -1, -1, -1, -1, -1});
    const auto own = face_owners(t);
    std::vector<int> todo;  // boundary faces of new hexes
    for (size_t f = 0; f < t.faces.size(); ++f)
        if (own[f].first >= old_hexes) todo.push_back(static_cast<int>(f));
    auto label = [&](int f) -> int& { return out.face_patch[own[f].first][own[f].second]; };
    for (bool first_side_only : {true, false}) {
        for (bool changed = true; changed;) {
            changed = false;
            for (int f : todo) {
                if (label(f) >= 0) continue;
                const auto& q = t.faces[f].v;
                for (int k = 0; k < 4 && label(f) < 0; ++k) {
                    const int a = q[k], b = q[(k + 1) % 4];
                    if (first_side_only && (a >= old_vertices || b >= old_vertices)) continue;
                    const auto two = boundary_faces_at(t, t.edge_between(a, b));
                    if (two[0] < 0) continue;
                    const int g = two[0] == f ? two[1] : two[0];
                    if (label(g) >= 0) label(f) = label(g), changed = true;
                }
            }
        }
    }
}

}  // namespace hexnode
