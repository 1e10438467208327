// untangler.h - move some vertices of a hex mesh until none of the given
// hexes has an inverted corner: the elliptic untangling of Garanzha,
// Kaporin, Kudryavtseva, Protais, Ray and Sokolov ("Foldover-free maps in
// 50 lines of code", ACM ToG 40(4), 2021), on the hexes' corners, with
// vertices that may be held on a surface or a curve.
//
// The energy. Each corner c of a judged hex h has the Jacobian matrix
// J = [e0 e1 e2] / l_h (the corner's frame of kCornerFrame, over l_h, the
// hex's mean edge length at the start: a cube's corner has J = I) and
// D = det J. With chi(D, eps) = (D + sqrt(eps^2 + D^2)) / 2, a smooth
// positive stand-in for max(D, 0),
//
//   F_eps(x) = sum over the corners  (1 - theta) |J|^2 / chi(D, eps)^(2/3)
//                                    +     theta (D^2 + 1) / chi(D, eps),
//
// the first term the corner's shape (3 for a cube's, larger as it shears
// or flattens, scale-free), the second its volume (least at D = 1), with
// theta = 1/128. F_eps is smooth for eps > 0 and grows without bound as a
// corner flattens once eps is small: the minimiser of F_eps for a falling
// sequence of eps has every corner positive wherever an untangled position
// exists (the paper's theorem, for simplices; a hex's 8 corners are 8
// simplices), which neither a search on the smallest scaled Jacobian (no
// slope at a corner fully inside out, where SJ = -1) nor a penalty on
// negative Jacobians (its minimisers sit at the penalty's zero, flat
// corners included) can promise.
//
// The iteration (the paper's): eps_0 = sqrt(1e-12 + 0.04 min(D_min, 0)^2);
// at step k, F_eps_k is minimised by L-BFGS (NLopt's LD_LBFGS, analytic
// gradient) from x_k, giving x_k+1; with
//   sigma = max(1 - F(x_k+1) / F(x_k), 0.1)   (both at eps_k)
//   mu    = (1 - sigma) chi(D_min(x_k+1), eps_k),
// eps_k+1 = 2 sqrt(mu (mu - D_min)) when D_min < mu (so that
// chi(D_min, eps_k+1) = mu), else eps_k (the mesh is untangled with
// margin). Where a step finds no descent at all (the barrier too stiff for
// the line search), eps_k+1 = min(10 eps_k, 1) instead: ours, not the
// paper's. The run stops when every judged corner is positive, after
// max_steps steps, or after 5 steps in which D_min did not rise by 1e-3.
// Corners that no move can make positive (all four vertices fixed and
// D <= 0, or two fixed vertices at one point) are left out of F and D_min:
// the rest is untangled all the same (ok stays false), so that a caller
// who can move more (a sliding boundary) starts from there.
//
// Constrained vertices. A vertex with a constraint (the callback gives its
// projection: onto a patch, a curve, a corner) moves in the tangent space
// of its constraint at its position, found by projecting the position
// moved by a small step along each axis (rank 2 on a surface, 1 on a
// curve, 0 at a corner); after each step it is put back on the constraint.
#pragma once

#include <functional>
#include <vector>

#include "hex_mesh.h"

namespace hexnode {

struct UntangleOptions {
    int max_steps = 50;             ///< eps steps (1..10000)
    int evaluations_per_step = 200; ///< L-BFGS evaluations per step (1..1000000)
    double theta = 1.0 / 128;       ///< the volume term's weight, in [0, 1)
    /// Where vertex x at p goes to keep its constraint (null: no vertex has
    /// one); `constrained(x)` says which have one (null: every movable one).
    std::function<vec3::V3(int x, const vec3::V3& p)> constrain;
    std::function<bool(int x)> constrained;
};

struct UntangleResult {
    bool ok = false;               ///< no corner of the hexes inverted at the end
    double before = 0, after = 0;  ///< the hexes' smallest scaled Jacobian (8 corners)
    long evaluations = 0;          ///< energy and gradient evaluations
    int steps = 0;                 ///< eps steps taken
};

/// Untangle: move the vertices `movable` (indices into m.points, each used
/// by some hex of `hexes`; others are ignored) so that every corner of
/// `hexes` (indices into m.hexes) has a positive Jacobian, every other
/// vertex kept. Nothing is done when the hexes have no inverted or flat
/// corner. m keeps the untangler's positions only where they raise the
/// smallest scaled Jacobian of the corners that can move (all of them, but
/// for the stuck ones above), so it is never made worse.
/// Throws InputError for an index out of range or bad options. Cost
/// O(8 x hexes) per evaluation, at most max_steps x evaluations_per_step
/// evaluations.
UntangleResult untangle(HexMesh& m, const std::vector<int>& movable, const std::vector<int>& hexes, const UntangleOptions& o = {});

/// F_eps above (theta = 1/128, no constraints) at the positions of `at`,
/// with the hexes' sizes l_h taken from `reference` (both meshes have the
/// same hexes), and, in `gradient` (resized to 3 x vertices, zero for
/// vertices not in `movable`), its gradient by vertex coordinate. For
/// tests. Throws InputError when the connectivity differs or eps <= 0.
/// Cost O(8 x hexes).
double untangling_objective(const HexMesh& reference, const HexMesh& at, const std::vector<int>& movable, const std::vector<int>& hexes,
                            double eps, std::vector<double>& gradient);

}  // namespace hexnode
