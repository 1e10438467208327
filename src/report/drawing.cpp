#include "drawing.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "markup.h"
#include "signature.h"
#include "split.h"
#include "tutte_embedding.h"

namespace hexnode {

namespace {

/// Smallest distance between two vertices once the drawing's bounding box
/// is stretched to the unit square (what svg_drawing does).
double spread(const std::vector<std::array<double, 2>>& p) {
    double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
    for (auto& q : p) x0 = std::min(x0, q[0]), x1 = std::max(x1, q[0]), y0 = std::min(y0, q[1]), y1 = std::max(y1, q[1]);
    double best = 1e9;
    for (size_t a = 0; a < p.size(); ++a)
        for (size_t b = a + 1; b < p.size(); ++b)
            best = std::min(best, std::hypot((p[a][0] - p[b][0]) / (x1 - x0), (p[a][1] - p[b][1]) / (y1 - y0)));
    return best;
}

}  // namespace

std::array<int, 3> best_outer_face(const Triangulation& t) {
    auto faces = t.faces();
    auto degree_sum = [&](const std::array<int, 3>& f) { return t.degree(f[0]) + t.degree(f[1]) + t.degree(f[2]); };
    std::stable_sort(faces.begin(), faces.end(), [&](auto& a, auto& b) { return degree_sum(a) > degree_sum(b); });
    if (faces.size() > kOuterFaceTrials) faces.resize(kOuterFaceTrials);
    std::array<int, 3> best = faces[0];
    double best_spread = -1;
    for (auto& f : faces) {
        const double s = spread(tutte_embedding(t, f));
        if (s > best_spread + 1e-12) best_spread = s, best = f;
    }
    return best;
}

std::string svg_drawing_elements(const Triangulation& t, const DrawOptions& o) {
    auto p = tutte_embedding(t, best_outer_face(t));
    // An affine map (which keeps straight-line drawings planar) fits the
    // embedding's bounding box to the area below the caption.
    const double S = o.size, margin = 14, top = 32;
    double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
    for (auto& q : p) x0 = std::min(x0, q[0]), x1 = std::max(x1, q[0]), y0 = std::min(y0, q[1]), y1 = std::max(y1, q[1]);
    auto X = [&](int v) { return margin + (S - 2 * margin) * (p[v][0] - x0) / (x1 - x0); };
    auto Y = [&](int v) { return top + (S + 24 - margin - top) * (y1 - p[v][1]) / (y1 - y0); };
    auto color = [](int d) { return d == 3 ? "#d62728" : d == 4 ? "#9e9e9e" : d == 5 ? "#2ca02c" : "#1f5fbf"; };
    std::string s;
    char b[256];
    std::snprintf(b, sizeof b, "<rect width=\"%.0f\" height=\"%.0f\" fill=\"white\"/>\n<g stroke=\"#444\" stroke-width=\"1.2\">\n", S, S + 24);
    s += b;
    std::vector<std::pair<int, int>> thick;
    for (size_t i = 0; i < o.cycle.size(); ++i) {
        int a = o.cycle[i], c = o.cycle[(i + 1) % o.cycle.size()];
        thick.push_back({std::min(a, c), std::max(a, c)});
    }
    for (int v = 0; v < t.n(); ++v)
        for (int w : t.neighbours(v)) {
            if (w < v) continue;
            bool hl = std::find(thick.begin(), thick.end(), std::make_pair(v, w)) != thick.end();
            std::snprintf(b, sizeof b, "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\"%s/>\n", X(v), Y(v), X(w), Y(w),
                          hl ? " stroke=\"#ff7f0e\" stroke-width=\"5\"" : "");
            s += b;
        }
    s += "</g>\n<g font-family=\"sans-serif\" font-size=\"10\" text-anchor=\"middle\">\n";
    for (int v = 0; v < t.n(); ++v) {
        std::snprintf(b, sizeof b,
                      "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"8\" fill=\"%s\" stroke=\"black\"><title>vertex %d, degree %d</title></circle>"
                      "<text x=\"%.2f\" y=\"%.2f\" fill=\"white\">%d</text>\n",
                      X(v), Y(v), color(t.degree(v)), v, t.degree(v), X(v), Y(v) + 3.5, t.degree(v));
        s += b;
    }
    const std::string cap = o.caption.empty() ? signature_of(t).str() : o.caption;
    std::snprintf(b, sizeof b, "</g>\n<text x=\"%.0f\" y=\"18\" font-family=\"sans-serif\" font-size=\"15\" text-anchor=\"middle\">", S / 2);
    s += b;
    s += xml_escape(cap) + "</text>\n";
    return s;
}

std::string svg_drawing(const Triangulation& t, const DrawOptions& o) {
    char b[160];
    std::snprintf(b, sizeof b, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" viewBox=\"0 0 %.0f %.0f\">\n",
                  o.size, o.size + 24, o.size, o.size + 24);
    return b + svg_drawing_elements(t, o) + "</svg>\n";
}

}  // namespace hexnode
