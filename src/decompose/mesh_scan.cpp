#include "mesh_scan.h"

#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <algorithm>
#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <set>

#include "base_complex.h"
#include "canonical.h"
#include "certificate_db.h"
#include "error.h"
#include "hex_mesh.h"
#include "hex_topology.h"
#include "mesh_format.h"
#include "mesh_quality.h"
#include "recipe_tree.h"
#include "signature.h"
#include "singular_graph.h"

namespace hexnode {

namespace {

struct Recipe1 {
    std::string recipe, source;
    long splits = -1;
};

/// The first split of a type's decomposition and its size: from the
/// database, else found on the fly (recipe_tree).
Recipe1 recipe_of(CertificateDb* db, const Triangulation& t) {
    auto tree = recipe_tree(db, t);
    Recipe1 r;
    r.source = tree.source.rfind("database", 0) == 0 ? "database" : "on the fly";
    if (!tree.found()) {
        r.recipe = "none found";
        return r;
    }
    r.splits = tree.splits();
    r.recipe = tree.lines().front();  // "(0,4,4) = (0,5,2) +4 (0,5,2)", or the leaf's class
    return r;
}

}  // namespace

nlohmann::json scan_mesh(const std::string& path, bool strict, const std::string& db_path, bool drop_cells) {
    HexMesh m = read_hex_mesh(path, strict, drop_cells);
    std::unique_ptr<CertificateDb> db;
    if (!db_path.empty() && database_exists(db_path)) db = std::make_unique<CertificateDb>(db_path, DbAccess::read_only);
    else if (!db_path.empty()) m.warnings.push_back("database " + db_path + " not found: every recipe is certified on the fly");
    return scan_hex_mesh(m, path, db.get());
}

nlohmann::json scan_hex_mesh(const HexMesh& m, const std::string& name, CertificateDb* db) {
    check_faces(m);
    auto g = singular_graph(m);
    nlohmann::json j;
    j["file"] = name;
    j["hexes"] = m.hexes.size();
    j["vertices"] = m.points.size();
    j["ignored_cells"] = m.ignored_cells;
    j["first_vertex_number"] = m.first_index;
    j["warnings"] = m.warnings;
    auto inv = inverted_hexes(m);
    j["inverted_hexes"] = inv.size();
    long sing_edges = 0;
    for (auto& e : g.edges) sing_edges += e.singular();
    j["singular_edges"] = sing_edges;
    j["nodes"] = nlohmann::json::array();
    std::map<std::string, long> per_sig;
    for (int v : g.nodes) {
        nlohmann::json n{{"vertex", v + m.first_index}, {"position", m.points[v]}};
        // Only the link's failure makes a vertex non-manifold: a fault of
        // the database (recipe_of) is the database's, and propagates.
        std::optional<Triangulation> t;
        try {
            t = vertex_link(m, g, v);
        } catch (const InputError& e) {
            n["signature"] = "";
            n["error"] = e.what();
            ++per_sig["non-manifold"];
        }
        if (t) {
            auto r = recipe_of(db, *t);
            n["signature"] = signature_of(*t).str();
            n["key"] = canonical_key(*t);
            n["recipe"] = r.recipe;
            n["splits"] = r.splits;
            n["recipe_source"] = r.source;
            ++per_sig[n["signature"].get<std::string>()];
        }
        j["nodes"].push_back(n);
    }
    j["curves"] = nlohmann::json::array();
    std::map<int, long> per_val;
    std::map<std::string, long> per_ends;
    long closed = 0;
    const std::set<int> node_set(g.nodes.begin(), g.nodes.end());
    // What a curve ends at: a node, the boundary, or nothing (closed). An
    // open curve ending anywhere else would mean an interior vertex with one
    // singular edge, which no manifold mesh has.
    auto kind = [&](const SingularGraph::Curve& c, int v) -> std::string {
        if (c.closed) return "closed";
        if (node_set.count(v)) return "node";
        if (g.boundary_vertex[v]) return "boundary";
        return "interior";
    };
    for (auto& c : g.curves) {
        const std::string k0 = kind(c, c.vertices.front()), k1 = kind(c, c.vertices.back());
        nlohmann::json ends = nlohmann::json::array();
        for (auto [v, k] : {std::pair{c.vertices.front(), k0}, std::pair{c.vertices.back(), k1}})
            ends.push_back({{"vertex", v + m.first_index}, {"kind", k}});
        j["curves"].push_back({{"valence", c.valence}, {"closed", c.closed}, {"edges", c.vertices.size() - 1}, {"ends", ends}});
        ++per_val[c.valence];
        ++per_ends[c.closed ? "closed" : std::min(k0, k1) + "-" + std::max(k0, k1)];
        closed += c.closed;
    }
    j["summary"] = {{"nodes_per_signature", per_sig}, {"closed_curves", closed}, {"curve_ends", per_ends}};
    nlohmann::json pv = nlohmann::json::object();
    for (auto& [k, c] : per_val) pv[std::to_string(k)] = c;
    j["summary"]["curves_per_valence"] = pv;
    j["summary"]["base_complex_blocks"] = base_complex(m, hex_topology(m)).blocks;
    return j;
}

void write_scan_text(const nlohmann::json& report, std::ostream& out) {
    out << report.at("file").get<std::string>() << ": " << report.at("hexes") << " hexes, " << report.at("vertices") << " vertices, " << report.at("singular_edges")
              << " singular edges, " << report.at("nodes").size() << " nodes, " << report.at("curves").size() << " curves ("
              << report.at("summary").at("closed_curves") << " closed)";
    if (report.at("inverted_hexes").get<long>()) out << ", " << report.at("inverted_hexes") << " INVERTED hexes";
    out << "\nnodes per signature:";
    for (auto& [k, v] : report.at("summary").at("nodes_per_signature").items()) out << "  " << k << ": " << v;
    out << "\ncurves per valence:";
    for (auto& [k, v] : report.at("summary").at("curves_per_valence").items()) out << "  " << k << ": " << v;
    out << "\ncurves by their ends:";
    for (auto& [k, v] : report.at("summary").at("curve_ends").items()) out << "  " << k << ": " << v;
    out << "\nbase complex: " << report.at("summary").at("base_complex_blocks") << " blocks (cut by the separatrices of the singular structure)\n";
    const int first = report.at("first_vertex_number").get<int>();
    if (!report.at("nodes").empty())
        out << "vertices numbered as in the file, from " << first << (first == 1 ? " (MEDIT)" : "") << "\n"
            << "  vertex  position                      signature      splits  recipe (source)  key\n";
    for (auto& n : report.at("nodes")) {
        char pos[96];
        std::snprintf(pos, sizeof pos, "(%.3f, %.3f, %.3f)", n.at("position").at(0).get<double>(), n.at("position").at(1).get<double>(),
                      n.at("position").at(2).get<double>());
        out << std::setw(8) << n.at("vertex").get<int>() << "  " << std::left << std::setw(28) << pos << std::right << "  ";
        if (n.contains("error")) {
            out << "non-manifold: " << n.at("error").get<std::string>() << "\n";
            continue;
        }
        out << std::left << std::setw(14) << n.at("signature").get<std::string>() << std::right << std::setw(7)
                  << n.at("splits").get<long>() << "  " << n.at("recipe").get<std::string>() << " (" << n.at("recipe_source").get<std::string>()
                  << ")  " << n.at("key").get<std::string>() << "\n";
    }
}

ScanFields scan_fields(const HexMesh& m, const nlohmann::json& report) {
    ScanFields out;
    for (auto& [sig, count] : report.at("summary").at("nodes_per_signature").items()) out.legend.push_back(sig);
    MeshField type{"node_type", std::vector<double>(m.points.size(), 0.0), true};
    for (const auto& n : report.at("nodes")) {
        const std::string sig = n.at("signature").get<std::string>().empty() ? "invalid" : n.at("signature").get<std::string>();
        auto it = std::find(out.legend.begin(), out.legend.end(), sig);
        if (it == out.legend.end()) it = out.legend.insert(out.legend.end(), sig);
        type.values.at(static_cast<size_t>(n.at("vertex").get<long>() - m.first_index)) = static_cast<double>(it - out.legend.begin() + 1);
    }
    const SingularGraph g = singular_graph(m);
    MeshField valence{"curve_valence", std::vector<double>(m.points.size(), 0.0), true};
    std::vector<int> seen(m.points.size(), 0);  // the valence met at each vertex, -1 for two different ones
    for (const auto& e : g.edges) {
        if (!e.singular()) continue;
        for (int v : {e.a, e.b}) seen[static_cast<size_t>(v)] = seen[static_cast<size_t>(v)] == 0 || seen[static_cast<size_t>(v)] == e.valence ? e.valence : -1;
    }
    for (size_t v = 0; v < seen.size(); ++v)
        if (seen[v] > 0 && type.values[v] == 0) valence.values[v] = seen[v];
    MeshField sj{"scaled_jacobian", {}, false};
    sj.values.reserve(m.hexes.size());
    for (size_t h = 0; h < m.hexes.size(); ++h) sj.values.push_back(hex_scaled_jacobian(m, static_cast<int>(h)));
    out.fields.point = {std::move(type), std::move(valence)};
    out.fields.cell = {std::move(sj)};
    return out;
}

}  // namespace hexnode
