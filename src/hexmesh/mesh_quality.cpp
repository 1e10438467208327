#include "mesh_quality.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "error.h"

namespace hexnode {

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

double min_scaled_jacobian(const HexMesh& m) {
    double q = 1;
    for (int h = 0; h < static_cast<int>(m.hexes.size()); ++h) q = std::min(q, hex_scaled_jacobian(m, h));
    return q;
}

namespace {

double centre_jacobian(const HexMesh& m, int h) {
    const auto& x = m.hexes[h];
    auto p = [&](int i, int j) { return m.points[x[i]][j]; };
    std::array<std::array<double, 3>, 3> a{};
    for (int j = 0; j < 3; ++j) {
        a[0][j] = (p(1, j) - p(0, j)) + (p(2, j) - p(3, j)) + (p(5, j) - p(4, j)) + (p(6, j) - p(7, j));
        a[1][j] = (p(3, j) - p(0, j)) + (p(2, j) - p(1, j)) + (p(7, j) - p(4, j)) + (p(6, j) - p(5, j));
        a[2][j] = (p(4, j) - p(0, j)) + (p(5, j) - p(1, j)) + (p(6, j) - p(2, j)) + (p(7, j) - p(3, j));
    }
    double len = 1;
    for (auto& v : a) len *= std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    const double det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                       a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
    return len > 0 ? det / len : -1;
}

}  // namespace

double hex_quality(const HexMesh& m, int h, QualityMetric metric) {
    const double q = hex_scaled_jacobian(m, h);
    return metric == QualityMetric::verdict ? std::min(q, centre_jacobian(m, h)) : q;
}

QualityReport quality_report(HexMesh& m, QualityMetric metric, int worst) {
    if (m.hexes.empty()) throw InputError("the mesh has no hexes");
    QualityReport r;
    r.hexes = static_cast<long>(m.hexes.size());
    auto measure = [&] {
        r.per_hex.assign(m.hexes.size(), 0);
        for (size_t h = 0; h < m.hexes.size(); ++h) r.per_hex[h] = hex_quality(m, static_cast<int>(h), metric);
    };
    measure();
    if (std::all_of(r.per_hex.begin(), r.per_hex.end(), [](double q) { return q < 0; })) {
        for (auto& h : m.hexes) h = {h[4], h[5], h[6], h[7], h[0], h[1], h[2], h[3]};
        r.flipped = true;
        measure();
    }
    double sum = 0;
    for (double q : r.per_hex) {
        sum += q;
        r.min = std::min(r.min, q);
        if (q <= 0) {
            ++r.inverted;
        } else {
            ++r.histogram[std::min(9, static_cast<int>(std::ceil(q * 10)) - 1)];
        }
    }
    r.mean = sum / r.hexes;
    // The `worst` lowest, ties in hex order: O(hexes log worst).
    std::vector<int> order(m.hexes.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
    const auto k = static_cast<long>(std::min(order.size(), static_cast<size_t>(std::max(worst, 0))));
    std::partial_sort(order.begin(), order.begin() + k, order.end(),
                      [&](int a, int b) { return r.per_hex[a] < r.per_hex[b] || (r.per_hex[a] == r.per_hex[b] && a < b); });
    for (int i = 0; i < worst && i < static_cast<int>(order.size()); ++i) {
        QualityReport::Worst w;
        w.hex = order[i];
        w.quality = r.per_hex[order[i]];
        for (int v : m.hexes[order[i]])
            for (int j = 0; j < 3; ++j) w.centroid[j] += m.points[v][j] / 8;
        r.worst.push_back(w);
    }
    return r;
}

}  // namespace hexnode
