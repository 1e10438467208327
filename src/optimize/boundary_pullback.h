// boundary_pullback.h - move a hex mesh's boundary back onto a surface (the
// input's, after a decomposition's relaxed placements moved it), in stages,
// every hex kept valid.
//
// Why. decompose --relax-placements and --relax optimise with a free
// boundary, so the decomposed mesh's boundary is no longer the input's
// (lever_arm's moved up to 12.9% of the diagonal). Snapping every boundary
// vertex to its closest point of the input's surface at once inverts
// hexes beyond what the optimiser repairs; stages do better.
//
// A stage, s = 1 .. stages: each boundary vertex moves the fraction
// 1 / (stages - s + 1) of the way to its closest point of the surface
// (found anew each stage, from where the vertex is), so the last stage
// puts it on the surface. Hexes that the move inverted are untangled
// (untangler.h, the interior vertices free), then the mesh is optimised
// (mesh_optimizer.h) with a sliding boundary, which spreads the boundary
// vertices along it; in the last stage with the boundary fixed, on the
// surface. A stage that leaves a hex with a scaled Jacobian <= 0
// is tried again with half the move, up to `halvings` times; when those
// fail too, the pull-back stops with the last valid mesh. The result says
// how far the boundary got: the farthest boundary vertex from the surface,
// before and after.
//
// What stops it (measured on lever_arm and knob): a hex corner whose four
// vertices are all on the boundary, at a place where the input's sharp
// edges do not follow mesh edges of the decomposed mesh any more; pulled
// onto the sharp edge, its boundary quads fold. Aligning mesh edges to the
// input's features is not done here.
#pragma once

#include <functional>
#include <string>

#include "boundary_surface.h"
#include "hex_mesh.h"
#include "mesh_optimizer.h"
#include "option_range.h"

namespace hexnode {

/// The accepted ranges of PullbackOptions' numbers: pull_back_boundary()
/// throws InputError naming the field outside them (option_range.h).
inline constexpr OptionRange<int> kPullbackStages{"PullbackOptions::stages", 1, 100};
inline constexpr OptionRange<int> kPullbackHalvings{"PullbackOptions::halvings", 0, 10};

struct PullbackOptions {
    int stages = 10;            ///< kPullbackStages
    int halvings = 2;           ///< retries of a failed stage with half the move (kPullbackHalvings)
    int max_iterations = 2000;  ///< the optimiser's evaluations per continuation step (kOptimizeMaxIterations)
    std::function<void(const std::string&)> progress;  ///< a line per stage (may be null)
};

struct PullbackResult {
    /// The farthest boundary vertex from the surface, over the surface's
    /// bounding box diagonal, before and after.
    double distance_before = 0, distance_after = 0;
    double min_before = 0, min_after = 0;  ///< minimum scaled Jacobian (8 corners)
    int stages_done = 0;     ///< stages that ended valid (a halved move counts)
    bool complete = false;   ///< every stage done with its full move: the boundary is on the surface
    std::string stopped;     ///< why it stopped early ("" when complete)
    long evaluations = 0;    ///< the optimiser's and the untangler's
    double seconds = 0;
};

/// Pull m's boundary onto `surface` as above. m keeps the last valid
/// positions (its connectivity is not touched). Throws InputError for bad
/// options or a mesh with an inverted hex to start from. Cost per stage:
/// O(boundary vertices x surface triangles) for the closest points, plus an
/// untangling and an optimisation of the whole mesh.
PullbackResult pull_back_boundary(HexMesh& m, const BoundarySurface& surface, const PullbackOptions& o);

}  // namespace hexnode
