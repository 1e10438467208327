// decomposition.h - remove every singular node of a hex mesh by sheet
// inflations (the paper's Algorithm 1, Decompose-Singular-Graph).
//
// Each step takes the nodes in order (vertex order, or shuffled by a seed;
// then ranked by what their first candidate's sheet would do, the sheets
// that lower the potential most first: DecomposeOptions::rank) and, for
// the first node that admits one, inflates a sheet through it:
//
//   1. the node's link T(v) and its splits: the recipe's first split
//      (certificate database, else found on the fly), then every other
//      simple cycle of T(v) (vertex links excluded; cycles that are
//      equivalent under Aut(T) differ in the mesh, so all are tried),
//      cheapest children first;
//   2. the split's cycle, mapped to mesh edges at v, gives the partial sheet
//      (the quad faces at v between consecutive cycle edges);
//   3. grow_sheet (sheet.h, Algorithm 2) extends it to a manifold sheet
//      ending on the boundary (straight sheets first, then sheets that turn
//      where they would cross themselves), and inflate_sheet pillows it;
//      the growth is greedy, and only when no candidate of any node works
//      are they all tried again with backtracking over the closures, and
//      then with sheets that may cross themselves;
//   4. the result must be a valid hex mesh (no face in three hexes, every
//      interior vertex's hexes close into a sphere, no inverted hex touched)
//      and must lower the potential: first the sum over the nodes of the
//      splits their types' decompositions need, then the multiset of the
//      nodes' (splits, link size) pairs (Dershowitz-Manna: one node may be
//      replaced by any number of smaller ones, as (2,0,6) by two (1,3,3) of
//      two splits each when its own tree has four). Both orders are
//      well-founded and so is their lexicographic product: the loop ends.
//
// At a dead end (no candidate of any node lowers the potential) the search
// restarts from the input with the first step's next candidate
// (DecomposeOptions::restarts); once the restarts are used it may escape
// (DecomposeOptions::escapes): take the valid inflation that raised the
// potential least and go on from there; before that, with
// DecomposeOptions::relax, it optimises the mesh (free boundary) and tries
// the step again.
//
// What did not work (sheet not manifold, inverted hexes, no progress) is
// logged per candidate.
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "hex_mesh.h"
#include "option_range.h"

namespace hexnode {

class CertificateDb;
struct DecomposeStep;

/// The accepted ranges of DecomposeOptions' numbers: decompose() throws
/// InputError naming the field outside them (option_range.h).
inline constexpr OptionRange<int> kDecomposeMaxInflations{"DecomposeOptions::max_inflations", 1, 100000};
inline constexpr OptionRange<int> kDecomposeMaxCandidates{"DecomposeOptions::max_candidates", 1, 100000};
inline constexpr OptionRange<int> kDecomposeVariants{"DecomposeOptions::variants", 1, 1000};
inline constexpr OptionRange<int> kDecomposeBacktracks{"DecomposeOptions::backtracks", 0, 10000};
inline constexpr OptionRange<int> kDecomposeRestarts{"DecomposeOptions::restarts", 0, 100000};
inline constexpr OptionRange<int> kDecomposeEscapes{"DecomposeOptions::escapes", 0, 1000};
inline constexpr OptionRange<int> kDecomposeRelaxPlacements{"DecomposeOptions::relax_placements", 0, 100};
inline constexpr OptionRange<double> kDecomposeMaxBoundaryDistance{"DecomposeOptions::max_boundary_distance", 0, 1};
inline constexpr OptionRange<int> kDecomposeRings{"DecomposeOptions::rings", 1, 16};

struct DecomposeOptions {
    unsigned seed = 0;            ///< 0: nodes in vertex order; else shuffled with this seed
    /// Rank the nodes at the start of every step by what their first
    /// candidate's sheet would achieve (Search::rank_nodes in
    /// decomposition.cpp): the sheets that lower the potential most, those
    /// through several nodes, first; then the fewest nodes left, then the
    /// fewest sheet faces (hexes added). False: the nodes in the order
    /// above, the first that works taken. Cost: one sheet growth and one
    /// unplaced inflation per node and step.
    bool rank = true;
    int max_inflations = 200;     ///< stop after this many (kDecomposeMaxInflations)
    int max_candidates = 64;      ///< splits tried per node (kDecomposeMaxCandidates)
    /// Sheet growths tried per split (kDecomposeVariants): the first closes the sheet
    /// at each singular vertex by the cheapest, then shortest, link path;
    /// the others break ties between equally cheap paths at random (seeded
    /// by the try), for a sheet that does not cross itself.
    int variants = 8;
    /// Backtracks per sheet growth (kDecomposeBacktracks; sheet.h's grow_sheet): after
    /// a failure at a vertex, the growth takes another path at the latest
    /// closure near it. 0 is the greedy growth.
    int backtracks = 32;
    /// Restarts at dead ends (kDecomposeRestarts): when no candidate of a step works,
    /// the search starts again from the input with the first step's next
    /// candidate (the (0,0,12) local mesh needs one). The state with the
    /// lowest potential seen is returned when nodes are left.
    int restarts = 2;
    /// Escapes from dead ends (kDecomposeEscapes), once the restarts are used: when
    /// no candidate lowers the potential, take the valid inflation that
    /// raised it least (or kept it and made its multiset worse) and go on
    /// from there. The loop still ends: at most this many are taken, and
    /// between two of them the potential falls at every step. A dead end
    /// on the first step (no restart possible) may take an escape too;
    /// after any escape no restart is left, so none undoes it. The default
    /// (6), like relax_placements' (4), acts only where the run would
    /// otherwise stop with nodes left: knob and lever_arm of
    /// ../shared/meshes, which then end with none (results/decompose).
    int escapes = 6;
    /// Relaxation at dead ends, once the restarts are used: before any
    /// escape, optimise the whole mesh's minimum scaled Jacobian with a
    /// free boundary (mesh_optimizer.h) and try the step again, at most
    /// once per state. Sheets that could not be placed without inverting a
    /// hex may fit then; the boundary moves (the step records how far).
    /// Cost: one optimize run per relaxed state (36-42 s for knob's 5,500
    /// hexes), besides the step's candidates tried again.
    bool relax = false;
    /// When no sheet that does not cross itself works (with backtracking),
    /// try every candidate again with sheets that may cross themselves
    /// (sheet.h, SheetGrowth::cross).
    bool crossing = true;
    /// Where the pattern search leaves a sheet's placement inverted, try
    /// again with the elliptic untangler (sheet.h, inflate_sheet's
    /// `minimise`), at seconds per try (measured: no gain on bone or the
    /// local meshes, so off).
    bool minimise = false;
    /// Placements by relaxation (kDecomposeRelaxPlacements), once the restarts are used: at a
    /// dead end, before any relaxation or escape, up to this many of the
    /// step's candidates whose sheet grew and whose inflation would lower
    /// the potential, but whose copies could not be placed without
    /// inverting a hex, are optimised (the whole inflated mesh, free
    /// boundary, as `optimize`) one by one, in the order tried; the first
    /// with no inverted hex is taken. The boundary moves (the step records
    /// how far; DecomposeResult::boundary_distance the result's distance
    /// from the input's surface). As after an escape, no restart is left
    /// after one. Cost: one optimize run per try (40-50 s for 4,000 hexes).
    int relax_placements = 4;
    /// A relaxed placement is taken only where its mesh's boundary stays
    /// within this distance of the input's boundary surface, as a fraction
    /// of its bounding box diagonal (kDecomposeMaxBoundaryDistance; boundary_surface.h): a free
    /// boundary may otherwise move far (measured: one of knob's left a part
    /// 20 units below the 7-unit-tall input, 64% of the diagonal off its
    /// surface).
    double max_boundary_distance = 0.10;
    /// Rings of vertices the untangling of a sheet's placement may move
    /// (kDecomposeRings; sheet.h, inflate_sheet's `rings`): where the sheet's own
    /// hexes cannot be untangled, further rings of interior vertices move
    /// too. 1 (the default) moves only the sheet's hexes.
    int rings = 1;
    /// Keep the input's shape (boundary_features.h): every inflation puts
    /// its boundary copies on the input's patches, feature curves and
    /// corners, and every relaxation (relax, relax_placements) optimises
    /// with the boundary held there (shape_optimizer.h) instead of free.
    /// false: the boundary is free to move, as before (--free-boundary).
    bool keep_shape = true;
    /// Feature edges: boundary edges whose quads meet at this angle or more
    /// (degrees, in (0, 180)).
    double feature_angle = 30;
    /// With keep_shape, the last stage: optimise the decomposed mesh with
    /// its boundary on the input's shape (shape_optimizer.h).
    bool optimize = true;
    /// An input with inverted (or flat) hexes is refused (InputError naming
    /// them); with `untangle`, it is untangled first (the elliptic
    /// untangler, untangler.h; with keep_shape its boundary held on its own
    /// shape, else fixed), and refused only where that fails.
    bool untangle = false;
    /// Decompose an input with inverted hexes as it is (they stay inverted,
    /// and sheets through them are hard to place): for studying the search
    /// on tangled meshes, never a mesh for a solver. Ignored with untangle.
    bool keep_inverted = false;
    std::function<void(const std::string&)> progress;  ///< one-line status (may be null)
    /// Set (by a signal handler, another thread) to stop: the search ends
    /// within one candidate (or one relaxed placement) with the mesh as far
    /// as it got (DecomposeResult::interrupted), and the later stages are
    /// skipped.
    /// May be null.
    const std::atomic<bool>* stop = nullptr;
    /// Resume from this mesh (may be null): a checkpoint of an earlier run
    /// on the same input with the same options, carrying that run's
    /// HexMesh::face_patch labels when the shape is kept (else InputError).
    /// The search starts there (a restart goes back to it, not to the
    /// input; the input is not untangled again); the stages are measured
    /// from the input as before. The result's steps are the new ones only.
    const HexMesh* resume = nullptr;
    /// Called with the search's state after every step taken and every
    /// restart (the mesh, with its labels, and the steps from the start or
    /// from `resume`): what a checkpoint file needs (may be null). Cost:
    /// whatever it does.
    std::function<void(const HexMesh&, const std::vector<DecomposeStep>&)> checkpoint;
};

/// A stage of the pipeline, as measured at its end.
struct DecomposeStage {
    std::string name;               ///< "input", "inflations", "shape optimisation"
    long nodes = 0, hexes = 0, inverted = 0;
    double min_sj = 0;              ///< minimum scaled Jacobian (8 corners)
    /// The boundary's distance from the input's and the input's from it
    /// (shape_comparison.h, over the input's diagonal), and the input's
    /// feature-edge samples within 0.5% of a feature edge of the stage's.
    double to_input = 0, from_input = 0;
    long features = 0, features_kept = 0;
    long blocks = 0;                ///< base-complex blocks (base_complex.h)
    double seconds = 0;             ///< the stage's own time
};

struct DecomposeStep {
    struct Passed {
        int vertex = -1;                  ///< a node the sheet passed through (before the step's numbering)
        std::string before;               ///< its signature
        /// The types of its pieces (the vertex and its copies; two, or up to
        /// eight where the sheet crosses itself there): a signature,
        /// "curve(k)" or "regular".
        std::vector<std::string> after;
    };
    int node = -1;                 ///< the node the sheet was made for
    std::string signature, key;    ///< its type
    std::string split;             ///< "T = T1 +k T2"
    std::string split_source;      ///< "recipe (database)", "recipe (on the fly)" or "other split"
    long sheet_faces = 0;
    std::vector<int> closed_at;    ///< singular vertices where the sheet was closed by a link path
    std::vector<Passed> passed;    ///< every node on the sheet
    long nodes_after = 0, potential_after = 0;
    double offset = 0;             ///< the copies' offset (sheet.h)
    int rings = 1;                 ///< the rings of vertices its untangling moved (sheet.h, DecomposeOptions::rings)
    int backtracks = 0;            ///< other closures the sheet's growth tried (sheet.h; 0: the greedy growth)
    long crossing_edges = 0;       ///< edges where the sheet crosses itself (SheetGrowth::cross; 0 otherwise)
    long triple_points = 0;        ///< vertices where three of its layers cross
    bool escape = false;           ///< taken at a dead end although it did not lower the potential (DecomposeOptions::escapes)
    /// The relaxation before this step (DecomposeOptions::relax), when
    /// there was one: the minimum scaled Jacobian before and after, and the
    /// largest distance a boundary vertex moved, as a fraction of the
    /// bounding box's diagonal.
    bool relaxed = false;
    double relax_min_before = 0, relax_min_after = 0, relax_boundary_drift = 0;
    /// Placed by relaxation (DecomposeOptions::relax_placements): the
    /// inflated mesh's minimum scaled Jacobian before (negative) and after
    /// the optimisation, how far the boundary moved (as above), and how
    /// far the placed mesh's boundary is from the input's surface (over its
    /// diagonal; DecomposeOptions::max_boundary_distance).
    bool placed_by_relaxation = false;
    double placement_min_before = 0, placement_min_after = 0, placement_boundary_drift = 0, placement_boundary_distance = 0;
    std::vector<std::string> rejected;  ///< candidates tried before this one, with the reason
};

struct DecomposeResult {
    HexMesh mesh;                  ///< the last valid mesh
    std::vector<DecomposeStep> steps;
    long nodes_before = 0, potential_before = 0;
    std::vector<int> nodes_left;   ///< empty when complete
    bool complete = false;
    bool interrupted = false;      ///< DecomposeOptions::stop was set
    std::string stop_reason;       ///< when not complete
    std::vector<std::string> rejected;  ///< when not complete: every candidate of the last step, with the reason
    long candidates_tried = 0;
    long restarts = 0;             ///< restarts at dead ends
    long relaxations = 0;          ///< relaxations at dead ends (DecomposeOptions::relax)
    long placement_relaxations = 0;  ///< placements optimised at dead ends (DecomposeOptions::relax_placements), taken or not
    long placements_too_far = 0;     ///< of those, valid but left too far from the input's surface (DecomposeOptions::max_boundary_distance)
    /// Where a relaxation or a relaxed placement moved the boundary: the
    /// farthest boundary vertex of `mesh` from the input's boundary surface,
    /// over its bounding box diagonal (boundary_surface.h; `optimize --onto`
    /// pulls it back, boundary_pullback.h); else 0.
    double boundary_distance = 0;
    std::vector<DecomposeStage> stages;  ///< the input, after the inflations, after the shape optimisation (with keep_shape)
};

/// Decompose m (a valid hex mesh: check_faces and every interior vertex's
/// link a sphere). Recipes and costs come from db (may be null: on the fly).
/// Throws InputError for an invalid input mesh (naming the vertex) and for
/// bad options; an incomplete decomposition is not an error (complete false,
/// stop_reason). Cost per step: per candidate one sheet growth, inflation
/// and validation, O(mesh size) each, plus the types' recipes.
DecomposeResult decompose(const HexMesh& m, CertificateDb* db, const DecomposeOptions& o);

/// The node count and potential of a mesh, as decompose computes them.
struct NodePotential {
    long nodes = 0, potential = 0;
};
NodePotential node_potential(const HexMesh& m, CertificateDb* db);

}  // namespace hexnode
