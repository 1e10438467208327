#include "mesh_quality.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace hexnode {

double corner_scaled_jacobian(const HexMesh& m, int h, int c) {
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

double hex_scaled_jacobian(const HexMesh& m, int h) {
    double q = 1;
    for (int c = 0; c < 8; ++c) q = std::min(q, corner_scaled_jacobian(m, h, c));
    return q;
}

double min_scaled_jacobian(const HexMesh& m, const std::vector<int>& hexes) {
    double q = 1;
    for (int h : hexes) q = std::min(q, hex_scaled_jacobian(m, h));
    return q;
}

}  // namespace hexnode
