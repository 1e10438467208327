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

/// m refined `levels` times (0..4): 8^levels times the hexes. Points of m
/// keep their indices; new points follow. Throws InputError for levels out
/// of range or faces shared by more than two hexes (hex_topology). Cost
/// O(8^levels x hexes).
HexMesh refine_hex_mesh(const HexMesh& m, int levels = 1);

}  // namespace hexnode
