// hex_refinement.h - uniform refinement of a hex mesh: every hex into 2x2x2.
//
// One level puts a new vertex at each edge midpoint, each face centre (the
// mean of its 4 corners) and each hex centre (the mean of its 8), shared
// between the hexes that share the edge or face. A hex's 27 lattice points
// (i, j, k), each in {0, 1, 2}, sit at its corners (all even), edges (one
// odd), faces (two odd) and centre; child (di, dj, dk) takes the lattice
// points (di, dj, dk) + the corner offsets of the VTK order (hex_mesh.h):
//
//     corner  0       1       2       3       4       5       6       7
//     offset (0,0,0) (1,0,0) (1,1,0) (0,1,0) (0,0,1) (1,0,1) (1,1,1) (0,1,1)
//
// so children keep their parent's orientation. Refinement keeps the
// singular structure: old edges split into two edges of the same valence,
// new interior edges have valence 4, and the link of every old vertex keeps
// its type (it gains no hexes). The paper's scaled Jacobian bounds hold
// "regardless of resolution"; refining gives the optimiser the freedom a
// coarse local mesh lacks.
#pragma once

#include "hex_mesh.h"

namespace hexnode {

/// What `levels` refinements of a mesh make, known before any is made.
struct RefinementSize {
    long long hexes = 0, points = 0;  ///< exact: 8^levels x hexes; each level adds a point per edge, face and hex
    double memory_bytes = 0;          ///< the peak of refine_hex_mesh (kRefinementBytesPerHex per output hex)
    double file_bytes = 0;            ///< the written mesh, .vtk or .mesh (kRefinementFileBytesPerHex per output hex)
};

/// Peak memory of refine_hex_mesh per hex of its output, measured: cactus
/// (4,128 hexes) refined 3 times is 2,113,536 hexes at 461 MB resident
/// (218 bytes a hex; 245 at 2 levels), rounded up for the allocator.
constexpr double kRefinementBytesPerHex = 280;
/// The written file per output hex, measured on the same: 127 bytes (.mesh),
/// 123 (.vtk).
constexpr double kRefinementFileBytesPerHex = 130;

/// The size of m refined `levels` times (0..4), from m's edge and face
/// counts: per level V' = V + E + F + H, E' = 2E + 4F + 6H, F' = 4F + 12H,
/// H' = 8H. Throws InputError for levels out of range or faces shared by
/// more than two hexes. Cost O(hexes of m).
RefinementSize refinement_size(const HexMesh& m, int levels);

/// m refined `levels` times (0..4): 8^levels times the hexes. Points of m
/// keep their indices; new points follow. Throws InputError for levels out
/// of range or faces shared by more than two hexes (hex_topology). Cost
/// O(8^levels x hexes).
HexMesh refine_hex_mesh(const HexMesh& m, int levels = 1);

}  // namespace hexnode
