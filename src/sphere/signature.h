// signature.h - the paper's signature of a node type, and its class.
//
// The signature of T counts T's vertices by degree, starting at degree 3:
// "(4,0,0)" is the tetrahedron (four vertices of degree 3), "(0,0,12)" the
// icosahedron, "(0,2,8,1)" has two vertices of degree 4, eight of degree 5
// and one of degree 6. It always has at least three entries (degrees 3, 4, 5)
// and no trailing zero beyond the third.
#pragma once

#include <string>
#include <vector>

#include "triangulation.h"
#include "vocabulary.h"

namespace hexnode {

/// counts[i] = number of vertices of degree i + 3.
struct Signature {
    std::vector<int> counts{0, 0, 0};

    /// Number of vertices (sum of counts).
    int n() const;
    /// Largest degree with a non-zero count (3 when all counts are zero).
    int max_degree() const;
    /// sum (6 - d) * count(d) == 12, which every sphere triangulation obeys
    /// (Euler's formula with 3F = 2E). A signature failing this has no
    /// triangulation.
    bool euler_consistent() const;
    /// "(a,b,c,...)".
    std::string str() const;
    bool operator==(const Signature&) const = default;
    auto operator<=>(const Signature&) const = default;
};

/// The signature of t. Cost: O(n).
Signature signature_of(const Triangulation& t);

/// Parse "(4,0,0)" or "(0,2,8,1)" (spaces allowed, at least three entries,
/// non-negative integers). Throws InputError naming the offending character
/// position. Trailing zeros beyond the third entry are dropped.
Signature parse_signature(const std::string& text);

// The class of a type: TypeClass (vocabulary.h) - regular (every degree 4,
// the octahedron), curve (exactly two vertices of degree != 4, of equal
// degree: a bipyramid), node (three or more), anomaly (one, or two of
// unequal degree: never seen; reported, not hidden).

struct Classification {
    TypeClass kind = TypeClass::node;
    /// For curve and anomaly: the degrees != 4 (the curve's valence, twice
    /// for a curve). Empty otherwise.
    std::vector<int> valences;
    /// "regular", "curve", "node" or "anomaly".
    std::string name() const;
    /// "curve(5)", "regular", "node", "anomaly(3,5)".
    std::string str() const;
};

/// The class of t. Cost: O(n).
Classification classify(const Triangulation& t);

/// Leaves of a decomposition: the regular octahedron and the curves.
/// Cost: O(n).
bool is_leaf(const Triangulation& t);

}  // namespace hexnode
