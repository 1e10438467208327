// graph6.h - graph6 strings (nauty's format) for triangulations.
//
// graph6 stores only the graph. A sphere triangulation (simple, min degree 3)
// is 3-connected, so by Whitney's theorem its embedding is unique up to
// reflection; from_graph6 finds it with Boost.Graph's Boyer-Myrvold planarity
// test. Which of the two mirror images comes back is unspecified.
#pragma once

#include <string>
#include <vector>

#include "triangulation.h"

namespace hexnode {

/// The graph6 string (no newline) of a simple graph given by adjacency lists.
/// Cost: O(n^2).
std::string graph6_of_adjacency(const std::vector<std::vector<int>>& adj);
/// The graph6 string of t's graph (vertex labels as in t).
std::string to_graph6(const Triangulation& t);

/// Decode a graph6 string into adjacency lists (sorted). Accepts an optional
/// ">>graph6<<" prefix. Throws InputError naming the column on bad
/// characters or a wrong length.
std::vector<std::vector<int>> adjacency_from_graph6(const std::string& s);

/// Decode and embed. Throws InputError when the graph is not planar, has the
/// wrong number of edges for a triangulation, or fails validate().
/// Cost: O(n^2) decoding + O(n) embedding.
Triangulation from_graph6(const std::string& s);

}  // namespace hexnode
