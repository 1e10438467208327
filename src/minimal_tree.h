// minimal_tree.h - the decomposition of one type with the fewest splits.
//
// Exact within a universe: every split of every type met (children with at
// most `max_vertices` vertices, vertex-link splits and splits that give T
// back excluded). Iterative deepening on the split budget, with memoised
// facts "cost(X) = c" and "cost(X) > b" that stay true across budgets, so a
// type is searched at most once per budget.
#pragma once

#include <string>
#include <vector>

#include "triangulation.h"

namespace hexnode {

struct MinimalTree {
    struct Node {
        std::string key, signature;
        int k = 0;                  ///< join valence (0 for a leaf)
        std::vector<int> cycle;     ///< in the canonical labels of `key`
        int left = -1, right = -1;  ///< child nodes (indices into `nodes`), -1 for a leaf
        int cost = 0;
    };
    std::vector<Node> nodes;  ///< nodes[0] is the root
    bool found = false;       ///< false: more than max_splits splits needed (or none within the universe)
    int cost = -1;            ///< fewest splits
    long types_explored = 0;
    long splits_examined = 0;
    /// One line per split, preorder, indented two spaces per depth:
    /// "(0,3,6) = (0,4,4) +5 (0,4,4)"; empty when not found.
    std::vector<std::string> recipe_lines() const;
};

/// Fewest-split decomposition of t with at most `max_splits` splits, over
/// the universe of types with at most `max_vertices` vertices. Throws
/// InputError for max_vertices > 20 or max_splits > 64. Cost: grows quickly
/// with max_splits; seconds for the paper's nodes.
MinimalTree minimal_tree(const Triangulation& t, int max_vertices, int max_splits);

}  // namespace hexnode

namespace hexnode {

/// A decomposition, not necessarily minimal, found quickly: the exact search
/// for n <= 9 (universe n + 2), else a shrinking split (Proposition 1's
/// construction first) with both children decomposed the same way. `cost`
/// counts its splits. found = false if some type on the way has neither.
MinimalTree quick_tree(const Triangulation& t);

}  // namespace hexnode
