// sheet.h - sheets of a hex mesh: grown from a partial sheet (the paper's
// Algorithm 2, PropagateCut), checked, and inflated (pillowed).
//
// A sheet is a set of interior quad faces forming a manifold surface whose
// boundary lies on the mesh boundary. At a vertex v the sheet's faces are
// edges of v's link (T(v) for an interior v: one vertex per mesh edge at v,
// one edge per face at v); the sheet is manifold at v when they form one
// simple cycle (v interior) or one simple path between two boundary edges
// (v on the boundary). Inflating the sheet doubles its vertices, one copy
// per side, and puts one new hex on every sheet face: a node v the sheet
// crosses along a cycle C of T(v) becomes the two nodes T1 and T2 of the
// split of T(v) along C.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "hex_mesh.h"
#include "hex_topology.h"

namespace hexnode {

struct GrownSheet {
    bool ok = false;
    std::vector<int> faces;      ///< face ids (hex_topology.h), sorted
    std::vector<int> closed_at;  ///< vertices where a link path closed the sheet (Put-v-In-S)
    std::vector<int> turned_at;  ///< regular edges where the sheet turned instead of crossing itself
    std::string failure;         ///< why not, naming the vertex or edge, when !ok
    int failure_vertex = -1;
    int backtracks = 0;          ///< other closures tried after a failure (at most grow_sheet's budget)
};

/// Ranks a way of closing the sheet at interior vertex v: `cycle` lists the
/// mesh vertices at the other ends of the edges the closed sheet would cross
/// at v, in order around v. Lower is better.
using ClosureScore = std::function<double(int v, const std::vector<int>& cycle)>;

/// Grow the partial sheet `seed` (face ids): add the parallel face across
/// every regular edge on the sheet's boundary (unless that face would make
/// the sheet cross itself: with `turn` the sheet then turns at the edge,
/// else the growth fails), and at every vertex where the sheet ends on
/// singular edges close it by a path in the vertex's link avoiding the
/// sheet (the paper's Put-v-In-S): the shortest, or with `score` the best
/// ranked of the simple paths at most 3 longer (at most 64 tried), one
/// vertex at a time with the straight growth propagated after each
/// closure, the neighbours of a closed vertex along singular edges first
/// (so that closures along a curve continue each other); repeat until
/// nothing changes. The growth fails when the sheet becomes non-manifold:
/// an edge with more than two sheet faces, a boundary edge with two, a
/// vertex the sheet meets more than once, a vertex where no closing path
/// exists. After a failure at vertex w it backtracks, at most `backtracks`
/// times (0..: 0 is the greedy growth), to the latest closure that put a
/// face on a hex at w and has an untried path (ranked as above), and grows
/// on from there. Returns the first manifold sheet found, or ok false with
/// the first failure's reason. Never throws for a valid topology. Cost:
/// O(sheet faces x link size) per growth, and O(mesh size) per closure
/// kept as a choice point (its saved state), times (1 + backtracks).
GrownSheet grow_sheet(const HexTopology& t, const std::vector<int>& seed, const ClosureScore& score = {}, bool turn = true, int backtracks = 0);

struct Inflated {
    bool ok = false;
    HexMesh mesh;                ///< the inflated mesh (when ok)
    std::string failure;
    /// For each sheet vertex v (in increasing order), its copy on the
    /// second side: v keeps its index on the first side.
    std::vector<std::pair<int, int>> copies;
    double offset = 0;           ///< the fraction of the way to the side centroids used
};

/// Inflate a manifold sheet (grow_sheet's faces): orient it, split the hexes
/// at each sheet vertex into its two sides, give the second side new vertex
/// copies, and put a hex on every sheet face. Each vertex and its copy move
/// 0.3 of the way towards the centroid of their side's hexes; where a hex
/// inverts, the sheet's vertices and copies are untangled (a pattern search
/// raising the smallest scaled Jacobian of their hexes). Fails for a
/// one-sided (non-orientable) sheet, a sheet that does not separate the
/// hexes at a vertex, or when untangling leaves a hex inverted. Cost
/// O(mesh size), plus the untangling's sweeps over the sheet's hexes.
Inflated inflate_sheet(const HexMesh& m, const HexTopology& t, const std::vector<int>& faces);

}  // namespace hexnode
