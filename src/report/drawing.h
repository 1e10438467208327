// drawing.h - planar drawings of sphere triangulations (SVG).
//
// Tutte's barycentric embedding with one face outside: straight lines, no
// crossings, every face convex (T is 3-connected). Vertices are coloured by
// degree as in the paper: 3 red, 4 grey, 5 green, 6 and more blue, with the
// degree written on the vertex; the signature is the caption.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "triangulation.h"
#include "tutte_embedding.h"

namespace hexnode {

/// How many outer faces best_outer_face tries at most.
constexpr size_t kOuterFaceTrials = 48;

/// The outer face whose Tutte drawing spreads the vertices best: the
/// largest smallest distance between two vertices once the drawing is
/// fitted to a square. Faces are tried in decreasing order of degree sum
/// (at most kOuterFaceTrials of them); ties keep the first. Cost:
/// kOuterFaceTrials Tutte embeddings and O(n^2) each.
std::array<int, 3> best_outer_face(const Triangulation& t);

struct DrawOptions {
    std::vector<int> cycle;  ///< drawn thick (a split), empty for none
    double size = 480;       ///< picture width and height in px
    std::string caption;     ///< default: the signature
};

/// A standalone SVG document, o.size x (o.size + 24) px (the caption band
/// on top). Deterministic. Cost: one Tutte embedding.
std::string svg_drawing(const Triangulation& t, const DrawOptions& o = {});

/// The same picture's elements without the <svg> wrapper, drawn at the
/// origin: for embedding in a larger SVG (inside a translated <g>).
std::string svg_drawing_elements(const Triangulation& t, const DrawOptions& o = {});

}  // namespace hexnode
