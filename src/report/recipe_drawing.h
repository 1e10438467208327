// recipe_drawing.h - a decomposition tree as one SVG picture.
//
// Each split is a box holding the parent's drawing (drawing.h) with its
// cycle drawn thick and the line "= T1 +k T2"; arrows lead to the boxes of
// the two children (T1 left, T2 right), down to the curves and the
// octahedron, which get lighter boxes. Graphviz's dot lays the tree out;
// the boxes and arrows are written here, so the picture is one
// self-contained SVG file (no external images).
#pragma once

#include <string>

#include "recipe_tree.h"

namespace hexnode {

struct RecipeDrawOptions {
    double box = 200;  ///< width and height of each drawing in px (>= 80)
};

/// The standalone SVG of a tree (precondition: tree.found()). Deterministic.
/// Throws InputError if Graphviz cannot lay it out (its dot layout plugin
/// missing). Cost: Graphviz's dot on tree.nodes.size() boxes, plus one
/// Tutte embedding per box.
std::string svg_recipe_tree(const RecipeTree& tree, const RecipeDrawOptions& o = {});

}  // namespace hexnode
