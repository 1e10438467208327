// recipe_tree.h - the decomposition tree of one type, ready to show.
//
// A tree (not the database's shared graph): every split is a node with its
// parent triangulation, its cycle and two children; every leaf is a curve or
// the octahedron. A child met twice is expanded twice. Taken from the
// certificate database when the type is certified there, else found on the
// fly by quick_tree (and labelled so).
//
//   nodes[0]            root                 preorder numbering:
//   nodes[i].left  ---> T1 (left of cycle)     root, left subtree, right subtree
//   nodes[i].right ---> T2 (right of cycle)
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "certificate.h"
#include "triangulation.h"

namespace hexnode {

class CertificateDb;

struct RecipeTree {
    struct Node {
        Triangulation t;            ///< in the canonical labelling of `key`
        std::string key, signature;
        std::string leaf;           ///< for a leaf: "regular" or "curve, valence d"; empty for a split
        int k = 0;                  ///< join valence (cycle length), 0 for a leaf
        std::vector<int> cycle;     ///< in t's labels, empty for a leaf
        int left = -1, right = -1;  ///< children (indices into nodes), -1 for a leaf
        std::optional<TypeRow> row; ///< the database's facts (trees from a database only)
        bool is_leaf() const { return left < 0; }
    };
    std::vector<Node> nodes;  ///< preorder, nodes[0] the root; empty when not found
    std::string source;       ///< "database <path>" or "on the fly"
    bool found() const { return !nodes.empty(); }
    /// Number of splits (internal nodes).
    int splits() const;
    /// Height: 0 for a leaf.
    int depth() const;
    /// The quality bound (tree_order.h): min leaf_quality over the leaves;
    /// 0 when not found. Cost O(nodes * n).
    double quality_bound() const;
    /// The valences of the curve leaves, ascending ("regular" leaves left out).
    std::vector<int> leaf_valences() const;
    /// One line per split, indented by depth: "(0,3,6) = (0,4,4) +5 (0,4,4)",
    /// and one per leaf: "(2,3,0) curve, valence 3".
    std::vector<std::string> lines() const;
    /// Throws InputError (a tree is data read from a database) unless every
    /// split's cycle splits its node's triangulation into (up to
    /// isomorphism) its two children and every leaf is a leaf. Cost: one split and two canonical forms per split.
    void validate() const;
};

/// The decomposition tree of t (any labelling). With db (may be null): the
/// database's certificate when t's type is certified or a leaf there (a
/// missing child row throws InputError naming the database); otherwise
/// quick_tree's decomposition. Returns an empty tree when no decomposition
/// is found. Cost: O(tree size) database reads, or quick_tree's search.
RecipeTree recipe_tree(CertificateDb* db, const Triangulation& t);

/// The database's tree below `key` alone: empty when the type is not in db
/// or neither a leaf nor certified there. Throws InputError naming the
/// database for a missing child row, a child without a certificate, or a
/// split graph deeper than 200 (a cycle). Cost: O(tree size) reads.
RecipeTree database_tree(CertificateDb& db, const std::string& key);

}  // namespace hexnode
