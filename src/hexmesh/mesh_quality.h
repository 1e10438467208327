// mesh_quality.h - the scaled Jacobian of hex corners (the paper's and
// HexaLab's measure of hex quality).
//
// At corner c of a hex, the three edges to the corners of its frame
// (kCornerFrame, hex_mesh.h) are e1, e2, e3; the corner's scaled Jacobian is
// det(e1, e2, e3) / (|e1| |e2| |e3|), in [-1, 1]: 1 for a cube's corner, 0
// for a flat corner, negative for an inverted one. A hex's scaled Jacobian
// is the smallest over its 8 corners. Verdict's variant (`verdict`) adds a
// ninth Jacobian at the centre, from the three principal axes
//   X1 = (p1 - p0) + (p2 - p3) + (p5 - p4) + (p6 - p7)
//   X2 = (p3 - p0) + (p2 - p1) + (p7 - p4) + (p6 - p5)
//   X3 = (p4 - p0) + (p5 - p1) + (p6 - p2) + (p7 - p3).
#pragma once

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "hex_mesh.h"

namespace hexnode {

/// Scaled Jacobian of corner c (0..7) of hex h; -1 when an edge has length 0.
/// Precondition: h and its corners are valid indices. Cost O(1). Inline:
/// the pattern searches spend a third of their time here.
inline double corner_scaled_jacobian(const HexMesh& m, int h, int c) {
    const auto& x = m.hexes[h];
    const auto& o = m.points[x[c]];
    std::array<std::array<double, 3>, 3> e{};
    double len = 1;
    for (int k = 0; k < 3; ++k) {
        double l2 = 0;
        for (int j = 0; j < 3; ++j) {
            e[k][j] = m.points[x[kCornerFrame[c][k]]][j] - o[j];
            l2 += e[k][j] * e[k][j];
        }
        len *= std::sqrt(l2);
    }
    const double det = e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) - e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
                       e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
    return len > 0 ? det / len : -1;
}

/// The smallest corner value of hex h. Cost O(1).
double hex_scaled_jacobian(const HexMesh& m, int h);

/// The smallest over the listed hexes (1 for an empty list). Cost O(list).
double min_scaled_jacobian(const HexMesh& m, const std::vector<int>& hexes);
/// The smallest over all of m's hexes (1 for none). Cost O(hexes).
double min_scaled_jacobian(const HexMesh& m);

enum class QualityMetric {
    corners,  ///< the 8 corners (the paper's and HexaLab's scaled Jacobian)
    verdict,  ///< the 8 corners and the centre (Verdict's hex scaled Jacobian)
};

/// Hex h's scaled Jacobian by the metric. Cost O(1).
double hex_quality(const HexMesh& m, int h, QualityMetric metric);

struct QualityReport {
    long hexes = 0;
    double min = 1, mean = 0;
    long inverted = 0;                ///< hexes with quality <= 0
    std::array<long, 10> histogram{}; ///< hexes with quality in (i/10, (i+1)/10]; inverted ones not counted
    struct Worst {
        int hex = -1;
        double quality = 0;
        std::array<double, 3> centroid{};
    };
    std::vector<Worst> worst;         ///< the lowest, in increasing quality
    std::vector<double> per_hex;      ///< quality of every hex
    bool flipped = false;             ///< every hex was inverted: all were flipped first
};

/// The quality of every hex of m. When every hex is inverted (a mesh whose
/// corner order is mirrored as a whole), each hex's corner order is flipped
/// (bottom and top swapped) in m first, and `flipped` says so. Keeps the
/// `worst` lowest hexes. Throws InputError for a mesh without hexes. Cost
/// O(hexes log worst).
QualityReport quality_report(HexMesh& m, QualityMetric metric, int worst = 10);

}  // namespace hexnode
