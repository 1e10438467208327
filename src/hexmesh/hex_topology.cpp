#include "hex_topology.h"

#include <algorithm>
#include <string>

#include "error.h"

namespace hexnode {

HexTopology hex_topology(const HexMesh& m) {
    HexTopology t;
    const int nv = static_cast<int>(m.points.size());
    t.vertex_hexes.assign(nv, {});
    t.vertex_edges.assign(nv, {});
    t.vertex_faces.assign(nv, {});
    t.boundary_vertex.assign(nv, 0);
    t.hex_faces.assign(m.hexes.size(), {});
    // Faces and edges are found through their smallest vertex (a dozen
    // each), numbered in order of first appearance.
    std::vector<std::vector<int>> faces_at_low(nv);
    std::vector<std::array<int, 4>> sorted;  // by face: its vertices in increasing order
    auto edge_id = [&t](int a, int b) {     // a < b
        for (int e : t.vertex_edges[a])
            if (t.edges[e].a == a && t.edges[e].b == b) return e;
        return -1;
    };
    for (size_t h = 0; h < m.hexes.size(); ++h) {
        const auto& x = m.hexes[h];
        for (int c = 0; c < 8; ++c) t.vertex_hexes[x[c]].push_back(static_cast<int>(h));
        for (int lf = 0; lf < 6; ++lf) {
            std::array<int, 4> q{x[kHexFace[lf][0]], x[kHexFace[lf][1]], x[kHexFace[lf][2]], x[kHexFace[lf][3]]};
            std::array<int, 4> s = q;
            std::sort(s.begin(), s.end());
            int id = -1;
            for (int f : faces_at_low[s[0]])
                if (sorted[f] == s) id = f;
            if (id < 0) {
                id = static_cast<int>(t.faces.size());
                t.faces.push_back({q, {static_cast<int>(h), -1}});
                sorted.push_back(s);
                faces_at_low[s[0]].push_back(id);
            } else {
                auto& f = t.faces[id];
                if (f.hexes[1] >= 0)
                    throw InputError("the face of vertices " + std::to_string(q[0]) + ", " + std::to_string(q[1]) + ", " + std::to_string(q[2]) +
                                     ", " + std::to_string(q[3]) + " is shared by more than two hexes (" + std::to_string(f.hexes[0]) + ", " +
                                     std::to_string(f.hexes[1]) + ", " + std::to_string(h) + ")");
                f.hexes[1] = static_cast<int>(h);
            }
            t.hex_faces[h][lf] = id;
        }
    }
    for (size_t f = 0; f < t.faces.size(); ++f) {
        const auto& q = t.faces[f].v;
        for (int x : q) t.vertex_faces[x].push_back(static_cast<int>(f));
        for (int i = 0; i < 4; ++i) {
            const auto [a, b] = std::minmax(q[i], q[(i + 1) % 4]);
            int id = edge_id(a, b);
            if (id < 0) {
                id = static_cast<int>(t.edges.size());
                t.edges.push_back({a, b, 0, false, {}});
                t.vertex_edges[a].push_back(id);
                t.vertex_edges[b].push_back(id);
            }
            t.faces[f].e[i] = id;
            auto& e = t.edges[id];
            e.faces.push_back(static_cast<int>(f));
            if (t.faces[f].boundary()) {
                e.boundary = true;
                t.boundary_vertex[q[i]] = 1;
            }
        }
    }
    // Valence: each hex has its 12 edges; count hexes per edge.
    for (const auto& x : m.hexes)
        for (auto& e : kHexEdge) {
            const auto [a, b] = std::minmax(x[e[0]], x[e[1]]);
            ++t.edges[edge_id(a, b)].valence;
        }
    return t;
}

int HexTopology::edge_between(int a, int b) const {
    for (int e : vertex_edges[a])
        if (edges[e].a == b || edges[e].b == b) return e;
    return -1;
}

int HexTopology::face_at(int v, int a, int b) const {
    const int e = edge_between(v, a);
    if (e < 0) return -1;
    for (int f : edges[e].faces) {
        const auto& q = faces[f].v;
        for (int i = 0; i < 4; ++i)
            if (q[i] == v) {
                const int next = q[(i + 1) % 4], prev = q[(i + 3) % 4];
                if ((next == a && prev == b) || (next == b && prev == a)) return f;
            }
    }
    return -1;
}

int HexTopology::other_hex(int f, int h) const { return faces[f].hexes[0] == h ? faces[f].hexes[1] : faces[f].hexes[0]; }

int HexTopology::next_face_around(int e, int h, int came) const {
    const auto& at = edges[e].faces;
    for (int x : hex_faces[h])
        if (x != came && std::find(at.begin(), at.end(), x) != at.end()) return x;
    return -1;
}

std::vector<std::pair<int, int>> HexTopology::walk_around(int e, int f, int h) const {
    std::vector<std::pair<int, int>> steps;
    for (int came = f; steps.size() <= edges[e].faces.size();) {
        const int next = h < 0 ? -1 : next_face_around(e, h, came);
        steps.emplace_back(h, next);
        if (next < 0 || next == f || faces[next].boundary()) break;
        h = other_hex(next, h);
        came = next;
    }
    return steps;
}

int HexTopology::opposite_face(int f, int e) const {
    const auto& hf = faces[f].hexes;
    for (int g : edges[e].faces) {
        if (g == f) continue;
        const auto& hg = faces[g].hexes;
        bool shared = false;
        for (int x : hf)
            for (int y : hg)
                if (x >= 0 && x == y) shared = true;
        if (!shared) return g;
    }
    return -1;
}

}  // namespace hexnode
