#include "gmsh_mesh.h"

#include <algorithm>
#include <cmath>
#include <ostream>
#include <stdexcept>
#include <unordered_map>

#include "error.h"
#include "mesh_tokens.h"

namespace hexnode {

namespace {

using mesh_text::Tokens;

constexpr long kHexahedron = 5;  // Gmsh's element type of the 8-node hexahedron
constexpr long kMaxCount = 100000000;

/// The number of nodes of Gmsh's element types that a hex mesh file may
/// carry besides its hexahedra, or 0 for a type not listed.
int nodes_of_type(long type) {
    switch (type) {
        case 15: return 1;   // point
        case 1: return 2;    // line
        case 2: return 3;    // triangle
        case 3: return 4;    // quadrangle
        case 4: return 4;    // tetrahedron
        case 6: return 6;    // prism
        case 7: return 5;    // pyramid
        case 5: return 8;    // hexahedron
        case 12: return 27;  // second-order hexahedron
        case 17: return 20;  // serendipity hexahedron
        case 11: return 10;  // second-order tetrahedron
        default: return 0;
    }
}

/// Skips a section to its "$End<name>" line.
void skip_section(Tokens& tk, const std::string& name) {
    const std::string end = "$End" + name.substr(1);
    for (std::string t; tk.next(t);)
        if (t == end) return;
    tk.fail("section " + name + " has no " + end);
}

void expect_end(Tokens& tk, const std::string& end) {
    const std::string t = tk.need(end);
    if (t != end) tk.fail("expected " + end + ", got \"" + t + "\"");
}

void read_format(Tokens& tk) {
    const std::string version = tk.need("the MSH version");
    if (version != "4.1") {
        if (version.rfind("2", 0) == 0 || version == "4" || version == "4.0")
            tk.fail("MSH version " + version + ": only 4.1 is read (Gmsh writes it by default; gmsh -save -format msh41)");
        tk.fail("unknown MSH version \"" + version + "\" (expected 4.1)");
    }
    const long type = tk.integer("the file type");
    if (type != 0) tk.fail("a binary MSH file (file type " + std::to_string(type) + "): only ASCII (0) is read");
    const long size = tk.integer("the data size");
    if (size != 8) tk.fail("data size " + std::to_string(size) + " (expected 8)");
    expect_end(tk, "$EndMeshFormat");
}

/// $Nodes: fills m.points in section order and tag -> index.
void read_nodes(Tokens& tk, HexMesh& m, std::unordered_map<long, int>& index) {
    const long blocks = tk.count("the number of node blocks", 8);
    const long nodes = tk.count("the number of nodes", 8);  // "t\nx y z\n"
    if (nodes > kMaxCount) tk.fail("absurd node count " + std::to_string(nodes));
    tk.integer("the smallest node tag");
    tk.integer("the largest node tag");
    m.points.reserve(static_cast<size_t>(nodes));
    std::vector<long> tags;
    for (long b = 0; b < blocks; ++b) {
        const long dim = tk.integer("the entity dimension of node block " + std::to_string(b + 1));
        if (dim < 0 || dim > 3) tk.fail("node block " + std::to_string(b + 1) + ": entity dimension " + std::to_string(dim) + " outside 0..3");
        tk.integer("the entity tag of node block " + std::to_string(b + 1));
        const long parametric = tk.integer("the parametric flag of node block " + std::to_string(b + 1));
        if (parametric != 0 && parametric != 1) tk.fail("node block " + std::to_string(b + 1) + ": parametric flag " + std::to_string(parametric));
        const long k = tk.count("the node count of block " + std::to_string(b + 1), 8);
        if (static_cast<long>(m.points.size()) + k > nodes)
            tk.fail("node block " + std::to_string(b + 1) + " takes the nodes past the " + std::to_string(nodes) + " the section announced");
        tags.clear();
        for (long i = 0; i < k; ++i) {
            const long tag = tk.integer("a node tag");
            if (tag < 1) tk.fail("node tag " + std::to_string(tag) + " (tags are positive)");
            if (!index.emplace(tag, static_cast<int>(m.points.size() + tags.size())).second) tk.fail("node tag " + std::to_string(tag) + " repeated");
            tags.push_back(tag);
        }
        for (long i = 0; i < k; ++i) {
            std::array<double, 3> p{};
            for (int c = 0; c < 3; ++c) p[c] = tk.real("a coordinate of node " + std::to_string(tags[i]));
            if (parametric)
                for (long c = 0; c < dim; ++c) tk.real("a parametric coordinate of node " + std::to_string(tags[i]));
            m.points.push_back(p);
        }
    }
    if (static_cast<long>(m.points.size()) != nodes)
        tk.fail("the node blocks hold " + std::to_string(m.points.size()) + " nodes, the section announced " + std::to_string(nodes));
    expect_end(tk, "$EndNodes");
}

/// $Elements: the hexahedra; the other types dropped or counted.
void read_elements(Tokens& tk, HexMesh& m, const std::unordered_map<long, int>& index, bool strict, const std::string& path) {
    const long blocks = tk.count("the number of element blocks", 8);
    const long elements = tk.count("the number of elements", 4);  // "t n\n"
    if (elements > kMaxCount) tk.fail("absurd element count " + std::to_string(elements));
    tk.integer("the smallest element tag");
    tk.integer("the largest element tag");
    long seen = 0, ignored = 0;
    for (long b = 0; b < blocks; ++b) {
        const std::string block = "element block " + std::to_string(b + 1);
        const long dim = tk.integer("the entity dimension of " + block);
        if (dim < 0 || dim > 3) tk.fail(block + ": entity dimension " + std::to_string(dim) + " outside 0..3");
        tk.integer("the entity tag of " + block);
        const long type = tk.integer("the element type of " + block);
        const int width = nodes_of_type(type);
        if (width == 0) tk.fail(block + ": element type " + std::to_string(type) + " is not one a hex mesh file holds");
        const long k = tk.count("the element count of " + block, 2L * (width + 1));
        seen += k;
        if (seen > elements) tk.fail(block + " takes the elements past the " + std::to_string(elements) + " the section announced");
        const bool volume = type != 15 && type != 1 && type != 2 && type != 3;
        if (volume && type != kHexahedron && k > 0) {
            if (strict) tk.fail(block + ": " + std::to_string(k) + " elements of type " + std::to_string(type) + ", not hexahedra, and strict reading is on");
            ignored += k;
        }
        for (long i = 0; i < k; ++i) {
            const long tag = tk.integer("an element tag");
            std::array<int, 8> h{};
            for (int c = 0; c < width; ++c) {
                const long node = tk.integer("a node of element " + std::to_string(tag));
                const auto it = index.find(node);
                if (it == index.end()) tk.fail("element " + std::to_string(tag) + " names node " + std::to_string(node) + ", which $Nodes does not list");
                if (type == kHexahedron) h[c] = it->second;
            }
            if (type != kHexahedron) continue;
            mesh_text::check_corners(tk, h, static_cast<long>(m.points.size()), tag);
            m.hexes.push_back(h);
        }
    }
    if (seen != elements)
        tk.fail("the element blocks hold " + std::to_string(seen) + " elements, the section announced " + std::to_string(elements));
    expect_end(tk, "$EndElements");
    if (ignored > 0) {
        m.ignored_cells += ignored;
        m.warnings.push_back(path + ": ignored " + std::to_string(ignored) + " volume elements that are not hexahedra");
    }
}

}  // namespace

HexMesh read_gmsh(const std::string& path, bool strict) {
    Tokens tk(path);
    HexMesh m;
    m.first_index = 1;
    std::unordered_map<long, int> index;  // node tag -> vertex
    bool format = false, nodes = false, elements = false;
    for (std::string t; tk.next(t);) {
        if (!format && t != "$MeshFormat") tk.fail("not a Gmsh MSH file (it does not start with $MeshFormat)");
        if (t == "$MeshFormat") {
            if (format) tk.fail("a second $MeshFormat section");
            read_format(tk);
            format = true;
        } else if (t == "$Nodes") {
            if (nodes) tk.fail("a second $Nodes section");
            read_nodes(tk, m, index);
            nodes = true;
        } else if (t == "$Elements") {
            if (!nodes) tk.fail("$Elements before $Nodes");
            if (elements) tk.fail("a second $Elements section");
            read_elements(tk, m, index, strict, path);
            elements = true;
        } else if (t.size() > 1 && t[0] == '$' && t.rfind("$End", 0) != 0) {
            skip_section(tk, t);
        } else {
            tk.fail("unexpected \"" + t + "\" between sections");
        }
    }
    if (!format) throw InputError(path + ": empty file, not a Gmsh MSH file");
    if (m.hexes.empty()) tk.fail("no hexahedra (element type 5)");
    bool in_order = true;
    for (const auto& [tag, v] : index) in_order = in_order && tag == v + 1;
    if (!in_order) m.warnings.push_back(path + ": node tags are not 1..N in file order; vertices are numbered 1..N in file order");
    return m;
}

void write_gmsh(const HexMesh& m, std::ostream& out, const std::string& /*title*/) {
    std::array<double, 3> lo{0, 0, 0}, hi{0, 0, 0};
    for (size_t v = 0; v < m.points.size(); ++v)
        for (int c = 0; c < 3; ++c) {
            const double x = m.points[v][c];
            if (!std::isfinite(x)) throw std::logic_error("refusing to write vertex " + std::to_string(v + m.first_index) + ": a coordinate is not finite");
            lo[c] = v == 0 ? x : std::min(lo[c], x), hi[c] = v == 0 ? x : std::max(hi[c], x);
        }
    const size_t n = m.points.size(), h = m.hexes.size();
    out.precision(17);
    out << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
    // One volume (tag 1, its bounding box, no physical tags, no bounding surfaces).
    out << "$Entities\n0 0 0 1\n1 " << lo[0] << " " << lo[1] << " " << lo[2] << " " << hi[0] << " " << hi[1] << " " << hi[2] << " 0 0\n$EndEntities\n";
    out << "$Nodes\n1 " << n << " 1 " << n << "\n3 1 0 " << n << "\n";
    for (size_t v = 0; v < n; ++v) out << v + 1 << "\n";
    for (const auto& p : m.points) out << p[0] << " " << p[1] << " " << p[2] << "\n";
    out << "$EndNodes\n$Elements\n1 " << h << " 1 " << h << "\n3 1 " << kHexahedron << " " << h << "\n";
    for (size_t i = 0; i < h; ++i) {
        out << i + 1;
        for (int c : m.hexes[i]) out << " " << c + 1;
        out << "\n";
    }
    out << "$EndElements\n";
}

}  // namespace hexnode
