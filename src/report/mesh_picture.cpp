// mesh_picture.cpp - see mesh_picture.h.
#include "mesh_picture.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>
#include <numbers>
#include <vector>

#include "error.h"
#include "hex_topology.h"
#include "markup.h"
#include "singular_graph.h"

namespace hexnode {

namespace {

using V3 = std::array<double, 3>;

/// Degree colours of drawing.h, by valence.
const char* valence_colour(int k) { return k == 3 ? "#d62728" : k == 5 ? "#2ca02c" : k >= 6 ? "#1f5fbf" : "#9e9e9e"; }

}  // namespace

std::string svg_mesh_picture(const HexMesh& m, const MeshPictureOptions& o) {
    if (m.hexes.empty()) throw InputError("a mesh picture needs hexes");
    const HexTopology topo = hex_topology(m);
    // The view: rotate about z by the azimuth, then tilt by the elevation;
    // x' to the right, y' up, z' toward the viewer.
    const double a = o.azimuth * std::numbers::pi / 180, e = o.elevation * std::numbers::pi / 180;
    V3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    for (const auto& p : m.points)
        for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
    const V3 c{(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2};
    std::vector<V3> q(m.points.size());
    double extent = 1e-12;
    for (size_t i = 0; i < m.points.size(); ++i) {
        const V3 d{m.points[i][0] - c[0], m.points[i][1] - c[1], m.points[i][2] - c[2]};
        const double x = std::cos(a) * d[0] - std::sin(a) * d[1], y = std::sin(a) * d[0] + std::cos(a) * d[1];
        q[i] = {x, std::cos(e) * d[2] - std::sin(e) * y, std::sin(e) * d[2] + std::cos(e) * y};  // y: depth before the tilt
        q[i][2] = -q[i][2];
        extent = std::max({extent, std::abs(q[i][0]), std::abs(q[i][1])});
    }
    const double top = 24, half = o.size / 2, scale = (half - 12) / extent;
    auto X = [&](int v) { return half + scale * q[static_cast<size_t>(v)][0]; };
    auto Y = [&](int v) { return top + half - scale * q[static_cast<size_t>(v)][1]; };
    // Boundary faces: depth (their centre's), facing (the normal's z'), shade.
    struct Face {
        double depth, shade;
        bool front;
        std::array<int, 4> v;
    };
    std::vector<Face> faces;
    const V3 light{-0.4, 0.5, 0.77};
    for (const auto& f : topo.faces) {
        if (!f.boundary()) continue;
        const auto& p0 = q[static_cast<size_t>(f.v[0])];
        const auto& p1 = q[static_cast<size_t>(f.v[1])];
        const auto& p2 = q[static_cast<size_t>(f.v[2])];
        const auto& p3 = q[static_cast<size_t>(f.v[3])];
        const V3 d1{p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2]}, d2{p3[0] - p1[0], p3[1] - p1[1], p3[2] - p1[2]};
        V3 n{d1[1] * d2[2] - d1[2] * d2[1], d1[2] * d2[0] - d1[0] * d2[2], d1[0] * d2[1] - d1[1] * d2[0]};
        const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        if (len > 0) n = {n[0] / len, n[1] / len, n[2] / len};
        const double lambert = std::abs(n[0] * light[0] + n[1] * light[1] + n[2] * light[2]);
        faces.push_back({(p0[2] + p1[2] + p2[2] + p3[2]) / 4, 0.35 + 0.65 * lambert, n[2] < 0, f.v});  // the outward normal toward the viewer: z' < 0 here
    }
    std::stable_sort(faces.begin(), faces.end(), [](const Face& x, const Face& y) { return x.depth > y.depth; });
    std::ostringstream out;
    out << std::fixed << std::setprecision(2);
    auto polygon = [&](const Face& f, double opacity) {
        const int g = static_cast<int>(std::lround(f.shade * 255));
        char fill[16];
        std::snprintf(fill, sizeof fill, "#%02x%02x%02x", g, g, std::min(255, g + 20));
        out << "<polygon points=\"";
        for (int k = 0; k < 4; ++k) out << (k ? " " : "") << X(f.v[static_cast<size_t>(k)]) << ',' << Y(f.v[static_cast<size_t>(k)]);
        out << "\" fill=\"" << fill << "\" fill-opacity=\"" << opacity << "\" stroke=\"#555\" stroke-width=\"0.6\"/>\n";
    };
    out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << o.size << "\" height=\"" << o.size + top << "\" viewBox=\"0 0 " << o.size << ' '
        << o.size + top << "\" font-family=\"sans-serif\" font-size=\"13\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    if (!o.caption.empty()) out << "<text x=\"" << half << "\" y=\"17\" text-anchor=\"middle\">" << xml_escape(o.caption) << "</text>\n";
    out << "<g>\n";
    for (const Face& f : faces)
        if (!f.front) polygon(f, 0.9);
    out << "</g>\n<g stroke-linecap=\"round\">\n";
    const SingularGraph g = singular_graph(m);
    std::vector<const SingularGraph::Edge*> singular;
    for (const auto& ed : g.edges)
        if (ed.singular()) singular.push_back(&ed);
    std::stable_sort(singular.begin(), singular.end(), [&](const auto* x, const auto* y) {
        return q[static_cast<size_t>(x->a)][2] + q[static_cast<size_t>(x->b)][2] > q[static_cast<size_t>(y->a)][2] + q[static_cast<size_t>(y->b)][2];
    });
    for (const auto* ed : singular)
        out << "<line x1=\"" << X(ed->a) << "\" y1=\"" << Y(ed->a) << "\" x2=\"" << X(ed->b) << "\" y2=\"" << Y(ed->b) << "\" stroke=\""
            << valence_colour(ed->valence) << "\" stroke-width=\"3.5\"><title>valence " << ed->valence << "</title></line>\n";
    for (int v : g.nodes) out << "<circle cx=\"" << X(v) << "\" cy=\"" << Y(v) << "\" r=\"4.5\" fill=\"black\"/>\n";
    out << "</g>\n<g>\n";
    for (const Face& f : faces)
        if (f.front) polygon(f, 0.45);
    out << "</g>\n</svg>\n";
    return out.str();
}

}  // namespace hexnode
