// boundary_surface.h - the boundary surface of a hex mesh as triangles, with
// closest-point queries.
//
// Each boundary quad q0 q1 q2 q3 (hex_topology.h's outward corner order) is
// cut along its diagonal q0-q2 into the triangles (q0, q1, q2) and
// (q0, q2, q3). The positions are copied: the surface stays where the mesh
// was when it was built, whatever happens to the mesh afterwards. Queries
// are brute force over the triangles (the surfaces of the meshes at hand
// have a few thousand); a spatial index would pay off beyond that.
#pragma once

#include <array>
#include <vector>

#include "hex_mesh.h"

namespace hexnode {

class BoundarySurface {
public:
    /// The boundary of m (quads with collapsed diagonals give degenerate
    /// triangles, which the queries handle). Throws InputError when m has no
    /// boundary face. Cost O(hexes log hexes).
    explicit BoundarySurface(const HexMesh& m);

    size_t triangles() const { return tri_.size(); }
    /// The length of the diagonal of the surface's bounding box (> 0 unless
    /// every boundary vertex is at one point).
    double diagonal() const { return diagonal_; }
    /// The point of the surface closest to p. Cost O(triangles).
    vec3::V3 closest(const vec3::V3& p) const;
    /// The distance from p to the surface. Cost O(triangles).
    double distance(const vec3::V3& p) const;
    /// The largest distance from the surface of a boundary vertex of m (a
    /// vertex on a boundary face), over diagonal(); 0 for a mesh without
    /// hexes. Cost O(hexes log hexes + boundary vertices x triangles).
    double farthest(const HexMesh& m) const;

private:
    std::vector<std::array<vec3::V3, 3>> tri_;
    double diagonal_ = 0;
};

/// The point of the triangle a, b, c closest to p (by the region of p's
/// projection: inside, on an edge, or at a corner; a degenerate triangle
/// gives a point of its edges). Cost O(1).
vec3::V3 closest_point_on_triangle(const vec3::V3& p, const vec3::V3& a, const vec3::V3& b, const vec3::V3& c);

}  // namespace hexnode
