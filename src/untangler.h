// untangler.h - move some vertices of a hex mesh until none of the given
// hexes has an inverted corner.
//
// Why not the scaled Jacobian. A corner's scaled Jacobian SJ = J / (l0 l1 l2)
// (J = e0 . (e1 x e2), the corner's frame of kCornerFrame) is -1 at a
// corner turned fully inside out, its smallest value: there its gradient
// vanishes, so neither the soft-min optimiser (mesh_optimizer.h) nor a
// search on the smallest SJ can tell which way is out. Measured: a vertex of
// a 3 x 3 x 3 grid pushed 1.3 edge lengths through its neighbour stays
// inverted under both. The untangler works on J itself, which is a cubic
// polynomial in the positions with no such flat point:
//
//   F(x) = sum over the corners c of the hexes  max(0, tau_h - J_c(x))^2 / tau_h^2,
//   tau_h = target x (the mean edge length of c's hex h at the start)^3,
//
// minimised by NLopt's L-BFGS (LD_LBFGS, analytic gradient) over the movable
// vertices' coordinates, stopping when F reaches 0 (every corner at or
// above its target). F is C^1 and bounded below; a corner already above its
// target contributes nothing, so nothing is pulled apart once untangled. The
// target is relative to each hex's own size, so the thin hexes of a fresh
// pillow layer get a small one.
#pragma once

#include <vector>

#include "hex_mesh.h"

namespace hexnode {

struct UntangleOptions {
    double target = 0.1;       ///< tau_h / (mean edge length)^3, in (0, 1]
    int max_evaluations = 3000;  ///< objective and gradient evaluations (1..1000000)
};

struct UntangleResult {
    bool ok = false;             ///< no corner of the hexes inverted at the end
    double before = 0, after = 0;  ///< the hexes' smallest scaled Jacobian (8 corners)
    long evaluations = 0;
};

/// Untangle: move the vertices `movable` (indices into m.points, each used
/// by some hex of `hexes`; others are ignored) so that every corner of
/// `hexes` (indices into m.hexes) has a positive Jacobian, every other
/// vertex kept. m keeps the positions with the larger smallest scaled
/// Jacobian of `hexes`, the input's or the minimiser's, so it is never made
/// worse. Throws InputError for an index out of range or bad options. Cost
/// O(8 x hexes) per evaluation, at most max_evaluations of them.
UntangleResult untangle(HexMesh& m, const std::vector<int>& movable, const std::vector<int>& hexes, const UntangleOptions& o = {});

/// F above at the positions of `at`, with the targets taken from
/// `reference` (the start; both meshes have the same hexes), and, in
/// `gradient` (resized to 3 x vertices, zero for vertices not in
/// `movable`), its gradient by vertex coordinate. For tests. Throws
/// InputError when the connectivity differs. Cost O(8 x hexes).
double untangling_objective(const HexMesh& reference, const HexMesh& at, const std::vector<int>& movable, const std::vector<int>& hexes,
                            double target, std::vector<double>& gradient);

}  // namespace hexnode
