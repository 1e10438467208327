// tutte_embedding.h - Tutte's barycentric embedding of a sphere triangulation.
//
// One face is pinned to a triangle, every other vertex sits at the mean of
// its neighbours. For a 3-connected planar graph (every sphere
// triangulation) the result is a straight-line drawing without crossings
// whose faces are convex (Tutte 1963). drawing.h draws it; local_mesh.h lifts
// it to the sphere for the hex mesh of a node.
#pragma once

#include <array>
#include <vector>

#include "triangulation.h"

namespace hexnode {

/// Tutte embedding: `outer` (a face, counter-clockwise) on a triangle of
/// circumradius 1 traversed clockwise, every other vertex at the mean of its
/// neighbours (Gauss-Seidel, at most 20,000 sweeps, until no vertex moves
/// by 1e-13). Precondition: t valid, outer one of its faces. Never throws.
/// Returns one point per vertex. Cost O(E) per sweep.
std::vector<std::array<double, 2>> tutte_embedding(const Triangulation& t, const std::array<int, 3>& outer);

}  // namespace hexnode
