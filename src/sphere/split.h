// split.h - splitting a triangulation along a cycle (sheet inflation) and
// its inverse, gluing (the paper's +_k, a sheet collapse).
//
// A simple cycle C = (c_0, ..., c_{k-1}) of T cuts the sphere into two disks:
// D1, to the LEFT of the directed cycle (c_0 -> c_1 -> ...), and D2 to the
// right. Each disk is closed by a new apex of degree k adjacent to every cycle
// vertex, giving T1 (from D1) and T2 (from D2):
//
//     |T1| + |T2| = |T| + k + 2,   d1(c) + d2(c) = d(c) + 4 for c on C.
//
// Vertex numbering of a child: the vertices of T it keeps (its side's
// interior and the cycle), in increasing order of their T index, then the
// apex last. The apex's ccw link is C reversed in T1 and C itself in T2.
#pragma once

#include <vector>

#include "triangulation.h"

namespace hexnode {

struct SplitResult {
    Triangulation t1, t2;
    /// map1[v] = index of T's vertex v in T1, or -1 if v is interior to D2.
    std::vector<int> map1, map2;
    int apex1 = -1, apex2 = -1;  ///< the new vertices (last of each child)
    int k = 0;                   ///< cycle length = apex degree
};

/// Split t along `cycle` (vertex sequence, no repeat of the first vertex at
/// the end). Throws InputError if the cycle has fewer than 3 vertices, a
/// vertex out of range, a repeated vertex (not simple), or two consecutive
/// vertices (cyclically) that are not adjacent (missing edge).
/// The children are valid sphere triangulations (a split never fails on a
/// valid T). Cost: O(n + E).
SplitResult split(const Triangulation& t, const std::vector<int>& cycle);

/// True when `cycle` is the link of a single vertex, traversed either way:
/// a split that gives back T itself and a bipyramid.
bool is_vertex_link(const Triangulation& t, const std::vector<int>& cycle);

struct GlueResult {
    Triangulation t;
    /// from1[v] = index in t of T1's vertex v (-1 for apex1); from2 likewise.
    std::vector<int> from1, from2;
    /// The cycle in t along which t splits back into T1 and T2.
    std::vector<int> cycle;
};

/// T1 +_k T2: remove apex1 from T1 and apex2 from T2 (both of degree k) and
/// identify their links, neighbour `a1` of apex1 with neighbour `a2` of
/// apex2, and then going clockwise around apex1 with counter-clockwise around
/// apex2 (that is how split() leaves them). Vertex numbering: T1's vertices
/// but apex1 in order, then T2's vertices off the cycle, in order.
/// Throws InputError when an apex index is out of range, the apex degrees
/// differ, a1/a2 is not a neighbour of its apex, or the result is not a valid
/// triangulation (gluing can create a double edge; the message names it).
/// Cost: O(n + E).
GlueResult glue(const Triangulation& t1, int apex1, int a1, const Triangulation& t2, int apex2, int a2);

}  // namespace hexnode
