// ovm_mesh.cpp - see ovm_mesh.h.
#include "ovm_mesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "error.h"
#include "mesh_tokens.h"

namespace hexnode {

namespace {

using mesh_text::Tokens;

/// Each hexahedron's half-faces in OpenVolumeMesh's order (XF, XB, YF, YB,
/// ZF, ZB), as hexnode corners, each pointing into the hex (ovm_mesh.h).
constexpr int kOvmHalfFace[6][4] = {{1, 2, 3, 0}, {7, 6, 5, 4}, {3, 2, 6, 7}, {4, 5, 1, 0}, {3, 7, 4, 0}, {2, 1, 5, 6}};

/// A face's vertices as a sorted key (which face, whatever its orientation).
std::array<int, 4> key_of(std::array<int, 4> v) {
    std::sort(v.begin(), v.end());
    return v;
}

/// The hexahedron whose inward half-face loops are `loops` (six quads, any
/// order): corners 0..3 from the first, 4..7 along the edges leaving them.
/// False when they do not close into one, consistently oriented.
bool hexahedron_of(const std::array<std::array<int, 4>, 6>& loops, std::array<int, 8>& h) {
    // Consistent orientation: every directed edge once, and its reverse once.
    std::map<std::pair<int, int>, int> directed;
    for (const auto& l : loops)
        for (int i = 0; i < 4; ++i) ++directed[{l[static_cast<size_t>(i)], l[static_cast<size_t>((i + 1) % 4)]}];
    if (directed.size() != 24) return false;
    for (const auto& [e, count] : directed)
        if (count != 1 || !directed.count({e.second, e.first})) return false;
    // Corners 0 1 2 3 are the first half-face's loop from its last vertex:
    // an XF half-face (corners 1 2 3 0, ovm_mesh.h) gives the hex back as
    // written.
    const std::array<int, 4> bottom{loops[0][3], loops[0][0], loops[0][1], loops[0][2]};
    for (int i = 0; i < 4; ++i) {
        const int x = bottom[static_cast<size_t>(i)];
        int top = -1;
        for (const auto& [e, count] : directed) {
            if (e.first != x || std::find(bottom.begin(), bottom.end(), e.second) != bottom.end()) continue;
            if (top >= 0 && top != e.second) return false;
            top = e.second;
        }
        if (top < 0) return false;
        h[static_cast<size_t>(i)] = x;
        h[static_cast<size_t>(i + 4)] = top;
    }
    // The six faces are the hexahedron's.
    std::vector<std::array<int, 4>> want, got;
    for (const auto& f : kHexFace) want.push_back(key_of({h[static_cast<size_t>(f[0])], h[static_cast<size_t>(f[1])], h[static_cast<size_t>(f[2])], h[static_cast<size_t>(f[3])]}));
    for (const auto& l : loops) got.push_back(key_of(l));
    std::sort(want.begin(), want.end());
    std::sort(got.begin(), got.end());
    return want == got;
}

}  // namespace

HexMesh read_ovm(const std::string& path, bool strict) {
    Tokens tk(path);
    HexMesh m;
    std::string t;
    if (!tk.next(t) || t != "OVM") tk.fail("not an OpenVolumeMesh file (it does not start with \"OVM ASCII\")");
    t = tk.need("ASCII");
    if (t == "BINARY") tk.fail("binary OVM is not supported (write it as OVM ASCII)");
    if (t != "ASCII") tk.fail("expected ASCII after OVM, got \"" + t + "\"");
    auto section = [&](const char* name) {
        if (tk.need(name) != name) tk.fail(std::string("expected the ") + name + " section");
    };
    section("Vertices");
    const long nv = tk.count("the vertex count", 6);  // "0 0 0\n"
    m.points.resize(static_cast<size_t>(nv));
    for (long i = 0; i < nv; ++i)
        for (int k = 0; k < 3; ++k) m.points[static_cast<size_t>(i)][static_cast<size_t>(k)] = tk.real("a coordinate of vertex " + std::to_string(i));
    section("Edges");
    const long ne = tk.count("the edge count", 4);  // "0 1\n"
    std::vector<std::array<int, 2>> edges(static_cast<size_t>(ne));
    auto index = [&](long hi, const std::string& what) {
        const long v = tk.integer(what);
        if (v < 0 || v >= hi) tk.fail(what + " " + std::to_string(v) + " is outside 0.." + std::to_string(hi - 1));
        return static_cast<int>(v);
    };
    for (long e = 0; e < ne; ++e) {
        auto& ed = edges[static_cast<size_t>(e)];
        ed = {index(nv, "a vertex of edge " + std::to_string(e)), index(nv, "a vertex of edge " + std::to_string(e))};
        if (ed[0] == ed[1]) tk.fail("edge " + std::to_string(e) + " joins vertex " + std::to_string(ed[0]) + " to itself");
    }
    section("Faces");
    const long nf = tk.count("the face count", 8);  // "3 0 2 4\n"
    std::vector<size_t> face_start{0};
    std::vector<int> face_vertices;  // each face's loop, from its half-edges' first vertices
    for (long f = 0; f < nf; ++f) {
        const std::string who = "face " + std::to_string(f);
        const long k = tk.integer("the half-edge count of " + who);
        if (k < 3 || k > 1000) tk.fail(who + " has " + std::to_string(k) + " half-edges");
        std::vector<std::array<int, 2>> he(static_cast<size_t>(k));
        for (auto& h : he) {
            const int x = index(2 * ne, "a half-edge of " + who);
            const auto& ed = edges[static_cast<size_t>(x / 2)];
            h = x % 2 ? std::array<int, 2>{ed[1], ed[0]} : ed;
        }
        for (size_t i = 0; i < he.size(); ++i)
            if (he[i][1] != he[(i + 1) % he.size()][0]) tk.fail(who + ": its half-edges do not form a loop (half-edge " + std::to_string(i) + " ends at vertex " +
                                                                 std::to_string(he[i][1]) + ", the next starts at " + std::to_string(he[(i + 1) % he.size()][0]) + ")");
        for (const auto& h : he) face_vertices.push_back(h[0]);
        face_start.push_back(face_vertices.size());
    }
    section("Polyhedra");
    const long nc = tk.count("the polyhedron count", 4);  // "1 0\n"
    for (long c = 0; c < nc; ++c) {
        const std::string who = "polyhedron " + std::to_string(c);
        const long k = tk.integer("the half-face count of " + who);
        if (k < 1 || k > 10000) tk.fail(who + " has " + std::to_string(k) + " half-faces");
        std::vector<int> hf(static_cast<size_t>(k));
        for (int& x : hf) x = index(2 * nf, "a half-face of " + who);
        bool quads = k == 6;
        for (int x : hf) quads = quads && face_start[static_cast<size_t>(x / 2) + 1] - face_start[static_cast<size_t>(x / 2)] == 4;
        if (!quads) {
            if (strict) tk.fail(who + " is not a hexahedron (" + std::to_string(k) + " half-faces), and --strict is on");
            ++m.ignored_cells;
            continue;
        }
        std::array<std::array<int, 4>, 6> loops{};
        for (size_t i = 0; i < 6; ++i) {
            const int* v = face_vertices.data() + face_start[static_cast<size_t>(hf[i] / 2)];
            loops[i] = hf[i] % 2 ? std::array<int, 4>{v[0], v[3], v[2], v[1]} : std::array<int, 4>{v[0], v[1], v[2], v[3]};
        }
        std::array<int, 8> h{};
        if (!hexahedron_of(loops, h)) tk.fail(who + ": its six quadrilateral half-faces do not close into a consistently oriented hexahedron");
        mesh_text::check_corners(tk, h, nv, c);
        m.hexes.push_back(h);
    }
    if (m.ignored_cells) m.warnings.push_back(path + ": ignored " + std::to_string(m.ignored_cells) + " polyhedra that are not hexahedra");
    if (m.hexes.empty()) tk.fail("no hexahedra");
    return m;
}

void write_ovm(const HexMesh& m, std::ostream& out, const std::string&) {
    for (size_t v = 0; v < m.points.size(); ++v)
        for (double x : m.points[v])
            if (!std::isfinite(x)) throw std::logic_error("refusing to write vertex " + std::to_string(v + m.first_index) + ": a coordinate is not finite");
    std::map<std::pair<int, int>, int> edge_index;       // (smaller, larger) -> edge
    std::vector<std::array<int, 2>> edges;               // as first met
    std::map<std::array<int, 4>, int> face_index;        // sorted corners -> face
    std::vector<std::array<int, 4>> faces;               // loops as first met
    std::ostringstream polyhedra, face_text;
    auto halfedge = [&](int a, int b) {
        auto [it, fresh] = edge_index.try_emplace({std::min(a, b), std::max(a, b)}, static_cast<int>(edges.size()));
        if (fresh) edges.push_back({a, b});
        return 2 * it->second + (edges[static_cast<size_t>(it->second)][0] == a ? 0 : 1);
    };
    for (const auto& h : m.hexes) {
        polyhedra << 6;
        for (const auto& f : kOvmHalfFace) {
            const std::array<int, 4> loop{h[static_cast<size_t>(f[0])], h[static_cast<size_t>(f[1])], h[static_cast<size_t>(f[2])], h[static_cast<size_t>(f[3])]};
            auto [it, fresh] = face_index.try_emplace(key_of(loop), static_cast<int>(faces.size()));
            if (fresh) faces.push_back(loop);
            const auto& stored = faces[static_cast<size_t>(it->second)];
            const long at = std::find(stored.begin(), stored.end(), loop[0]) - stored.begin();
            const bool same = stored[static_cast<size_t>((at + 1) % 4)] == loop[1];  // else the other way round
            polyhedra << ' ' << 2 * it->second + (same ? 0 : 1);
        }
        polyhedra << '\n';
    }
    for (const auto& f : faces) {
        face_text << 4;
        for (int i = 0; i < 4; ++i) face_text << ' ' << halfedge(f[static_cast<size_t>(i)], f[static_cast<size_t>((i + 1) % 4)]);
        face_text << '\n';
    }
    out << "OVM ASCII\nVertices\n" << m.points.size() << "\n";
    out.precision(17);
    for (const auto& p : m.points) out << p[0] << " " << p[1] << " " << p[2] << "\n";
    out << "Edges\n" << edges.size() << "\n";
    for (const auto& e : edges) out << e[0] << " " << e[1] << "\n";
    out << "Faces\n" << faces.size() << "\n" << face_text.str() << "Polyhedra\n" << m.hexes.size() << "\n" << polyhedra.str();
}

}  // namespace hexnode
