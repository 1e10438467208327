// vertex_search.h - a pattern search over vertex positions that raises the
// smallest scaled Jacobian of the hexes at each vertex, one vertex at a time.
//
// Each movable vertex x tries the six axis moves of a step (a quarter of
// `scale`, halved on failure down to 1e-4 of it; with a constraint at most
// 1000 moves per step), each taken when it raises
// the smallest scaled Jacobian of x's hexes; with a constraint, each trial
// position is first put where the constraint says (BoundaryFeatures'
// projection: onto a patch, a curve or a corner). Every accepted move raises
// the minimum over x's hexes and leaves every other hex as it was, so the
// smallest scaled Jacobian of any set of hexes never falls.
//
// A trial position of x changes only the corners that x is at or joined to
// (4 of each hex's 8); the others bound what x can reach. A trial is
// rejected at the first moving corner no better than the best so far (the one
// that rejected the last trial is tried first), and a
// vertex whose fixed corners already bound it is left at once. The accepted
// moves, hence the result, are those of evaluating every corner of every
// trial (a minimum is exact in any order).
#pragma once

#include <functional>
#include <vector>

#include "hex_mesh.h"

namespace hexnode {

struct VertexSearchOptions {
    /// A vertex whose hexes' smallest scaled Jacobian is above this is left
    /// where it is (untangling: 0.2; optimising: above 1, none is left).
    double ceiling = 0.2;
    int sweeps = 40;               ///< sweeps over the movable vertices at most
    bool stop_when_valid = true;   ///< stop as soon as no hex of `hexes` is inverted
    /// Where a trial position of vertex x goes (null: where it is tried).
    std::function<vec3::V3(int x, const vec3::V3& p)> constrain;
    /// Whether vertex x may go to p (after constrain; null: anywhere).
    std::function<bool(int x, const vec3::V3& p)> admissible;
};

/// Move `movable` (indices into m.points; vertex_hexes[i] lists the hexes at
/// movable[i]) by the search above, sweeping until, with stop_when_valid,
/// every hex of `hexes` has all corners positive, or until a sweep improves
/// nothing. Returns whether every hex of `hexes` is then valid. Never
/// throws for indices in range. Cost per sweep O(movable x trials x 32
/// corners), about 100 trials a vertex.
bool search_vertices(HexMesh& m, const std::vector<int>& movable, const std::vector<std::vector<int>>& vertex_hexes, const std::vector<int>& hexes,
                     double scale, const VertexSearchOptions& o = {});

}  // namespace hexnode
