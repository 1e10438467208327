// decomposer.h - splits that decompose a node: Proposition 1's construction,
// shrinking splits, exhaustive split lists and recipe checks.
//
// A split along C is shrinking when both children have fewer vertices than T,
// i.e. both sides of C hold at least two vertices of T (a child has
// |side| + k + 1 vertices). Splits along the link of one vertex give back T
// itself (and a bipyramid) and are never useful.
#pragma once

#include <string>
#include <vector>

#include "signature.h"
#include "split.h"
#include "triangulation.h"

namespace hexnode {

/// Leaves of a decomposition: the regular octahedron and the curves.
bool is_leaf(const Triangulation& t);

/// Both sides of the cycle hold at least two vertices.
bool is_shrinking(const Triangulation& t, const std::vector<int>& cycle);

struct Prop1Result {
    enum class Status {
        not_applicable,  ///< no vertex of degree >= 6
        no_path,         ///< degree >= 6 exists, but no a, b, path as required
        found,           ///< the construction gave a cycle
    };
    Status status = Status::not_applicable;
    int u = -1, a = -1, b = -1;
    std::vector<int> cycle;  ///< u, a, path..., b
    bool shrinking = false;  ///< both children smaller (the paper's claim)
};
const char* prop1_status_name(Prop1Result::Status s);

/// Proposition 1's construction: a vertex u of degree >= 6, link neighbours
/// a, b at distance >= 3 along u's link, and a shortest path a..b avoiding u
/// and the rest of u's link. Tries u in increasing order, pairs (a, b) in
/// link order; returns the first found whose split is shrinking, else the
/// first found at all, else the reason none exists. Cost O(n * deg^2 * E).
Prop1Result proposition1(const Triangulation& t);

/// Automorphisms of t as vertex permutations (perm[v] = image of v),
/// reflections included unless `oriented`. From breadth-first map codes.
/// Cost O(E^2).
std::vector<std::vector<int>> automorphisms(const Triangulation& t, bool oriented = false);

/// A cycle in normal form: rotated to start at its smallest vertex, and
/// traversed in the direction whose second vertex is smaller.
std::vector<int> normal_cycle(const std::vector<int>& cycle);

struct SplitInfo {
    std::vector<int> cycle;
    int k = 0;
    std::string sig1, sig2, key1, key2;
    int n1 = 0, n2 = 0;
    bool shrinking = false;
    bool vertex_link = false;
    long orbit = 1;  ///< cycles equivalent to this one under Aut(T)
};

/// Every split of t along a simple cycle (vertex links excluded), one per
/// orbit of Aut(t) on undirected cycles, with the children's signatures and
/// canonical keys. max_length bounds the cycle length (0 = none).
/// Cost: exponential in n (all simple cycles), plus two nauty calls a split.
std::vector<SplitInfo> all_splits(const Triangulation& t, int max_length = 0);

/// A recipe "P = A +k B" (k may be "n" or "?" for any join valence).
struct Recipe {
    Signature parent, left, right;
    int k = 0;  ///< 0: any
    std::string str() const;
};
/// Parse "(0,3,6)=(0,4,4)+5(0,4,4)" (spaces allowed). Throws InputError
/// naming the position of the problem.
Recipe parse_recipe(const std::string& text);

/// Every type with signature `sig` (n = sum of counts <= 16), generated,
/// each in its canonical labelling, sorted by key. Throws InputError for a
/// signature with no triangulation (Euler) or n > 16.
std::vector<Triangulation> types_with_signature(const Signature& sig, int threads = 1);

/// Exhaustive check of a recipe: is there a type with the parent's signature
/// and a split along a k-cycle into the two children's signatures? k is
/// forced by the sizes (|T1| + |T2| = |T| + k + 2).
struct RecipeCheck {
    bool exists = false;
    int k = 0;                 ///< the join valence the sizes force (< 3: impossible)
    bool k_mismatch = false;   ///< the recipe named another k
    std::string parent_key;    ///< when found
    std::vector<int> cycle;    ///< when found, in the key's labels
    long types = 0, cycles = 0;  ///< how much was searched
};
/// Throws InputError for signatures without triangulations.
RecipeCheck check_recipe(const Recipe& r, int threads = 1);

}  // namespace hexnode
