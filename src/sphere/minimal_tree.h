// minimal_tree.h - the decomposition of one type with the fewest splits.
//
// Exact within a universe: every split of every type met (children with at
// most `max_vertices` vertices, vertex-link splits and splits that give T
// back excluded). Iterative deepening A* on the split budget: a type is
// tried with budget b only when its lower bound h <= b, and the facts
// "cost(X) = c" and "cost(X) > b" are memoised across budgets, so a type is
// searched at most once per budget.
//
// The lower bound (admissible; proof in minimal_tree.cpp): with D(T) the
// number of vertices of degree != 4, a node needs at least
// max(1, ceil(D/2) - 1) splits. With a quality threshold (leaves below it
// are not leaves, tree_order.h): above 0.866 a type with a degree-3 vertex
// has no tree at all, and above 0.951 no type with D > 0 has one.
#pragma once

#include <functional>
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
    bool found = false;       ///< false: more than max_splits splits needed, none within the universe, or a limit hit
    int cost = -1;            ///< fewest splits (when found)
    /// Proven: every tree within the universe (at the threshold) has at
    /// least this many splits. Equals cost when found; otherwise the first
    /// budget not refuted (max_splits + 1 when every budget was refuted).
    int lower_bound = 0;
    double quality = 0;       ///< the found tree's quality bound (min leaf_quality)
    std::string limit;        ///< non-empty when a time or memory limit stopped the search
    long types_explored = 0;  ///< types whose splits were listed
    long splits_examined = 0; ///< splits listed (before removing repeated child pairs)
    long expansions = 0;      ///< (type, budget) searches that were not answered from memory
    long peak_rss_kb = 0;     ///< the process's peak resident set at the end
    /// One line per split, preorder, indented two spaces per depth:
    /// "(0,3,6) = (0,4,4) +5 (0,4,4)"; empty when not found.
    std::vector<std::string> recipe_lines() const;
};

struct MinimalOptions {
    int max_vertices = 0;      ///< the universe: children with at most this many vertices (n..20)
    int max_splits = 12;       ///< give up beyond this many splits (0..64)
    double min_quality = 0;    ///< leaves with leaf_quality below this are not leaves (0: any curve)
    double time_limit = 0;     ///< seconds (0: none)
    long max_memory_mb = 0;    ///< resident set (0: none)
    /// Called about once a second with a one-line status (may be null).
    std::function<void(const std::string&)> progress;
};

/// Fewest-split decomposition of t. Throws InputError for bounds outside
/// their ranges (the message names them). A time or memory limit ends the
/// search with found = false, `limit` saying which, and lower_bound what
/// was proven. Cost: grows quickly with the answer; seconds for the
/// paper's nodes but the icosahedron.
MinimalTree minimal_tree(const Triangulation& t, const MinimalOptions& o);

/// minimal_tree with only the universe and the split budget.
MinimalTree minimal_tree(const Triangulation& t, int max_vertices, int max_splits);

/// The admissible lower bound on the splits t needs (see the header
/// comment); -1 when no tree exists at the threshold. 0 for a leaf.
int split_lower_bound(const Triangulation& t, double min_quality);

/// One point of a type's quality/splits trade-off: no tree with a higher
/// quality bound has this few splits.
struct ParetoPoint {
    double quality = 0;
    MinimalTree tree;
};

/// The Pareto-optimal trees of t (quality bound against splits), best
/// quality first: a minimal_tree search per leaf-quality threshold, each
/// point with fewer splits than the one before. Points whose search hit a
/// limit are left out (their `limit` is reported in the last point's tree).
std::vector<ParetoPoint> pareto_trees(const Triangulation& t, const MinimalOptions& o);

}  // namespace hexnode

namespace hexnode {

/// A decomposition, not necessarily minimal, found quickly: the exact search
/// for n <= 9 (universe n + 2), else a shrinking split (Proposition 1's
/// construction first) with both children decomposed the same way. `cost`
/// counts its splits. found = false if some type on the way has neither.
MinimalTree quick_tree(const Triangulation& t);

}  // namespace hexnode
