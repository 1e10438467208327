// split_orbits.h - every split of a type, one per orbit of its automorphisms.
#pragma once

#include <string>
#include <vector>

#include "triangulation.h"

namespace hexnode {

struct SplitInfo {
    std::vector<int> cycle;  ///< normal form (cycles.h normal_cycle), in t's labels
    int k = 0;
    std::string sig1, sig2, key1, key2;
    int n1 = 0, n2 = 0;
    bool shrinking = false;
    bool vertex_link = false;
    long orbit = 1;  ///< cycles equivalent to this one under Aut(T)
};

/// Every split of t along a simple cycle (vertex links excluded), one per
/// orbit of Aut(t) on undirected cycles, with the children's signatures and
/// canonical keys, in the order for_each_simple_cycle meets them.
/// max_length bounds the cycle length (0 = none). Never throws for a valid
/// t. Cost: exponential in n (all simple cycles), plus two nauty calls a split.
std::vector<SplitInfo> all_splits(const Triangulation& t, int max_length = 0);

}  // namespace hexnode
