#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <set>

#include "error.h"
#include "fixtures.h"
#include "hex_mesh.h"
#include "hex_refinement.h"
#include "local_mesh.h"
#include "mesh_quality.h"
#include "signature.h"
#include "singular_graph.h"

using namespace hexnode;

namespace {
std::map<int, int> curves_per_valence(const SingularGraph& g) {
    std::map<int, int> c;
    for (auto& x : g.curves) ++c[x.valence];
    return c;
}
}  // namespace

TEST_CASE("hex_refinement: a cube into eight, a grid into its double", "[hex_refinement]") {
    const HexMesh cube = fixtures::grid(1, 1, 1);
    const HexMesh r = refine_hex_mesh(cube);
    CHECK(r.hexes.size() == 8);
    CHECK(r.points.size() == 27);
    CHECK(min_scaled_jacobian(r) == Approx(1.0));
    CHECK(inverted_hexes(r).empty());
    check_faces(r);
    // Old points keep their indices; every coordinate is on the half-grid.
    for (size_t v = 0; v < cube.points.size(); ++v) CHECK(r.points[v] == cube.points[v]);
    std::set<double> xs;
    for (auto& p : r.points) xs.insert(p[0]);
    CHECK(xs == std::set<double>{0.0, 0.5, 1.0});
    // Two cubes share a face: its centre and edge midpoints once.
    const HexMesh two = refine_hex_mesh(fixtures::grid(2, 1, 1));
    CHECK(two.hexes.size() == 16);
    CHECK(two.points.size() == 5 * 3 * 3);
    // Two levels of a 2 x 2 x 2 grid: the 8 x 8 x 8 grid.
    const HexMesh g = refine_hex_mesh(fixtures::grid(2, 2, 2), 2);
    CHECK(g.hexes.size() == 512);
    CHECK(g.points.size() == 9 * 9 * 9);
    CHECK(min_scaled_jacobian(g) == Approx(1.0));
    CHECK(refine_hex_mesh(cube, 0).hexes == cube.hexes);
    CHECK_THROWS_WITH(refine_hex_mesh(cube, 5), Catch::Contains("levels must be 0..4, not 5"));
    CHECK_THROWS_AS(refine_hex_mesh(cube, -1), InputError);
}

TEST_CASE("hex_refinement: the size of a refinement is known before it is made", "[hex_refinement]") {
    // Exact counts from the edges and faces, checked against the refinement
    // itself on a grid and on a mesh with singular edges and a boundary.
    const HexMesh node = fixtures::pad(local_mesh(fixtures::from(fixtures::triaugmented_prism())));
    for (const HexMesh& m : {fixtures::grid(1, 1, 1), fixtures::grid(3, 2, 1), node})
        for (int levels = 0; levels <= 2; ++levels) {
            const RefinementSize size = refinement_size(m, levels);
            const HexMesh r = refine_hex_mesh(m, levels);
            CHECK(size.hexes == (long long)r.hexes.size());
            CHECK(size.points == (long long)r.points.size());
            CHECK(size.memory_bytes == Approx(double(r.hexes.size()) * kRefinementBytesPerHex));
        }
    // A unit cube 4 times: 17^3 points.
    CHECK(refinement_size(fixtures::grid(1, 1, 1), 4).points == 17 * 17 * 17);
    CHECK_THROWS_WITH(refinement_size(fixtures::grid(1, 1, 1), 5), Catch::Contains("levels must be 0..4, not 5"));
}

TEST_CASE("hex_refinement: the singular structure stays", "[hex_refinement]") {
    // The local mesh of (0,3,6), padded once so that the node is interior
    // (the padding's own corners become nodes too: 15 in all). Refined, the
    // mesh has 8 times the hexes and the same nodes (old vertices keep their
    // indices; no new vertex is singular), each of the same type, and the
    // same curves.
    const HexMesh m = fixtures::pad(local_mesh(fixtures::from(fixtures::triaugmented_prism())));
    const HexMesh r = refine_hex_mesh(m);
    CHECK(r.hexes.size() == 8 * m.hexes.size());
    CHECK(inverted_hexes(r).empty());
    check_faces(r);
    const auto before = singular_graph(m), after = singular_graph(r);
    CHECK(before.nodes.size() == 15);
    REQUIRE(after.nodes == before.nodes);
    for (int v : before.nodes) {
        INFO("node " << v);
        CHECK(signature_of(vertex_link(r, after, v)).str() == signature_of(vertex_link(m, before, v)).str());
    }
    CHECK(signature_of(vertex_link(r, after, 0)).str() == "(0,3,6)");  // the centre of the local mesh
    CHECK(curves_per_valence(after) == curves_per_valence(before));
    CHECK(after.curves.size() == before.curves.size());
}
