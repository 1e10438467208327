// mesh_quality.h - the scaled Jacobian of hex corners (the paper's and
// HexaLab's measure of hex quality).
//
// At corner c of a hex, the three edges to the corners of its frame
// (kCornerFrame, hex_mesh.h) are e1, e2, e3; the corner's scaled Jacobian is
// det(e1, e2, e3) / (|e1| |e2| |e3|), in [-1, 1]: 1 for a cube's corner, 0
// for a flat corner, negative for an inverted one. A hex's scaled Jacobian
// is the smallest over its 8 corners.
#pragma once

#include <vector>

#include "hex_mesh.h"

namespace hexnode {

/// Scaled Jacobian of corner c (0..7) of hex h; -1 when an edge has length 0.
/// Precondition: h and its corners are valid indices. Cost O(1).
double corner_scaled_jacobian(const HexMesh& m, int h, int c);

/// The smallest corner value of hex h. Cost O(1).
double hex_scaled_jacobian(const HexMesh& m, int h);

/// The smallest over the listed hexes (1 for an empty list). Cost O(list).
double min_scaled_jacobian(const HexMesh& m, const std::vector<int>& hexes);

}  // namespace hexnode
