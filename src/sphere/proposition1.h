// proposition1.h - the paper's Proposition 1 as a construction.
//
// A vertex u of degree >= 6, two neighbours a, b of u at distance >= 3 along
// u's link, and a path a..b that avoids u and the rest of u's link give the
// cycle u, a, path..., b. The paper claims its split is shrinking (both
// children smaller); the proof has gaps, so the result says whether it is.
#pragma once

#include <vector>

#include "triangulation.h"
#include "vocabulary.h"

namespace hexnode {

struct Prop1Result {
    /// not_applicable (no degree >= 6), no_path (no a, b, path), found (the
    /// cycle's split is shrinking) or found_not_shrinking.
    Prop1Status status = Prop1Status::not_applicable;
    int u = -1, a = -1, b = -1;
    std::vector<int> cycle;  ///< u, a, path..., b (when found or found_not_shrinking)
    /// The construction gave a cycle (shrinking or not).
    bool found() const { return status == Prop1Status::found || status == Prop1Status::found_not_shrinking; }
};

/// Proposition 1's construction on t (any valid triangulation): tries u in
/// increasing order, pairs (a, b) in link order, a shortest path a..b
/// avoiding u and the rest of u's link; returns the first cycle whose split
/// is shrinking, else the first cycle at all, else the reason none exists.
/// Never throws. Cost O(n * deg^2 * E).
Prop1Result proposition1(const Triangulation& t);

struct GeneratedMap;

/// The same construction on a generated map (generator.h), for the theorem
/// run: the rotation lists adj[v] are the triangulation's (as
/// GeneratedMap::to_triangulation keeps them), so u, the pairs and the
/// breadth-first search go in the same order, on fixed arrays and bit
/// masks, and the sides are counted bit-parallel (cycles.h). Returns true
/// with `cycle` = proposition1(m.to_triangulation()).cycle when that one is
/// found (shrinking), and `sides` = its cycle_sides (cycles.h); false when
/// it is not (no_path or found_not_shrinking: ask the triangulation which).
/// Precondition: m is a valid map. No allocation once `cycle` has capacity
/// n. Cost O(n deg^2 E) at worst.
bool proposition1_shrinking(const GeneratedMap& m, std::vector<int>& cycle, std::pair<int, int>& sides);

}  // namespace hexnode
