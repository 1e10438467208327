// singular_graph.h - the singular structure of a hex mesh.
//
// An interior edge whose valence (number of hexes) is not 4 is singular; an
// interior vertex with more than two singular edges is a node; a singular
// curve is a maximal chain of singular edges through vertices with exactly
// two singular edges, closed, or ending at nodes or on the boundary.
#pragma once

#include <vector>

#include "hex_mesh.h"
#include <iosfwd>
#include <string>

#include "triangulation.h"

namespace hexnode {

struct SingularGraph {
    struct Edge {
        int a, b;
        int valence;
        bool boundary;
        bool singular() const { return !boundary && valence != 4; }
    };
    std::vector<Edge> edges;
    std::vector<char> boundary_vertex;
    std::vector<int> singular_degree;     ///< singular edges at each vertex
    std::vector<int> nodes;               ///< interior vertices with > 2 singular edges
    std::vector<std::vector<int>> vertex_hexes;
    struct Curve {
        std::vector<int> vertices;  ///< along the curve (first == last when closed)
        int valence = 0;            ///< of its edges (0 when they differ)
        bool closed = false;
    };
    std::vector<Curve> curves;
};

/// Edges, valences, boundary, nodes and curves. Cost O(hexes log hexes).
SingularGraph singular_graph(const HexMesh& m);

/// T(v): one triangle per hex at v, one vertex per edge at v (numbered
/// in increasing order of the mesh vertex at its other end; `ends` receives
/// those mesh vertices). The triangles are oriented from their adjacency
/// alone, so hexes with mirrored corner order (inverted_hexes reports them)
/// do not change T(v). Throws InputError naming v (in the file's numbering,
/// HexMesh::first_index) when the hexes around v
/// do not close into a sphere (a boundary or non-manifold vertex).
Triangulation vertex_link(const HexMesh& m, const SingularGraph& g, int v, std::vector<int>* ends = nullptr);
/// The same from `hexes`, every hex of m at v (each once, in any order):
/// for a caller that knows them without a SingularGraph of the whole mesh.
/// Cost O(k log k) for k hexes.
Triangulation vertex_link(const HexMesh& m, const std::vector<int>& hexes, int v, std::vector<int>* ends = nullptr);

/// The singular graph as legacy VTK POLYDATA for ParaView: all of m's points,
/// one VERTEX cell per node (cell data valence 0) and one LINE per singular
/// edge (cell data its valence). Never throws; cost O(size).
void write_singular_graph_vtk(const HexMesh& m, const SingularGraph& g, std::ostream& out, const std::string& title);

}  // namespace hexnode
