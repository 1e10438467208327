// shape_comparison.h - how far two hex meshes' boundaries are apart, both
// ways, and whether their feature edges match.
//
// Distance. Each boundary is sampled at its vertices, the midpoints of its
// edges and the centroids of its triangles; the distance from one boundary to the
// other is the largest distance of a sample from the other's triangles (its
// quads cut along a diagonal, boundary_surface.h), over the first mesh's
// bounding box diagonal. Both directions together are the two-sided
// (sampled) Hausdorff distance.
//
// Features. Feature edges are the boundary edges whose two quads' normals
// differ by the feature angle or more (boundary_features.h, default 30
// degrees). Each feature edge is sampled at its midpoint; a sample is kept
// when it lies within `tolerance` (default 0.5%) of the first mesh's
// diagonal of a feature edge of the other mesh.
#pragma once

#include "hex_mesh.h"

namespace hexnode {

struct ShapeComparison {
    double diagonal = 0;                     ///< a's boundary bounding box diagonal
    double a_to_b = 0, b_to_a = 0;           ///< sampled distances, over the diagonal
    long a_features = 0, a_features_kept = 0;  ///< a's feature-edge samples, and those near a feature edge of b
    long b_features = 0, b_features_kept = 0;  ///< the same from b
    double feature_angle = 30, tolerance = 0.005;
    double hausdorff() const { return a_to_b > b_to_a ? a_to_b : b_to_a; }
};

/// Compare a (the reference) with b. Throws InputError for a mesh without a
/// boundary face, an angle outside (0, 180) or a tolerance outside [0, 1].
/// Cost O(samples x the triangles near each, by a grid).
ShapeComparison compare_shapes(const HexMesh& a, const HexMesh& b, double feature_angle = 30, double tolerance = 0.005);

}  // namespace hexnode
