// hex_refinement.cpp - see hex_refinement.h.
#include "hex_refinement.h"

#include <algorithm>
#include <string>

#include "error.h"
#include "hex_topology.h"

namespace hexnode {
namespace {

// The lattice offsets of the VTK corners (the table in the header).
constexpr int kOffset[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};

int corner_at(int i, int j, int k) {
    for (int c = 0; c < 8; ++c)
        if (kOffset[c][0] * 2 == i && kOffset[c][1] * 2 == j && kOffset[c][2] * 2 == k) return c;
    return -1;
}

std::array<double, 3> mean(const HexMesh& m, const int* v, int count) {
    std::array<double, 3> p{0, 0, 0};
    for (int i = 0; i < count; ++i)
        for (int d = 0; d < 3; ++d) p[d] += m.points[v[i]][d];
    for (double& x : p) x /= count;
    return p;
}

HexMesh refine_once(const HexMesh& m) {
    const HexTopology topo = hex_topology(m);
    HexMesh r;
    r.points = m.points;
    r.ignored_cells = m.ignored_cells;
    r.warnings = m.warnings;
    const int edge0 = int(r.points.size());
    for (auto& e : topo.edges) {
        const int v[2] = {e.a, e.b};
        r.points.push_back(mean(m, v, 2));
    }
    const int face0 = int(r.points.size());
    for (auto& f : topo.faces) r.points.push_back(mean(m, f.v.data(), 4));
    const int cell0 = int(r.points.size());
    for (auto& h : m.hexes) r.points.push_back(mean(m, h.data(), 8));

    for (size_t h = 0; h < m.hexes.size(); ++h) {
        const auto& hex = m.hexes[h];
        // The 27 lattice points of hex h, as mesh vertices.
        int lattice[3][3][3];
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
                for (int k = 0; k < 3; ++k) {
                    const int odd = (i == 1) + (j == 1) + (k == 1);
                    int& out = lattice[i][j][k];
                    if (odd == 0) {
                        out = hex[corner_at(i, j, k)];
                    } else if (odd == 3) {
                        out = cell0 + int(h);
                    } else {
                        // The corners spanned: each odd coordinate takes both 0 and 2.
                        int corners[4], count = 0;
                        for (int a : {0, 2})
                            for (int b : {0, 2})
                                for (int c : {0, 2}) {
                                    const int ii = i == 1 ? a : i, jj = j == 1 ? b : j, kk = k == 1 ? c : k;
                                    const int v = hex[corner_at(ii, jj, kk)];
                                    bool seen = false;
                                    for (int q = 0; q < count; ++q) seen |= corners[q] == v;
                                    if (!seen) corners[count++] = v;
                                }
                        if (odd == 1) {
                            out = edge0 + topo.edge_between(corners[0], corners[1]);
                        } else {
                            // The face: the one of hex h holding all four corners.
                            out = -1;
                            for (int f : topo.hex_faces[h]) {
                                int hits = 0;
                                for (int q = 0; q < 4; ++q)
                                    for (int c : topo.faces[f].v) hits += c == corners[q];
                                if (hits == 4) out = face0 + f;
                            }
                        }
                    }
                    if (out < 0) throw InputError("refine: hex " + std::to_string(h) + " has a repeated corner");
                }
        for (int di = 0; di < 2; ++di)
            for (int dj = 0; dj < 2; ++dj)
                for (int dk = 0; dk < 2; ++dk) {
                    std::array<int, 8> child;
                    for (int c = 0; c < 8; ++c) child[c] = lattice[di + kOffset[c][0]][dj + kOffset[c][1]][dk + kOffset[c][2]];
                    r.hexes.push_back(child);
                }
    }
    return r;
}

}  // namespace

namespace {

void check_levels(int levels) {
    if (levels < 0 || levels > 4) throw InputError("refine: levels must be 0..4, not " + std::to_string(levels));
}

}  // namespace

RefinementSize refinement_size(const HexMesh& m, int levels) {
    check_levels(levels);
    RefinementSize r;
    double v = double(m.points.size()), h = double(m.hexes.size()), e = 0, f = 0;
    if (levels > 0 && h > 0) {
        const HexTopology t = hex_topology(m);
        e = double(t.edges.size());
        f = double(t.faces.size());
    }
    for (int l = 0; l < levels; ++l) {
        v += e + f + h;
        e = 2 * e + 4 * f + 6 * h;
        f = 4 * f + 12 * h;
        h *= 8;
    }
    r.hexes = static_cast<long long>(h);
    r.points = static_cast<long long>(v);
    r.memory_bytes = h * kRefinementBytesPerHex;
    r.file_bytes = h * kRefinementFileBytesPerHex;
    return r;
}

HexMesh refine_hex_mesh(const HexMesh& m, int levels) {
    check_levels(levels);
    HexMesh r = m;
    for (int l = 0; l < levels; ++l) r = refine_once(r);
    return r;
}

}  // namespace hexnode
