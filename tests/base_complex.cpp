// The base complex: blocks cut by the separatrices of the singular structure.
#include <catch2/catch.hpp>

#include "base_complex.h"
#include "fixtures.h"
#include "hex_topology.h"
#include "sheet.h"

using namespace hexnode;

TEST_CASE("base_complex: a grid is one block, a pillowed hex cuts a 3 x 3 x 3 grid into every hex", "[base_complex]") {
    const HexMesh g = fixtures::grid(3, 3, 3);
    const HexTopology t = hex_topology(g);
    const BaseComplex b = base_complex(g, t);
    CHECK(b.blocks == 1);
    CHECK(b.separatrix_faces == 0);
    // The pillow: valence-3 edges around the inner hex and its corners'
    // links, valence-5 edges on the outer cube: the planes x, y, z = 1, 2
    // become separatrices, and each pillow hex is a block of its own.
    const std::vector<int> pillow(t.hex_faces[13].begin(), t.hex_faces[13].end());
    const Inflated p = inflate_sheet(g, t, pillow);
    REQUIRE(p.ok);
    REQUIRE(p.mesh.hexes.size() == 33);
    const BaseComplex q = base_complex(p.mesh, hex_topology(p.mesh));
    CHECK(q.blocks == 33);
    CHECK(base_complex(HexMesh{}, hex_topology(HexMesh{})).blocks == 0);
    // A sheet through a grid (a plane inflated) keeps one block.
    std::vector<int> plane;
    for (size_t f = 0; f < t.faces.size(); ++f) {
        bool on = !t.faces[f].boundary();
        for (int v : t.faces[f].v) on = on && g.points[v][0] == 1;
        if (on) plane.push_back(static_cast<int>(f));
    }
    const Inflated s = inflate_sheet(g, t, plane);
    REQUIRE(s.ok);
    CHECK(base_complex(s.mesh, hex_topology(s.mesh)).blocks == 1);
}
