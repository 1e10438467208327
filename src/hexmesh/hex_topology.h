// hex_topology.h - the faces and edges of a hex mesh, as flat index arrays.
//
// Every quad face and every edge of the mesh gets an id; a face knows its
// one or two hexes, an edge its faces and its valence (the number of hexes
// around it). Face corners are stored in the outward order of the face's
// first hex: the right-hand normal of the corner order points out of
// hexes[0], into hexes[1] (hex_mesh.h's face table kHexFace).
#pragma once

#include <array>
#include <utility>
#include <vector>

#include "hex_mesh.h"

namespace hexnode {

struct HexTopology {
    struct Face {
        std::array<int, 4> v;      ///< mesh vertices, outward for hexes[0]
        std::array<int, 2> hexes;  ///< hexes[1] = -1 on the boundary
        std::array<int, 4> e{};    ///< e[i]: the edge from v[i] to v[(i + 1) % 4]
        bool boundary() const { return hexes[1] < 0; }
    };
    struct Edge {
        int a, b;                 ///< a < b
        int valence = 0;          ///< hexes around the edge
        bool boundary = false;    ///< on a boundary face
        std::vector<int> faces;   ///< every face containing the edge
    };
    std::vector<Face> faces;
    std::vector<Edge> edges;
    std::vector<std::array<int, 6>> hex_faces;    ///< face ids of each hex, by local face
    std::vector<std::vector<int>> vertex_hexes;   ///< hexes at each vertex
    std::vector<std::vector<int>> vertex_edges;   ///< edges at each vertex
    std::vector<std::vector<int>> vertex_faces;   ///< faces at each vertex, in increasing order
    std::vector<char> boundary_vertex;

    /// The edge joining a and b, or -1. Cost O(degree of a).
    int edge_between(int a, int b) const;
    /// The face containing vertex v and its two neighbours a and b (mesh
    /// edges v-a and v-b on it), or -1. Cost O(faces at edge v-a).
    int face_at(int v, int a, int b) const;
    /// Interior, not singular: valence 4 and not on the boundary.
    bool regular(int e) const { return !edges[e].boundary && edges[e].valence == 4; }
    /// The hex across face f from hex h (one of f's hexes): -1 when f is on
    /// the boundary. Cost O(1).
    int other_hex(int f, int h) const;
    /// Walking around edge e: of hex h's two faces at e, the one that is not
    /// `came` (a face of h at e), or -1 when h is not at e. Stepping to
    /// other_hex(next, h) and repeating visits e's hexes in order. Cost
    /// O(faces at e).
    int next_face_around(int e, int h, int came) const;
    /// The walk around edge e from face f (at e) into hex h (one of f's
    /// hexes): (hex, the face it is left by) for each hex in turn, ending
    /// with the step whose face is f again (e closed), a boundary face, or
    /// -1 (h or a later hex is not at e: not a mesh). Cost O(faces at e^2).
    std::vector<std::pair<int, int>> walk_around(int e, int f, int h) const;
    /// For a face f at a regular edge e: the face at e that shares no hex
    /// with f (the sheet's straight continuation), or -1. Cost O(faces at e).
    int opposite_face(int f, int e) const;
};

/// Build the topology. Throws InputError naming the face shared by more than
/// two hexes. Cost O(hexes x the faces and edges at a vertex): each face
/// and edge is found among those at its smallest vertex.
HexTopology hex_topology(const HexMesh& m);

}  // namespace hexnode
