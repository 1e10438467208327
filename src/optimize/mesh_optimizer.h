// mesh_optimizer.h - maximise the minimum scaled Jacobian of a hex mesh over
// its vertex positions, the connectivity kept.
//
// The minimum over corners is not smooth, so the optimiser maximises its
// smooth lower bound, the soft-min
//   S_p(x) = -(1/p) log sum_c exp(-p SJ_c(x)),   min_c SJ_c - log(C)/p <= S_p <= min_c SJ_c,
// with L-BFGS (NLopt's LD_LBFGS, analytic gradients), for p = 20, 60, 200,
// 600, 2000 in turn (continuation: each run starts where the last ended).
// The scaled Jacobian does not change under translation and scaling, so a
// penalty keeps the centroid and the RMS distance from it where they were:
// the problem is well posed. The positions with the best true minimum seen
// are kept, so the result is never worse than the input.
//
// The collapse guard. The scaled Jacobian of a corner does not change when
// its hex shrinks, so without a guard the optimiser shrinks hexes that are in
// the way towards points: measured on the decomposed local meshes, edges
// fell to 1e-8 of their length while the minimum rose, a degenerate "optimum"
// with a gradient of thousands. Every edge therefore has a threshold t, a
// quarter of the shorter of its input length and the mean input edge length;
// above t the edge is free, below it the objective loses (log(l / t))^2. The
// penalty and its slope vanish at t, so the objective stays C^1.
//
// Why NLopt's L-BFGS on a soft-min, not the epigraph form (maximise t with
// SJ_c >= t): the epigraph's constraint Jacobian has (8 corners x hexes) x
// (3 x vertices) entries, dense in NLopt's interface; for the paper's meshes
// (4,000 hexes) that is gigabytes. The soft-min needs one gradient vector.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "hex_mesh.h"
#include "option_range.h"

namespace hexnode {

/// The accepted range of OptimizeOptions::max_iterations (optimize_mesh()
/// throws InputError naming the field outside it; option_range.h), and
/// tolerance lies strictly between 0 and 1.
inline constexpr OptionRange<int> kOptimizeMaxIterations{"OptimizeOptions::max_iterations", 1, 1000000};

struct OptimizeOptions {
    bool fixed_boundary = false;  ///< keep boundary vertices where they are (default: free, as the paper)
    /// Boundary vertices slide in the input's tangent plane at them (a
    /// penalty, kSlide (n . (x - x0))^2 / h^2 with h the mean edge length,
    /// on the move along the vertex normal n, the mean of its boundary
    /// faces' normals); a vertex at a corner or a sharp edge of the
    /// boundary (a face normal more than 30 degrees from that mean) stays
    /// fixed. fixed_boundary takes precedence.
    bool sliding_boundary = false;
    int max_iterations = 2000;    ///< L-BFGS evaluations per continuation step (kOptimizeMaxIterations)
    double tolerance = 1e-9;      ///< relative change of the objective that ends a step
    std::function<void(const std::string&)> progress;  ///< one line per step (may be null)
};

struct OptimizeResult {
    double before = 0, after = 0;  ///< minimum scaled Jacobian (8 corners)
    long evaluations = 0;          ///< objective and gradient evaluations, all steps
    int steps = 0;                 ///< continuation steps run
    double shortest_edge_ratio = 1;  ///< min over edges of output length / input length
    /// The largest distance a boundary vertex moved, as a fraction of the
    /// input's bounding box diagonal (0 with a fixed boundary).
    double boundary_drift = 0;
    /// With sliding_boundary: the largest distance of a boundary vertex
    /// from the input's boundary surface (its quads cut into triangles),
    /// over the same diagonal; and how many boundary vertices were fixed
    /// as corners or sharp edges.
    double surface_distance = 0;
    long fixed_features = 0;
    double baseline_seconds = 0;     ///< one pass of the true minimum over the input (benchmarks' baseline)
    double seconds = 0;
};

/// The objective optimize_mesh maximises at soft-min parameter p, at the
/// positions of `at`, when the optimisation started from `reference` (which
/// sets the normalisation and the collapse guard's thresholds; both meshes
/// have the same hexes): S_p minus the penalties, and in `gradient`
/// (resized to 3 x vertices, zero for unused vertices) its analytic
/// gradient by vertex coordinate. For tests and diagnostics. Throws
/// InputError when the connectivity differs. Cost O(hexes).
double optimizer_objective(const HexMesh& reference, const HexMesh& at, double p, std::vector<double>& gradient);
/// The same from m itself: the penalties vanish there.
double optimizer_objective(const HexMesh& m, double p, std::vector<double>& gradient);

/// Optimise m's vertex positions in place. Throws InputError for a mesh
/// without hexes or bad options. Cost: per evaluation O(hexes).
OptimizeResult optimize_mesh(HexMesh& m, const OptimizeOptions& o);

}  // namespace hexnode
