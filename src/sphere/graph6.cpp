#include "graph6.h"

#include <algorithm>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/boyer_myrvold_planar_test.hpp>
#include <boost/graph/graph_traits.hpp>

#include "error.h"

namespace hexnode {

std::string graph6_of_adjacency(const std::vector<std::vector<int>>& adj) {
    const long n = static_cast<long>(adj.size());
    std::string s;
    if (n < 63) {
        s += static_cast<char>(63 + n);
    } else if (n < 258048) {
        s += static_cast<char>(126);
        for (int sh = 12; sh >= 0; sh -= 6) s += static_cast<char>(63 + ((n >> sh) & 63));
    } else {
        throw InputError("graph6: n = " + std::to_string(n) + " is too large");
    }
    std::vector<char> row(static_cast<size_t>(n) * n, 0);
    for (long v = 0; v < n; ++v)
        for (int w : adj[v]) row[v * n + w] = 1;
    int acc = 0, bits = 0;
    for (long j = 1; j < n; ++j)
        for (long i = 0; i < j; ++i) {
            acc = (acc << 1) | row[i * n + j];
            if (++bits == 6) {
                s += static_cast<char>(63 + acc);
                acc = bits = 0;
            }
        }
    if (bits) s += static_cast<char>(63 + (acc << (6 - bits)));
    return s;
}

std::string to_graph6(const Triangulation& t) { return graph6_of_adjacency(t.rotation()); }

std::vector<std::vector<int>> adjacency_from_graph6(const std::string& input) {
    std::string s = input;
    if (s.rfind(">>graph6<<", 0) == 0) s = s.substr(10);
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
    auto fail = [&](size_t col, const std::string& what) {
        throw InputError("graph6 \"" + s.substr(0, 40) + (s.size() > 40 ? "..." : "") + "\": " + what +
                         " at column " + std::to_string(col + 1));
    };
    for (size_t i = 0; i < s.size(); ++i)
        if (s[i] < 63 || s[i] > 126) fail(i, "character code " + std::to_string(static_cast<int>(static_cast<unsigned char>(s[i]))) + " outside 63..126");
    if (s.empty()) fail(0, "empty string");
    long n = 0;  // set below, or fail() throws
    size_t pos = 0;
    if (s[0] != 126) {
        n = s[0] - 63;
        pos = 1;
    } else if (s.size() >= 2 && s[1] != 126) {
        if (s.size() < 4) fail(s.size(), "truncated vertex count");
        n = ((s[1] - 63L) << 12) | ((s[2] - 63L) << 6) | (s[3] - 63L);
        pos = 4;
    } else {
        fail(0, "graphs with more than 258047 vertices are not supported");
    }
    const size_t bits = static_cast<size_t>(n) * (n - 1) / 2;
    const size_t need = pos + (bits + 5) / 6;
    if (s.size() != need)
        fail(std::min(s.size(), need), "length " + std::to_string(s.size()) + ", expected " + std::to_string(need) +
                                           " for n = " + std::to_string(n));
    std::vector<std::vector<int>> adj(n);
    size_t k = 0;
    for (long j = 1; j < n; ++j)
        for (long i = 0; i < j; ++i, ++k) {
            int c = s[pos + k / 6] - 63;
            if ((c >> (5 - k % 6)) & 1) {
                adj[i].push_back(static_cast<int>(j));
                adj[j].push_back(static_cast<int>(i));
            }
        }
    for (auto& l : adj) std::sort(l.begin(), l.end());
    return adj;
}

Triangulation from_graph6(const std::string& s) {
    auto adj = adjacency_from_graph6(s);
    const int n = static_cast<int>(adj.size());
    long e = 0;
    for (auto& l : adj) e += static_cast<long>(l.size());
    e /= 2;
    const std::string where = "graph6 \"" + s.substr(0, 40) + "\": ";
    if (n < 4) throw InputError(where + "a sphere triangulation needs at least 4 vertices, this graph has " + std::to_string(n));
    for (int v = 0; v < n; ++v)
        if (adj[v].size() < 3)
            throw InputError(where + "vertex " + std::to_string(v) + " has degree " + std::to_string(adj[v].size()) +
                             ": degree <= 2 is not a hex node");
    if (e != 3L * n - 6)
        throw InputError(where + "the graph has " + std::to_string(e) + " edges; a sphere triangulation with n = " +
                         std::to_string(n) + " has 3n - 6 = " + std::to_string(3 * n - 6));

    using G = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS,
                                    boost::property<boost::vertex_index_t, int>,
                                    boost::property<boost::edge_index_t, int>>;
    G g(n);
    for (int v = 0; v < n; ++v)
        for (int w : adj[v])
            if (v < w) boost::add_edge(v, w, g);
    auto eidx = boost::get(boost::edge_index, g);
    int count = 0;
    boost::graph_traits<G>::edge_iterator ei, ee;
    for (boost::tie(ei, ee) = boost::edges(g); ei != ee; ++ei) boost::put(eidx, *ei, count++);
    using Edge = boost::graph_traits<G>::edge_descriptor;
    std::vector<std::vector<Edge>> emb(n);
    bool planar = boost::boyer_myrvold_planarity_test(
        boost::boyer_myrvold_params::graph = g,
        boost::boyer_myrvold_params::embedding =
            boost::make_iterator_property_map(emb.begin(), boost::get(boost::vertex_index, g)));
    if (!planar) throw InputError(where + "the graph is not planar");
    // Boost lists the edges around each vertex in one rotational sense for
    // all vertices; we store it as counter-clockwise (graph6 carries no
    // orientation, so either sense is a valid embedding of the same map).
    std::vector<std::vector<int>> ccw(n);
    for (int v = 0; v < n; ++v)
        for (const Edge& ed : emb[v]) {
            int a = static_cast<int>(boost::source(ed, g)), b = static_cast<int>(boost::target(ed, g));
            ccw[v].push_back(a == v ? b : a);
        }
    try {
        Triangulation t = Triangulation::from_rotation(ccw);
        t.validate();
        return t;
    } catch (const InputError& ex) {
        throw InputError(where + ex.what());
    } catch (const ValidationError& ex) {
        throw InputError(where + ex.what());
    }
}

}  // namespace hexnode
