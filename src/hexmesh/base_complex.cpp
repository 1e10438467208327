#include "base_complex.h"

#include <numeric>
#include <vector>

namespace hexnode {

BaseComplex base_complex(const HexMesh& m, const HexTopology& t) {
    BaseComplex r;
    std::vector<char> cut(t.faces.size(), 0);
    std::vector<int> todo;
    auto singular = [&](int e) { return t.edges[e].boundary ? t.edges[e].valence != 2 : t.edges[e].valence != 4; };
    for (size_t e = 0; e < t.edges.size(); ++e) {
        if (!singular(static_cast<int>(e))) continue;
        for (int f : t.edges[e].faces)
            if (!t.faces[f].boundary() && !cut[f]) cut[f] = 1, todo.push_back(f);
    }
    while (!todo.empty()) {  // continue each separatrix face straight across its regular edges
        const int f = todo.back();
        todo.pop_back();
        for (int k = 0; k < 4; ++k) {
            const int e = t.faces[f].e[k];
            if (e < 0 || singular(e)) continue;
            const int g = t.opposite_face(f, e);
            if (g >= 0 && !t.faces[g].boundary() && !cut[g]) cut[g] = 1, todo.push_back(g);
        }
    }
    std::vector<int> parent(m.hexes.size());
    std::iota(parent.begin(), parent.end(), 0);
    auto root = [&](int x) {
        while (parent[x] != x) x = parent[x] = parent[parent[x]];
        return x;
    };
    for (size_t f = 0; f < t.faces.size(); ++f) {
        if (t.faces[f].boundary()) continue;
        if (cut[f]) {
            ++r.separatrix_faces;
            continue;
        }
        parent[root(t.faces[f].hexes[0])] = root(t.faces[f].hexes[1]);
    }
    for (size_t h = 0; h < m.hexes.size(); ++h) r.blocks += root(static_cast<int>(h)) == static_cast<int>(h);
    return r;
}

}  // namespace hexnode
