#include "singular_graph.h"

#include <ostream>

#include <algorithm>
#include <map>

#include "error.h"
#include "face_list.h"

namespace hexnode {

SingularGraph singular_graph(const HexMesh& m) {
    SingularGraph g;
    const int nv = static_cast<int>(m.points.size());
    g.vertex_hexes.assign(nv, {});
    std::map<std::pair<int, int>, int> edge;
    for (size_t i = 0; i < m.hexes.size(); ++i) {
        const auto& h = m.hexes[i];
        for (int c = 0; c < 8; ++c) {
            g.vertex_hexes[h[c]].push_back(static_cast<int>(i));
            for (int k = 0; k < 3; ++k) {
                int d = kCornerFrame[c][k];
                if (d < c) continue;
                auto key = std::minmax(h[c], h[d]);
                auto [it, fresh] = edge.emplace(key, static_cast<int>(g.edges.size()));
                if (fresh) g.edges.push_back({key.first, key.second, 0, false});
                ++g.edges[it->second].valence;
            }
        }
    }
    // Boundary: quad faces with one hex.
    const auto& F = kHexFace;
    std::map<std::array<int, 4>, std::pair<int, std::array<int, 4>>> faces;
    for (const auto& h : m.hexes)
        for (auto& f : F) {
            std::array<int, 4> q{h[f[0]], h[f[1]], h[f[2]], h[f[3]]}, s = q;
            std::sort(s.begin(), s.end());
            auto& e = faces[s];
            ++e.first;
            e.second = q;
        }
    g.boundary_vertex.assign(nv, 0);
    for (auto& [k, f] : faces) {
        if (f.first != 1) continue;
        for (int i = 0; i < 4; ++i) {
            g.boundary_vertex[f.second[i]] = 1;
            auto key = std::minmax(f.second[i], f.second[(i + 1) % 4]);
            g.edges[edge.at(key)].boundary = true;
        }
    }
    g.singular_degree.assign(nv, 0);
    std::vector<std::vector<int>> sing_at(nv);
    for (size_t e = 0; e < g.edges.size(); ++e)
        if (g.edges[e].singular()) {
            ++g.singular_degree[g.edges[e].a];
            ++g.singular_degree[g.edges[e].b];
            sing_at[g.edges[e].a].push_back(static_cast<int>(e));
            sing_at[g.edges[e].b].push_back(static_cast<int>(e));
        }
    for (int v = 0; v < nv; ++v)
        if (!g.boundary_vertex[v] && g.singular_degree[v] > 2) g.nodes.push_back(v);
    // Curves: walk from every unused singular edge; a chain passes through a
    // vertex with exactly two singular edges that is not on the boundary.
    std::vector<char> used(g.edges.size(), 0);
    auto through = [&](int v) { return g.singular_degree[v] == 2 && !g.boundary_vertex[v]; };
    for (size_t e0 = 0; e0 < g.edges.size(); ++e0) {
        if (!g.edges[e0].singular() || used[e0]) continue;
        // Extend in both directions from e0.
        auto walk = [&](int v, int e) {
            std::vector<int> path;
            while (through(v)) {
                int next = sing_at[v][0] == e ? sing_at[v][1] : sing_at[v][0];
                if (used[next]) break;
                used[next] = 1;
                e = next;
                v = g.edges[e].a == v ? g.edges[e].b : g.edges[e].a;
                path.push_back(v);
            }
            return path;
        };
        used[e0] = 1;
        SingularGraph::Curve c;
        c.valence = g.edges[e0].valence;
        auto fwd = walk(g.edges[e0].b, static_cast<int>(e0));
        auto bwd = walk(g.edges[e0].a, static_cast<int>(e0));
        std::reverse(bwd.begin(), bwd.end());
        c.vertices = bwd;
        c.vertices.push_back(g.edges[e0].a);
        c.vertices.push_back(g.edges[e0].b);
        c.vertices.insert(c.vertices.end(), fwd.begin(), fwd.end());
        c.closed = c.vertices.size() > 2 && c.vertices.front() == c.vertices.back() && through(c.vertices.front());
        for (size_t i = 0; i + 1 < c.vertices.size(); ++i) {
            auto it = edge.find(std::minmax(c.vertices[i], c.vertices[i + 1]));
            if (it != edge.end() && g.edges[it->second].valence != c.valence) c.valence = 0;
        }
        g.curves.push_back(std::move(c));
    }
    return g;
}

Triangulation vertex_link(const HexMesh& m, const SingularGraph& g, int v, std::vector<int>* ends) {
    return vertex_link(m, g.vertex_hexes.at(v), v, ends);
}

Triangulation vertex_link(const HexMesh& m, const std::vector<int>& hexes, int v, std::vector<int>* ends) {
    std::vector<std::array<int, 3>> tri;
    std::vector<int> others;
    for (int hi : hexes) {
        const auto& h = m.hexes[hi];
        int c = static_cast<int>(std::find(h.begin(), h.end(), v) - h.begin());
        std::array<int, 3> t{h[kCornerFrame[c][0]], h[kCornerFrame[c][1]], h[kCornerFrame[c][2]]};
        tri.push_back(t);
        others.insert(others.end(), t.begin(), t.end());
    }
    std::sort(others.begin(), others.end());
    others.erase(std::unique(others.begin(), others.end()), others.end());
    for (auto& t : tri)
        for (int& x : t) x = static_cast<int>(std::lower_bound(others.begin(), others.end(), x) - others.begin());
    if (ends) *ends = others;
    try {
        orient_faces(tri);  // from the triangles alone: a hex's corner order does not matter
        return from_faces(tri);
    } catch (const InputError& e) {
        throw InputError("vertex " + std::to_string(v + m.first_index) + ": its hexes do not form a sphere around it (a non-manifold vertex): " + e.what());
    }
}

void write_singular_graph_vtk(const HexMesh& m, const SingularGraph& g, std::ostream& out, const std::string& title) {
    std::vector<const SingularGraph::Edge*> se;
    for (auto& e : g.edges)
        if (e.singular()) se.push_back(&e);
    out << "# vtk DataFile Version 3.0\n" << title << "\nASCII\nDATASET POLYDATA\nPOINTS " << m.points.size() << " double\n";
    out.precision(17);
    for (auto& p : m.points) out << p[0] << " " << p[1] << " " << p[2] << "\n";
    out << "VERTICES " << g.nodes.size() << " " << 2 * g.nodes.size() << "\n";
    for (int v : g.nodes) out << "1 " << v << "\n";
    out << "LINES " << se.size() << " " << 3 * se.size() << "\n";
    for (auto* e : se) out << "2 " << e->a << " " << e->b << "\n";
    out << "CELL_DATA " << g.nodes.size() + se.size() << "\nSCALARS valence int 1\nLOOKUP_TABLE default\n";
    for (size_t i = 0; i < g.nodes.size(); ++i) out << "0\n";
    for (auto* e : se) out << e->valence << "\n";
}

}  // namespace hexnode
