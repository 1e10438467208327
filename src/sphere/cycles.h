// cycles.h - simple cycles of a triangulation.
#pragma once

#include <functional>
#include <vector>

#include "triangulation.h"

namespace hexnode {

/// Calls visit(cycle) once for every simple cycle of t with
/// min_length <= length <= max_length, each undirected cycle once: the cycle
/// starts at its smallest vertex and its second vertex is smaller than its
/// last. visit returns false to stop the enumeration. Returns the number of
/// cycles visited. Cost: proportional to the number of simple paths explored
/// (exponential in n; fine for node types, n <= ~16).
long for_each_simple_cycle(const Triangulation& t, int min_length, int max_length,
                           const std::function<bool(const std::vector<int>&)>& visit);

/// Sides of a simple cycle: the number of vertices strictly left and right
/// of the directed cycle (the interiors of D1 and D2). Cost O(n + E).
std::pair<int, int> cycle_sides(const Triangulation& t, const std::vector<int>& cycle);

struct GeneratedMap;

/// The same sides for a generated map (generator.h), from its rotation
/// lists adj[v] (in the order GeneratedMap::to_triangulation keeps, so the
/// same left and right) and adjacency bit masks, without building the
/// triangulation: the rotation intervals at each cycle vertex seed the two
/// sides, which are then flooded bit-parallel. cycle holds k vertices of m,
/// distinct. Returns {-1, -1} when two consecutive ones are not adjacent.
/// No allocation. Cost O(k deg + n) word operations.
std::pair<int, int> cycle_sides(const GeneratedMap& m, const int* cycle, int k);

/// A split along a simple cycle is shrinking when both children have fewer
/// vertices than t, i.e. both sides hold at least two vertices (a child has
/// |side| + k + 1 vertices). Precondition: cycle is a simple cycle of t.
/// Cost O(n + E).
bool is_shrinking(const Triangulation& t, const std::vector<int>& cycle);

/// A cycle in normal form: rotated to start at its smallest vertex, and
/// traversed in the direction whose second vertex is smaller. Cost O(k).
std::vector<int> normal_cycle(const std::vector<int>& cycle);

}  // namespace hexnode
