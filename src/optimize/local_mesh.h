// local_mesh.h - the hex mesh of the star of a node, and the spherical
// embedding it needs.
//
// One hex per triangle (a, b, c) of T: corner 0 is the centre, corners 1, 3,
// 4 the points of T's vertices a, b, c (the mesh edges at the node), corners
// 2, 5, 7 the points of T's edges ab, ac, bc (the mesh faces at the node),
// corner 6 the point of the triangle (the far corner). With T's vertices on
// the unit sphere, edge points at radius sqrt 2 and triangle points at radius
// sqrt 3, the octahedron gives eight unit cubes. The points are then
// optimised (see local_mesh).
#pragma once

#include <array>
#include <vector>

#include "hex_mesh.h"
#include "triangulation.h"

namespace hexnode {

/// Unit vectors, one per vertex of t, such that every face (a, b, c),
/// counter-clockwise, has det(u_a, u_b, u_c) > 0: a Tutte embedding lifted to
/// the sphere by inverse stereographic projection, relaxed until valid (each
/// vertex moved to the normalised mean of its neighbours, with re-centring),
/// then evened out with an inverse-square repulsion added, keeping the
/// configuration whose flattest face (smallest det) is the largest. (The
/// mean alone gathers the vertices into clusters: for (2,0,6) into two
/// antipodal points, every hex flat.)
/// Throws InputError if no valid embedding was reached. Cost O(n^2) per
/// sweep, a few thousand sweeps.
std::vector<std::array<double, 3>> spherical_embedding(const Triangulation& t);

/// The star of a node of type t: 1 + n + E + F points, F hexes, none
/// inverted (checked; throws InputError otherwise). Its points are first
/// placed as above on the embedding whose star has the best minimum scaled
/// Jacobian among the evening-out sweeps; with `optimised` (the default)
/// the minimum is then maximised over every point, the boundary free
/// (optimize_mesh, 500 evaluations a step): every type with n <= 10 then
/// has min SJ >= 0.55, against 0.0001 placed (185 of 306 below 0.1).
/// Cost: about 1 ms placed, 60 ms optimised, for n <= 10.
HexMesh local_mesh(const Triangulation& t, bool optimised = true);

}  // namespace hexnode
