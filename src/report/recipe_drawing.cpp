#include "recipe_drawing.h"

#include <graphviz/gvc.h>

#include <cstdio>
#include <memory>
#include <vector>

#include "drawing.h"
#include "error.h"
#include "markup.h"

namespace hexnode {

namespace {

/// Graphviz's C API takes char* for names it does not modify.
char* cs(const char* s) { return const_cast<char*>(s); }

struct GraphvizLayout {
    GVC_t* gvc = gvContext();
    Agraph_t* g = agopen(cs("recipe"), Agdirected, nullptr);
    bool laid_out = false;
    ~GraphvizLayout() {
        if (laid_out) gvFreeLayout(gvc, g);
        agclose(g);
        gvFreeContext(gvc);
    }
};

}  // namespace

std::string svg_recipe_tree(const RecipeTree& tree, const RecipeDrawOptions& o) {
    if (!tree.found()) throw InputError("svg_recipe_tree: no decomposition to draw");
    const double S = std::max(80.0, o.box), W = S, H = S + 24 + 22;  // drawing + caption band + recipe line
    GraphvizLayout L;
    agsafeset(L.g, cs("nodesep"), cs("0.35"), cs(""));
    agsafeset(L.g, cs("ranksep"), cs("0.6"), cs(""));
    char buf[64];
    std::vector<Agnode_t*> nodes;
    for (size_t i = 0; i < tree.nodes.size(); ++i) {
        std::snprintf(buf, sizeof buf, "n%zu", i);
        Agnode_t* n = agnode(L.g, buf, 1);
        agsafeset(n, cs("shape"), cs("box"), cs(""));
        agsafeset(n, cs("fixedsize"), cs("true"), cs(""));
        agsafeset(n, cs("label"), cs(""), cs(""));
        std::snprintf(buf, sizeof buf, "%.4f", (W + 12) / 72.0);
        agsafeset(n, cs("width"), buf, cs(""));
        std::snprintf(buf, sizeof buf, "%.4f", (H + 12) / 72.0);
        agsafeset(n, cs("height"), buf, cs(""));
        nodes.push_back(n);
    }
    std::vector<Agedge_t*> edges;
    for (size_t i = 0; i < tree.nodes.size(); ++i)
        if (!tree.nodes[i].is_leaf())
            for (int c : {tree.nodes[i].left, tree.nodes[i].right}) edges.push_back(agedge(L.g, nodes[i], nodes[c], nullptr, 1));
    if (gvLayout(L.gvc, L.g, "dot") != 0)
        throw InputError("Graphviz could not lay out the recipe tree (is the graphviz dot layout plugin installed?)");
    L.laid_out = true;

    const boxf bb = GD_bb(L.g);
    const double margin = 10, width = bb.UR.x - bb.LL.x + 2 * margin, height = bb.UR.y - bb.LL.y + 2 * margin;
    auto X = [&](double x) { return x - bb.LL.x + margin; };
    auto Y = [&](double y) { return bb.UR.y - y + margin; };
    std::string s;
    char b[512];
    std::snprintf(b, sizeof b,
                  "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" "
                  "viewBox=\"0 0 %.0f %.0f\">\n<title>decomposition of %s: %d splits</title>\n",
                  width, height, width, height, xml_escape(tree.nodes[0].signature).c_str(), tree.splits());
    s += b;
    s += "<defs><marker id=\"arrow\" viewBox=\"0 0 10 10\" refX=\"10\" refY=\"5\" markerWidth=\"8\" markerHeight=\"8\" orient=\"auto\">"
         "<path d=\"M0,0 L10,5 L0,10 z\" fill=\"#333\"/></marker></defs>\n";
    s += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n<g fill=\"none\" stroke=\"#333\" stroke-width=\"1.5\">\n";
    for (Agedge_t* e : edges) {
        const splines* sp = ED_spl(e);
        if (!sp || sp->size < 1) continue;
        const bezier& bz = sp->list[0];
        std::string d;
        for (int i = 0; i < bz.size; ++i) {
            std::snprintf(b, sizeof b, "%s%.1f,%.1f ", i == 0 ? "M" : i == 1 ? "C" : "", X(bz.list[i].x), Y(bz.list[i].y));
            d += b;
        }
        if (bz.eflag) {
            std::snprintf(b, sizeof b, "L%.1f,%.1f", X(bz.ep.x), Y(bz.ep.y));
            d += b;
        }
        s += "<path d=\"" + d + "\" marker-end=\"url(#arrow)\"/>\n";
    }
    s += "</g>\n";
    for (size_t i = 0; i < tree.nodes.size(); ++i) {
        const auto& n = tree.nodes[i];
        const pointf c = ND_coord(nodes[i]);
        const double x0 = X(c.x) - W / 2, y0 = Y(c.y) - H / 2;
        std::snprintf(b, sizeof b, "<g transform=\"translate(%.1f,%.1f)\"><rect x=\"-4\" y=\"-4\" width=\"%.0f\" height=\"%.0f\" rx=\"6\" fill=\"%s\" stroke=\"%s\"/>",
                      x0, y0, W + 8, H + 8, n.is_leaf() ? "#f4f7fb" : "white", n.is_leaf() ? "#8aa" : "#333");
        s += b;
        DrawOptions d;
        d.size = S;
        d.cycle = n.cycle;
        s += svg_drawing_elements(n.t, d);
        const std::string line = n.is_leaf() ? n.leaf
                                             : "= " + tree.nodes[n.left].signature + " +" + std::to_string(n.k) + " " + tree.nodes[n.right].signature;
        std::snprintf(b, sizeof b, "<text x=\"%.1f\" y=\"%.1f\" font-family=\"sans-serif\" font-size=\"13\" text-anchor=\"middle\">", W / 2, H - 6);
        s += b;
        s += xml_escape(line) + "</text></g>";
        s += "\n";
    }
    s += "</svg>\n";
    return s;
}

}  // namespace hexnode
