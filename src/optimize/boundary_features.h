// boundary_features.h - the shape of a hex mesh's boundary that a
// decomposition must keep: its patches, feature curves and corners, and the
// projection of a point onto each.
//
// Feature edges. A boundary edge is a feature edge when the outward normals
// of its two boundary quads (each the cross product of the quad's
// diagonals) differ by the feature angle or more (default 30 degrees).
//
// Patches. The boundary quads, joined across the edges that are not feature
// edges, fall into connected patches; patch ids are 0.. in the order of the
// first boundary face of each (hex_topology.h's face order). A feature curve
// is where two patches meet: the feature edges between patches a < b. A
// corner is a boundary vertex with quads of three or more patches. A
// feature edge with the same patch a on both sides (a crease that fades out
// inside a patch) separates nothing: it is kept as the curve a|a, and a
// vertex on it is recognised by its position.
//
// Labels. A mesh carries the patch of each boundary face in
// HexMesh::face_patch (per hex and local face, -1 for an interior face).
// label() gives the reference mesh its own; inflate_sheet (sheet.h) gives
// the boundary faces of its new hexes the label of a neighbour
// (inherit_face_patches). From the labels, each boundary vertex of a
// descendant mesh gets its constraint (constraints()):
//
//   patches at the vertex | constraint | where project() puts a point
//   ----------------------+------------+------------------------------------
//   none (interior)       | free       | where it is
//   one, a                | surface    | the closest point of patch a (the
//                         |            | reference's quads, cut into triangles)
//   one, a, on a crease   | curve a|a  | the closest point of a's creases
//   two, a < b            | curve      | the closest point of curve a|b; where
//                         |            | the reference has no such curve, the
//                         |            | vertex is fixed (a corner)
//   one or two, at a turn | corner     | the turn (where the curve's two edges
//   of their curve, when  |            | meet at the feature angle or more)
//   turns are pinned      |            |
//   three or more         | corner     | the reference's corner with the same
//                         |            | patches nearest to the vertex (or
//                         |            | the vertex itself where none)
//
// Every query is answered from the reference's positions, copied at
// construction: a mesh moved afterwards does not move its target.
#pragma once

#include <array>
#include <cstddef>
#include <map>
#include <memory>
#include <utility>
#include <vector>

#include "hex_mesh.h"
#include "hex_topology.h"

namespace hexnode {

/// Closest points on a fixed set of triangles (a segment is a triangle with
/// two equal corners), by a uniform grid over their bounding box.
class TriangleIndex {
public:
    /// Indexes `triangles` (may be empty: closest() then returns p). Cost
    /// O(triangles x the cells each covers).
    explicit TriangleIndex(std::vector<std::array<vec3::V3, 3>> triangles);
    /// The point of the triangles closest to p (exact: the first found of
    /// the nearest). Cost: the triangles, in the grid cells within the
    /// answer's distance of p, whose bounding boxes are nearer than the best
    /// found so far.
    vec3::V3 closest(const vec3::V3& p) const;
    double distance(const vec3::V3& p) const;
    bool empty() const { return tri_.empty(); }

private:
    std::vector<std::array<vec3::V3, 3>> tri_;
    std::vector<std::pair<vec3::V3, vec3::V3>> box_;  // each triangle's bounding box (low, high corner)
    vec3::V3 lo_{}, cell_{1, 1, 1};
    std::array<int, 3> dim_{1, 1, 1};
    std::vector<std::vector<int>> cells_;
    std::array<int, 3> cell_of(const vec3::V3& p) const;
};

/// The feature edges of m (by edge id of t = hex_topology(m)): boundary
/// edges whose two boundary quads' normals differ by angle_degrees or more.
/// Cost O(faces).
std::vector<char> feature_edges(const HexMesh& m, const HexTopology& t, double angle_degrees);

/// The samples of m's boundary that shape_comparison.h measures: its
/// boundary vertices, the midpoints of its boundary edges and the centroids
/// of each boundary quad's two triangles (cut along the diagonal from its
/// first vertex). Cost O(boundary faces).
std::vector<vec3::V3> boundary_samples(const HexMesh& m, const HexTopology& t);

/// The hex and local face (HexMesh::face_patch's indices) of each boundary
/// face of t, by face id; {-1, -1} for an interior face. Cost O(hexes).
std::vector<std::pair<int, int>> face_owners(const HexTopology& t);

/// The first two boundary faces at edge e of t (face ids), or {-1, -1}
/// where it has fewer. Cost O(faces at e).
std::array<int, 2> boundary_faces_at(const HexTopology& t, int e);

/// The cosine of the angle between the unit normals of boundary quads q
/// and r (each the cross product of its diagonals, as feature_edges has
/// it), with vertex x standing at p (x = -1: every vertex where it is); 0
/// where a quad is degenerate. Their common edge is a feature edge at angle
/// a exactly when this is <= cos(a). Cost O(1).
double quads_cosine(const HexMesh& m, const std::array<int, 4>& q, const std::array<int, 4>& r, int x = -1, const vec3::V3& p = {0, 0, 0});

struct VertexConstraint {
    enum class Kind : unsigned char { free, surface, curve, corner };
    Kind kind = Kind::free;
    int a = -1, b = -1;   ///< surface: patch a; curve: patches a < b
    vec3::V3 at{0, 0, 0};  ///< corner: its position
};

class BoundaryFeatures {
public:
    /// The patches, curves and corners of `reference`'s boundary. Throws
    /// InputError for a mesh without boundary faces or an angle outside
    /// (0, 180). Cost O(hexes log hexes).
    explicit BoundaryFeatures(const HexMesh& reference, double feature_angle_degrees = 30);

    double feature_angle() const { return angle_; }
    int patches() const { return static_cast<int>(patch_index_.size()); }
    /// Feature curves (pairs of patches that meet), their edges, corners.
    int curves() const { return static_cast<int>(curve_index_.size()); }
    long curve_edges() const { return curve_edges_; }
    int corners() const { return static_cast<int>(corners_.size()); }
    /// The reference's bounding box diagonal (boundary vertices).
    double diagonal() const { return diagonal_; }
    /// The reference's boundary samples (boundary_samples).
    const std::vector<vec3::V3>& samples() const { return samples_; }

    /// Sets m.face_patch to the reference's labels. m must have the
    /// reference's hexes (else InputError). Cost O(hexes).
    void label(HexMesh& m) const;
    /// Each vertex's constraint in m, from m.face_patch (sized like
    /// m.hexes, else InputError). Cost O(hexes log hexes).
    std::vector<VertexConstraint> constraints(const HexMesh& m) const;
    /// The same with m's topology at hand; `where` (may be null: m.points)
    /// gives the positions by which a vertex is placed on a crease or at a
    /// corner (an inflation passes those its copies came from).
    /// `patches` (may be null) receives each vertex's patches, sorted; with
    /// pin_turns a curve vertex at a turn of its curve is a corner (the
    /// shape optimisation pins them; an inflation lets copies leave them).
    std::vector<VertexConstraint> constraints(const HexMesh& m, const HexTopology& t, const std::vector<vec3::V3>* where = nullptr,
                                              std::vector<std::vector<int>>* patches = nullptr, bool pin_turns = false) const;
    /// For a vertex at a corner that another copy of it keeps (an inflation
    /// through a corner): the curve between two of its `patches` nearest to
    /// p, else the nearest of their surfaces. Cost: one closest-point query
    /// per candidate.
    VertexConstraint off_corner(const std::vector<int>& patches, const vec3::V3& p) const;
    /// Whether p lies on a crease of patch `patch` (within 1e-9 of the diagonal).
    bool on_crease(int patch, const vec3::V3& p) const;
    /// p projected as the table above says. Cost: one closest-point query.
    vec3::V3 project(const VertexConstraint& c, const vec3::V3& p) const;
    /// The distance of p from the reference's boundary (all patches).
    double distance(const vec3::V3& p) const { return surface_->distance(p); }

private:
    double angle_ = 30, diagonal_ = 0, on_crease_ = 0;
    std::vector<vec3::V3> samples_;
    long curve_edges_ = 0;
    std::vector<std::array<int, 6>> face_patch_;
    std::vector<std::unique_ptr<TriangleIndex>> patch_index_;
    std::unique_ptr<TriangleIndex> surface_;  // every patch's triangles
    std::map<std::pair<int, int>, std::unique_ptr<TriangleIndex>> curve_index_;
    struct Corner {
        std::vector<int> patches;  // sorted
        vec3::V3 at;
    };
    std::vector<Corner> corners_;
    std::vector<Corner> turns_;  // where a curve turns by the feature angle or more
};

/// After an inflation: the boundary faces of out's hexes from old_hexes on
/// (the new ones) take the patch of a neighbouring boundary face, first
/// across an edge whose two ends are vertices below old_vertices (the
/// sheet's first side, where the vertices keep their numbers), then across
/// any edge. out.face_patch must hold the old hexes' labels (it is resized
/// to out.hexes); t = hex_topology(out). Cost O(new faces x rounds).
void inherit_face_patches(HexMesh& out, const HexTopology& t, int old_vertices, int old_hexes);

}  // namespace hexnode
