// sheet.h - sheets of a hex mesh: grown from a partial sheet (the paper's
// Algorithm 2, PropagateCut), checked, and inflated (pillowed).
//
// A sheet is a set of interior quad faces forming a surface whose boundary
// lies on the mesh boundary. At a vertex v the sheet's faces are edges of
// v's link (T(v) for an interior v: one vertex per mesh edge at v, one edge
// per face at v); the sheet is manifold at v when they form one simple
// cycle (v interior) or one simple path between two boundary edges (v on
// the boundary). Inflating the sheet doubles its vertices, one copy per
// side, and puts one new hex on every sheet face: a node v the sheet
// crosses along a cycle C of T(v) becomes the two nodes T1 and T2 of the
// split of T(v) along C.
//
// A sheet may also cross itself (SheetGrowth::cross), the way two layers of
// a grid do: along an edge with four sheet faces (a crossing edge) and at a
// vertex where three layers meet (a triple point). The sheet's faces then
// cut the hexes at a vertex into more than two regions, and inflation gives
// each region its own copy of the vertex. Besides the hex on every sheet
// face it puts one hex along every crossing edge (its 8 corners are the
// copies of the edge's two ends, one per sector around the edge) and one at
// every triple point (the 8 copies of the vertex):
//
//   the sheet at a crossing edge e,         after inflation: four layers of
//   seen end-on (4 hexes A B C D)           hexes (one per sheet face) and
//                                           the new hex along e in the middle
//              |                                     |   |
//          A   |   B                             A   |   |   B
//       -------e-------                        ------+---+------
//          D   |   C                                 | e |
//              |                               ------+---+------
//                                                D   |   |   C
//   each end of e gets one copy per sector           |   |
//   (the regions of A, B, C and D there)
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "hex_mesh.h"
#include "hex_topology.h"

namespace hexnode {

class BoundaryFeatures;

struct GrownSheet {
    bool ok = false;
    std::vector<int> faces;      ///< face ids (hex_topology.h), sorted
    std::vector<int> closed_at;  ///< vertices where a link path closed the sheet (Put-v-In-S)
    std::vector<int> turned_at;  ///< regular edges where the sheet turned instead of crossing itself
    std::vector<int> crossed_at; ///< edges where the sheet crosses itself (four sheet faces), sorted
    std::string failure;         ///< why not, naming the vertex or edge, when !ok
    int failure_vertex = -1;
    int backtracks = 0;          ///< other closures tried after a failure (at most grow_sheet's budget)
};

/// Ranks a way of closing the sheet at interior vertex v: `cycle` lists the
/// mesh vertices at the other ends of the edges the closed sheet would cross
/// at v, in order around v. Lower is better.
using ClosureScore = std::function<double(int v, const std::vector<int>& cycle)>;

/// What the growth does where the straight continuation across a regular
/// edge would give the edge more than two sheet faces.
enum class SheetGrowth {
    straight,  ///< fail there
    turn,      ///< turn at the edge instead (closed at its ends like at a singular edge)
    cross,     ///< cross: the edge gets all four faces, and closures may cross the sheet
};

/// Grow the partial sheet `seed` (face ids): add the parallel face across
/// every regular edge on the sheet's boundary (where that face would make
/// the sheet cross itself, `growth` says what happens), and at every vertex
/// where the sheet ends on singular edges close it by a path in the
/// vertex's link avoiding the sheet (the paper's Put-v-In-S): the shortest,
/// or with `score` the best ranked of the simple paths at most 3 longer (at
/// most 64 tried), one vertex at a time with the straight growth propagated
/// after each closure, the neighbours of a closed vertex along singular
/// edges first (so that closures along a curve continue each other); repeat
/// until nothing changes. The growth fails when the sheet becomes
/// non-manifold: an edge with more than two sheet faces, a boundary edge
/// with two, a vertex the sheet meets more than once, a vertex where no
/// closing path exists. With SheetGrowth::cross an interior edge may have
/// four sheet faces and a vertex may be met more than once; a regular edge
/// with three gets the fourth; a closing path may cross the sheet at a
/// regular edge it passes straight (through the two free faces there).
/// After a failure at vertex w it backtracks, at most `backtracks` times
/// (0..: 0 is the greedy growth), to the latest closure that put a face on
/// a hex at w and has an untried path (ranked as above), and grows on from
/// there. Returns the first sheet found, or ok false with the first
/// failure's reason. Never throws for a valid topology. Cost: O(sheet faces
/// x link size) per growth, and O(mesh size) per closure kept as a choice
/// point (its saved state), times (1 + backtracks).
GrownSheet grow_sheet(const HexTopology& t, const std::vector<int>& seed, const ClosureScore& score = {},
                      SheetGrowth growth = SheetGrowth::turn, int backtracks = 0);

struct Inflated {
    bool ok = false;
    HexMesh mesh;                ///< the inflated mesh (when ok)
    std::string failure;
    /// For each sheet vertex v (in increasing order), its copies: v keeps
    /// its index on the first side, the second side's copy comes first,
    /// then (for a sheet that crosses itself) the further regions' copies.
    std::vector<std::pair<int, int>> copies;
    int crossing_hexes = 0;      ///< hexes added along crossing edges
    int triple_hexes = 0;        ///< hexes added at triple points
    double offset = 0;           ///< the fraction of the way to the side centroids used
    int rings = 1;               ///< the rings of vertices the untangling moved (see inflate_sheet)
    /// Not ok only because the copies could not be placed: the inflated
    /// connectivity is a valid mesh, and `mesh` holds it at the
    /// untangling's last positions (some hex inverted), `copies` as above.
    bool unplaced = false;
    /// Not placed because the gate (inflate_sheet's `place_if`) said no:
    /// `mesh` holds the valid inflated connectivity with every copy where
    /// its vertex is (without patch labels), `copies` as above; not
    /// `unplaced` (no placement was tried).
    bool gated = false;
};

/// Asked with the inflated connectivity (a valid mesh, every copy at its
/// vertex's position) and the copies (as Inflated::copies) before the
/// copies are placed: whether to place them. The mesh's connectivity is the
/// result's, so a caller that needs only its topology (node types, say) can
/// decide before paying for the placement. Only the sheet's vertices and
/// their copies have hexes other than before (the old hexes keep their
/// indices, the new ones come after them), so only their links can differ.
using PlacementGate = std::function<bool(const HexMesh& connected, const std::vector<std::pair<int, int>>& copies)>;

/// Inflate a sheet (grow_sheet's faces): cut the hexes at each sheet vertex
/// into regions (connected through faces not in the sheet), give every
/// region after the first a new copy of the vertex, and put a hex on every
/// sheet face, along every crossing edge and at every triple point (see the
/// top of this file). Each copy moves 0.3 of the way towards the centroid
/// of its region's hexes; where a hex inverts, the sheet's vertices and
/// copies are untangled: a pattern search raising the smallest scaled
/// Jacobian of their hexes, then, with `minimise` and where the search
/// stalls, the elliptic untangler (untangler.h), the boundary copies held
/// on their constraints (seconds per try). Fails for a one-sided (non-orientable) sheet
/// that does not cross itself, a sheet that does not separate the hexes at
/// a vertex, a crossing edge whose four sectors are not four regions at its
/// ends, a result that is not a valid mesh (a face in three hexes, an
/// interior vertex whose hexes do not close into a sphere, a boundary
/// vertex whose boundary faces do not form one disk), or when untangling
/// leaves a hex inverted (then only, `unplaced` is set and `mesh` and
/// `copies` hold the inflated mesh as the untangling left it, so that a
/// caller may place it otherwise). For a sheet that does not cross itself
/// (two regions at every vertex) this is the plain pillowing.
///
/// `rings` (1..16, else InputError): where the untangling of the sheet's
/// hexes (ring 1: the vertices of the hexes at the sheet and of the new
/// ones) leaves a hex inverted, it is tried again with the interior
/// vertices of every hex judged so far movable as well, up to `rings`
/// rings in all; boundary vertices beyond ring 1 stay where they are.
///
/// Cost O(mesh size), plus the untangling's sweeps over the sheet's hexes
/// (and over each further ring's, where one is needed).
/// `features` (may be null): the shape to keep. m must then carry patch
/// labels (HexMesh::face_patch; else InputError); the result's new boundary
/// faces inherit them (inherit_face_patches), every boundary copy is put on
/// its constraint (a patch, a feature curve or a corner of the reference,
/// boundary_features.h) and the untangling's trial positions too, corners
/// never move, and the untangler holds the others on their constraints.
///
/// `place_if` (may be empty: always place): called once the connectivity is
/// valid, before the placement; where it returns false nothing is placed
/// and the result is `gated` (the placement is most of the cost).
Inflated inflate_sheet(const HexMesh& m, const HexTopology& t, const std::vector<int>& faces, bool minimise = false, int rings = 1,
                       const BoundaryFeatures* features = nullptr, const PlacementGate& place_if = {});

}  // namespace hexnode
