// tree_order.h - the order on decomposition trees: which recipe is best.
//
// A decomposition tree's leaves are curves (bipyramids) and octahedra. After
// the splits are carried out as sheet inflations, each leaf curve of valence
// k becomes a singular curve of valence-k edges, and k hexes sharing the full
// turn around an edge bound every corner's scaled Jacobian by sin(2 pi / k).
// Trees are compared by, in this order:
//
//   1. the quality bound, higher first: the minimum over the leaves of
//      leaf_quality(k)
//
//          valence k      3      4 (octahedron)  5      6      7      8
//          bound          0.866  1               0.951  0.866  0.782  0.707
//
//      (k = 3 and k = 6 tie exactly: sin(2 pi/3) = sin(pi/3));
//   2. fewer splits;
//   3. a smaller largest valence met on the way (the maximum degree over
//      every type in the tree, root and leaves included).
//
// `TreeOrder::splits` uses the split count alone, `TreeOrder::first` is no
// order at all (the first shrinking split found, as the theorem run does).
//
// This lexicographic order is NOT a superior function in Knuth's sense, so
// Knuth's algorithm cannot be run on it directly: improving a child's quality
// may cost it splits, and a parent whose other child bounds its quality
// anyway then gets worse. Example: child A has (0.866, 1 split) or (0.951, 5
// splits), child B has (0.866, 1 split); the parent costs (0.866, 3) with the
// first and (0.866, 7) with the second. For a fixed quality threshold q
// (leaves below q are not leaves) the order on (splits, largest valence) is
// superior, so searches solve one threshold at a time, from the highest down.
#pragma once

#include <string>

#include "triangulation.h"

namespace hexnode {

enum class TreeOrder { best, splits, first };

/// "best", "splits", "first".
std::string name(TreeOrder o);
/// Inverse of name(); throws InputError naming the accepted values.
TreeOrder parse_tree_order(const std::string& s);

/// sin(2 pi / k) for a valence-k curve, 1 for k = 4 (regular). Precondition
/// k >= 3 (throws std::invalid_argument otherwise). Cost O(1).
double leaf_quality(int valence);

/// leaf_quality of a leaf type: 1 for the octahedron, leaf_quality(k) for a
/// valence-k curve. Throws std::invalid_argument when t is a node. Cost O(n).
double leaf_quality(const Triangulation& t);

/// The comparable cost of a tree (or of the best tree of a type).
struct TreeCost {
    double quality = 1;   ///< min leaf_quality over the leaves
    long splits = 0;
    int max_valence = 0;  ///< largest degree of any type in the tree
};

/// a strictly better than b in order o (quality compared to 1e-9, the
/// bounds being at least 0.01 apart for k <= 60). Cost O(1).
bool better(const TreeCost& a, const TreeCost& b, TreeOrder o);

/// The order's text for reports, meta and the README: "quality bound (higher
/// first), then splits, then largest valence".
std::string describe(TreeOrder o);

}  // namespace hexnode
