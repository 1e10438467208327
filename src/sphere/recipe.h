// recipe.h - recipes "P = A +k B" between signatures, and their exhaustive check.
#pragma once

#include <string>
#include <vector>

#include "signature.h"

namespace hexnode {

/// A recipe "P = A +k B" (k may be "n" or "?" for any join valence).
struct Recipe {
    Signature parent, left, right;
    int k = 0;  ///< 0: any
    std::string str() const;
};
/// Parse "(0,3,6)=(0,4,4)+5(0,4,4)" (spaces allowed). Throws InputError
/// naming the position of the problem.
Recipe parse_recipe(const std::string& text);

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
/// Throws InputError for signatures without triangulations. Cost: every
/// k-cycle of every type with the parent's signature (generated).
RecipeCheck check_recipe(const Recipe& r, int threads = 1);

}  // namespace hexnode
