// shape_optimizer.h - maximise a hex mesh's minimum scaled Jacobian with its
// boundary kept on a reference's shape: every boundary vertex on its patch,
// feature curve or corner (boundary_features.h).
//
// A mesh with inverted hexes is first untangled by the elliptic untangler
// (untangler.h), its boundary vertices held on their constraints the same
// way (the result kept only where it is better). Then rounds of two stages,
// each of which never lowers the minimum:
//   1. a vertex search (vertex_search.h) over every vertex but the corners,
//      the boundary vertices' trial positions projected onto their
//      constraints, so that they slide along the surface and the curves
//      (a turn of a curve, where its edges meet at the feature angle, is
//      pinned), and refused where the midpoint of one of the vertex's
//      boundary edges would leave the surface by more than 0.1% of the
//      diagonal (or than it was at the start): a chord across a bend; or
//      where an edge on the feature curves that meets the feature angle at
//      the start would meet it no more (its quads tilted flat);
//   2. the soft-min L-BFGS of mesh_optimizer.h over the interior vertices,
//      the boundary fixed where stage 1 left it.
// The rounds stop when one raises the minimum by less than 1e-4, or after
// `rounds`. Then (`restore`) the edges of the feature curves whose quads
// meet below the feature angle (a sheet's placement slid a vertex across a
// bend of a patch and tilted a quad) are opened past it again where moves
// of their quads' vertices along their constraints can, each move keeping
// every hex at the vertex at the minimum reached or above; and the boundary
// vertices near a sample of the reference's boundary (shape_comparison.h's
// samples) that lies more than 0.4% of the diagonal off the mesh's boundary
// (the vertex that stood there was moved, and the faces now cut a bend of
// the surface) step the same way until the faces pass within 0.3% of it.
//
// Why not one L-BFGS with the constraints in it: projection onto
// piecewise-flat patches and polylines is not smooth (its derivative jumps
// at every triangle edge), and a penalty towards the surface leaves the
// vertices off it by the penalty's balance; the search keeps them on it
// exactly, and the L-BFGS does the smooth interior work it is good at.
#pragma once

#include <functional>
#include <string>

#include "boundary_features.h"
#include "hex_mesh.h"
#include "untangler.h"

namespace hexnode {

struct ShapeOptimizeOptions {
    /// Rounds of the two stages (1..100); they stop earlier once a round
    /// gains less than 1e-4. 10, not 3: bone decomposed gained 0.7287 ->
    /// 0.7567 from rounds 4 on (a second optimisation of the 3-round result
    /// gave 0.769), cactus 0.7780 -> 0.7805 (results/decompose); an input
    /// that converges in 3 (the baselines of both) is unchanged.
    int rounds = 10;
    int sweeps = 8;             ///< vertex-search sweeps per round (1..1000)
    int max_iterations = 300;   ///< L-BFGS evaluations per continuation step (0..1000000; 0: no L-BFGS)
    /// After the rounds, open the edges of the feature curves whose quads
    /// meet below the feature angle (a sheet's placement tilted them) back
    /// past it, and bring the boundary back to within 0.3% of the diagonal
    /// of the reference's boundary samples it left by more than 0.4%,
    /// where moves that keep the minimum can (shape_optimizer.cpp,
    /// restore_curve_edges, cover_reference_samples).
    bool restore = true;
    std::function<void(const std::string&)> progress;  ///< one line per stage (may be null)
};

struct ShapeOptimizeResult {
    double before = 0, after = 0;  ///< minimum scaled Jacobian (8 corners)
    bool untangled = false;        ///< inverted hexes at the start were untangled (untangler.h)
    int rounds = 0;
    long edges_restored = 0;       ///< feature-curve edges opened back past the feature angle (ShapeOptimizeOptions::restore)
    long cover_steps = 0;          ///< boundary vertex steps towards the reference's boundary samples the boundary left (ShapeOptimizeOptions::restore)
    long corners_fixed = 0, curve_vertices = 0, surface_vertices = 0;  ///< boundary vertices by constraint
    double seconds = 0;
};

/// Optimise m in place, its boundary on f's shape. m must carry patch labels
/// (HexMesh::face_patch, from f.label or a decomposition), else InputError;
/// a boundary vertex off its constraint is first put on it (moves that
/// invert a hex are undone, the vertex left where it was). The result is
/// never worse than m after that projection. Throws InputError for a mesh
/// without hexes or options out of range. Cost per round: one vertex
/// search sweep O(vertices x 100 trials) times `sweeps`, plus the L-BFGS's
/// O(hexes) per evaluation.
ShapeOptimizeResult optimize_keeping_shape(HexMesh& m, const BoundaryFeatures& f, const ShapeOptimizeOptions& o = {});

/// Untangle m, its boundary on f's shape: the elliptic untangler
/// (untangler.h) over every vertex but f's corners, each boundary vertex
/// held on its constraint as above (the curves' turns pinned). m must carry
/// patch labels, else InputError. Returns the untangler's result (ok: no
/// hex has an inverted or flat corner); m is never made worse. Cost: the
/// untangler's over all hexes.
UntangleResult untangle_keeping_shape(HexMesh& m, const BoundaryFeatures& f);

/// Untangle m with its boundary fixed: the elliptic untangler over the
/// interior vertices, judged by every hex. Throws InputError for a mesh
/// without hexes; otherwise as untangle_keeping_shape.
UntangleResult untangle_interior(HexMesh& m);

}  // namespace hexnode
