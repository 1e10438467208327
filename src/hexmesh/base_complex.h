// base_complex.h - the base complex of a hex mesh (Gao et al., "Structured
// volume decomposition via generalized sweeping", 2015): the blocks into
// which the separatrices of its singular structure cut it.
//
// Singular edges: interior edges of valence != 4 and boundary edges of
// valence != 2 (a feature where the boundary bends by other than a right
// angle's worth of hexes). Separatrices: every interior face at a singular
// edge, continued straight across each regular edge it reaches (the face at
// that edge sharing no hex with it, hex_topology.h's opposite_face) until
// the boundary or another singular edge. The blocks are the components of
// the hexes joined across the faces that are not separatrix faces. A grid
// is one block; every inflation that adds singular curves may cut more (the
// paper warns that decomposition may enlarge the base complex).
#pragma once

#include "hex_mesh.h"
#include "hex_topology.h"

namespace hexnode {

struct BaseComplex {
    long blocks = 0;            ///< components of hexes (0 for a mesh without hexes)
    long separatrix_faces = 0;  ///< interior faces on a separatrix
};

/// The base complex of m (t = hex_topology(m)). Never throws. Cost O(faces).
BaseComplex base_complex(const HexMesh& m, const HexTopology& t);

}  // namespace hexnode
