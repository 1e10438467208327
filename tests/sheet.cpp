#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <numeric>

#include "certificate_db.h"
#include "cycles.h"
#include "decomposition.h"
#include "error.h"
#include "fixtures.h"
#include "generator.h"
#include "local_mesh.h"
#include "signature.h"
#include "split.h"
#include "hex_topology.h"
#include "mesh_quality.h"
#include "sheet.h"
#include "singular_graph.h"

using namespace hexnode;

namespace {
/// The grid's vertex (i, j, k) of an n x n x n grid.
int at(int n, int i, int j, int k) { return (k * (n + 1) + j) * (n + 1) + i; }
}  // namespace

TEST_CASE("sheet: one face of a grid grows into its whole layer, and inflates", "[sheet]") {
    const int n = 3;
    const auto m = fixtures::grid(n, n, n);
    const auto t = hex_topology(m);
    // The face of the plane z = 1 in the middle of the grid.
    const int f = t.face_at(at(n, 1, 1, 1), at(n, 2, 1, 1), at(n, 1, 2, 1));
    REQUIRE(f >= 0);
    auto s = grow_sheet(t, {f});
    REQUIRE(s.ok);
    CHECK(s.faces.size() == 9);     // the 3 x 3 layer z = 1
    CHECK(s.closed_at.empty());     // no singular vertex on the way
    for (int x : s.faces)
        for (int v : t.faces[x].v) CHECK(m.points[v][2] == 1.0);
    auto inf = inflate_sheet(m, t, s.faces);
    REQUIRE(inf.ok);
    CHECK(inf.mesh.hexes.size() == 27 + 9);
    CHECK(inf.mesh.points.size() == 64 + 16);
    CHECK(inf.copies.size() == 16);
    CHECK(min_scaled_jacobian(inf.mesh) > 0.5);
    // Still a grid: no singular edge, every interior link an octahedron.
    auto g = singular_graph(inf.mesh);
    for (auto& e : g.edges) CHECK_FALSE(e.singular());
    CHECK(g.nodes.empty());
}

TEST_CASE("sheet: where the pattern search cannot untangle a placement, minimisation can", "[sheet][untangler]") {
    // The grid's vertex (1, 1, 2), next to the sheet z = 1, pushed 1.3 along
    // x, through (2, 1, 2): corners of its hexes are turned fully inside out
    // (scaled Jacobian -1, where the search on it has no slope).
    const int n = 3;
    auto m = fixtures::grid(n, n, n);
    m.points[at(n, 1, 1, 2)][0] += 1.3;
    const auto t = hex_topology(m);
    auto s = grow_sheet(t, {t.face_at(at(n, 0, 0, 1), at(n, 1, 0, 1), at(n, 0, 1, 1))});
    REQUIRE(s.ok);
    CHECK(s.faces.size() == 9);
    auto searched = inflate_sheet(m, t, s.faces);
    CHECK_FALSE(searched.ok);
    CHECK_THAT(searched.failure, Catch::StartsWith("the copies cannot be placed without inverting a hex"));
    auto minimised = inflate_sheet(m, t, s.faces, true);
    REQUIRE(minimised.ok);
    CHECK(minimised.mesh.hexes.size() == 27 + 9);
    CHECK(inverted_hexes(minimised.mesh).empty());
    CHECK(singular_graph(minimised.mesh).nodes.empty());
}


TEST_CASE("sheet: where the sheet's own hexes cannot be untangled, a second ring of vertices can", "[sheet]") {
    // The 4 x 4 x 4 grid's vertex (2, 2, 3), two layers above the sheet
    // z = 1, pushed down 1.2, below the plane z = 2: its hexes of the layer
    // 2 <= z <= 3 are inverted. Ring 1 (the vertices of the hexes at the
    // sheet, z <= 2) cannot lift them over it; ring 2 moves the vertex back.
    const int n = 4;
    auto m = fixtures::grid(n, n, n);
    m.points[at(n, 2, 2, 3)][2] -= 1.2;
    const auto t = hex_topology(m);
    auto s = grow_sheet(t, {t.face_at(at(n, 0, 0, 1), at(n, 1, 0, 1), at(n, 0, 1, 1))});
    REQUIRE(s.ok);
    CHECK(s.faces.size() == 16);
    auto one = inflate_sheet(m, t, s.faces, false, 1);
    CHECK_FALSE(one.ok);
    CHECK_THAT(one.failure, Catch::StartsWith("the copies cannot be placed without inverting a hex"));
    auto two = inflate_sheet(m, t, s.faces, false, 2);
    REQUIRE(two.ok);
    CHECK(two.rings == 2);
    CHECK(two.mesh.hexes.size() == 64 + 16);
    CHECK(two.mesh.points.size() == 125 + 25);
    CHECK(inverted_hexes(two.mesh).empty());
    CHECK(singular_graph(two.mesh).nodes.empty());
    // Boundary vertices beyond ring 1 stay where they were.
    for (int v = 0; v < static_cast<int>(m.points.size()); ++v)
        if (m.points[v][2] >= 3 && t.boundary_vertex[v]) CHECK(two.mesh.points[v] == m.points[v]);
    auto three = inflate_sheet(m, t, s.faces, false, 3);  // the second ring is enough: no third is tried
    REQUIRE(three.ok);
    CHECK(three.rings == 2);
    // A gate that says no: the connectivity, asked about once, nothing placed.
    int asked = 0;
    auto gated = inflate_sheet(m, t, s.faces, false, 2, nullptr, [&](const HexMesh& connected, const std::vector<std::pair<int, int>>& copies) {
        ++asked;
        CHECK(connected.hexes.size() == 64 + 16);
        CHECK(copies.size() == 25);
        return false;
    });
    CHECK(asked == 1);
    CHECK(gated.gated);
    CHECK_FALSE(gated.ok);
    CHECK_FALSE(gated.unplaced);
    CHECK(gated.mesh.hexes == two.mesh.hexes);
    for (auto [v, c] : gated.copies) CHECK(gated.mesh.points[c] == m.points[v]);
    CHECK_THROWS_AS(inflate_sheet(m, t, s.faces, false, 0), InputError);
    CHECK_THROWS_AS(inflate_sheet(m, t, s.faces, false, 17), InputError);
}
TEST_CASE("sheet: two seeds meeting along a line grow into one bent sheet", "[sheet]") {
    const int n = 3;
    const auto m = fixtures::grid(n, n, n);
    const auto t = hex_topology(m);
    const int z = t.face_at(at(n, 1, 1, 1), at(n, 2, 1, 1), at(n, 1, 2, 1));  // plane z = 1, x >= 1
    const int x = t.face_at(at(n, 1, 1, 1), at(n, 1, 2, 1), at(n, 1, 1, 2));  // plane x = 1, z >= 1
    auto s = grow_sheet(t, {z, x});
    REQUIRE(s.ok);
    CHECK(s.faces.size() == 12);  // z = 1 for x >= 1 (6 faces) and x = 1 for z >= 1 (6)
    for (int f : s.faces)
        for (int v : t.faces[f].v) {
            const auto& p = m.points[v];
            CHECK(((p[2] == 1.0 && p[0] >= 1.0) || (p[0] == 1.0 && p[2] >= 1.0)));
        }
    auto inf = inflate_sheet(m, t, s.faces);
    REQUIRE(inf.ok);
    CHECK(inf.mesh.hexes.size() == 27 + 12);
    // Along the bend the new layer turns: valence-3 and valence-5 edges.
    std::map<int, int> valences;
    for (auto& e : singular_graph(inf.mesh).edges)
        if (e.singular()) ++valences[e.valence];
    CHECK(valences == std::map<int, int>{{3, 3}, {5, 3}});
}

namespace {
/// As valid as any input: faces, a sphere at every interior vertex, no
/// inverted hex.
void check_valid(const HexMesh& m) {
    CHECK_NOTHROW(check_faces(m));
    const auto g = singular_graph(m);
    int not_spheres = 0;
    for (int v = 0; v < static_cast<int>(m.points.size()); ++v) {
        if (g.boundary_vertex[v] || g.vertex_hexes[v].empty()) continue;
        try {
            vertex_link(m, g, v);
        } catch (const InputError&) {
            ++not_spheres;
        }
    }
    CHECK(not_spheres == 0);
    CHECK(min_scaled_jacobian(m) > 0);
}

/// A crossing sheet's inflation of the 3 x 3 x 3 grid must be a finer grid:
/// the hex and vertex counts, no singular edge, nothing inverted.
void check_finer_grid(const Inflated& inf, size_t hexes, size_t points) {
    REQUIRE(inf.ok);
    CHECK(inf.mesh.hexes.size() == hexes);
    CHECK(inf.mesh.points.size() == points);
    CHECK_NOTHROW(check_faces(inf.mesh));
    const auto g = singular_graph(inf.mesh);
    for (auto& e : g.edges) CHECK_FALSE(e.singular());
    CHECK(g.nodes.empty());
    for (int v = 0; v < static_cast<int>(inf.mesh.points.size()); ++v)
        if (!g.boundary_vertex[v]) CHECK(classify(vertex_link(inf.mesh, g, v)).kind == TypeClass::regular);
    CHECK(min_scaled_jacobian(inf.mesh) > 0.3);
}
}  // namespace

TEST_CASE("sheet: two layers of a grid cross along a line and inflate to a finer grid", "[sheet]") {
    const int n = 3;
    const auto m = fixtures::grid(n, n, n);
    const auto t = hex_topology(m);
    // Faces of the planes z = 1 and x = 1, apart from each other.
    const int z = t.face_at(at(n, 1, 1, 1), at(n, 2, 1, 1), at(n, 1, 2, 1));
    const int x = t.face_at(at(n, 1, 1, 2), at(n, 1, 2, 2), at(n, 1, 1, 3));
    REQUIRE(z >= 0);
    REQUIRE(x >= 0);
    const auto straight = grow_sheet(t, {z, x}, {}, SheetGrowth::straight);
    CHECK_FALSE(straight.ok);
    CHECK(straight.failure.find("has three sheet faces") != std::string::npos);
    const auto s = grow_sheet(t, {z, x}, {}, SheetGrowth::cross);
    REQUIRE(s.ok);
    CHECK(s.faces.size() == 18);  // both planes, whole
    REQUIRE(s.crossed_at.size() == 3);  // the line x = z = 1
    for (int e : s.crossed_at)
        for (int v : {t.edges[e].a, t.edges[e].b}) CHECK((m.points[v][0] == 1.0 && m.points[v][2] == 1.0));
    const auto inf = inflate_sheet(m, t, s.faces);
    // The 4 x 3 x 4 grid: 27 hexes, 18 on the sheet's faces, 3 along the crossing.
    check_finer_grid(inf, 48, 100);
    CHECK(inf.crossing_hexes == 3);
    CHECK(inf.triple_hexes == 0);
    // Every vertex on the crossing line has three copies, the others on the sheet one.
    std::map<int, int> copies;
    for (auto [v, c] : inf.copies) ++copies[v];
    CHECK(copies.size() == 28);
    CHECK(std::count_if(copies.begin(), copies.end(), [](auto& p) { return p.second == 3; }) == 4);
}

TEST_CASE("sheet: three layers of a grid cross at a triple point and inflate to a finer grid", "[sheet]") {
    const int n = 3;
    const auto m = fixtures::grid(n, n, n);
    const auto t = hex_topology(m);
    // Faces of the planes x = 1, y = 1 and z = 1, no two of them touching.
    const int x = t.face_at(at(n, 1, 2, 2), at(n, 1, 3, 2), at(n, 1, 2, 3));
    const int y = t.face_at(at(n, 2, 1, 0), at(n, 3, 1, 0), at(n, 2, 1, 1));
    const int z = t.face_at(at(n, 0, 2, 1), at(n, 1, 2, 1), at(n, 0, 3, 1));
    REQUIRE(std::min({x, y, z}) >= 0);
    const auto s = grow_sheet(t, {x, y, z}, {}, SheetGrowth::cross);
    REQUIRE(s.ok);
    CHECK(s.faces.size() == 27);
    CHECK(s.crossed_at.size() == 9);  // three lines of three edges
    const auto inf = inflate_sheet(m, t, s.faces);
    // The 4 x 4 x 4 grid: 27 + 27 + 9 hexes, and one at (1, 1, 1).
    check_finer_grid(inf, 64, 125);
    CHECK(inf.crossing_hexes == 9);
    CHECK(inf.triple_hexes == 1);
    CHECK(std::count_if(inf.copies.begin(), inf.copies.end(), [&](auto& p) { return p.first == at(n, 1, 1, 1); }) == 7);
}

TEST_CASE("sheet: three faces at one edge are not a manifold sheet", "[sheet][errors]") {
    const int n = 3;
    const auto m = fixtures::grid(n, n, n);
    const auto t = hex_topology(m);
    const int z1 = t.face_at(at(n, 1, 1, 1), at(n, 2, 1, 1), at(n, 1, 2, 1));
    const int z0 = t.face_at(at(n, 1, 1, 1), at(n, 0, 1, 1), at(n, 1, 2, 1));
    const int x = t.face_at(at(n, 1, 1, 1), at(n, 1, 2, 1), at(n, 1, 1, 2));
    auto s = grow_sheet(t, {z1, z0, x});
    CHECK_FALSE(s.ok);
    CHECK(s.failure == "edge " + std::to_string(at(n, 1, 1, 1)) + "-" + std::to_string(at(n, 1, 2, 1)) +
                           " has three sheet faces (the sheet is not manifold there)");
}

TEST_CASE("sheet: backtracking over closures grows the sheets the greedy growth cannot", "[sheet][decomposition]") {
    // The (0,3,6) local mesh after its first (greedy) inflation has nodes at
    // vertices 0 and 45 and singular curves around them. Growing a sheet from every simple
    // cycle of vertex 0's link (vertex links excluded, straight sheets
    // only), the greedy growth fails for some: an earlier closure took a
    // path that a later one needs. Backtracking finds a manifold sheet for
    // every one of them; most inflate to a valid mesh.
    CertificateDb db(std::string(HEXNODE_SOURCE_DIR) + "/results/certificates-n12.sqlite", DbAccess::read_only);
    const auto types = types_with_signature(parse_signature("(0,3,6)"), 1);
    REQUIRE(types.size() == 1);
    DecomposeOptions o;
    o.keep_shape = false;  // the first inflation as placed with the boundary free
    o.max_inflations = 1;
    o.backtracks = 0;
    const auto r = decompose(local_mesh(types[0]), &db, o);
    REQUIRE(r.steps.size() == 1);
    const HexMesh& m = r.mesh;
    const auto t = hex_topology(m);
    const auto g = singular_graph(m);
    REQUIRE(g.nodes == std::vector<int>{0, 45});
    std::vector<int> ends;
    const auto link = vertex_link(m, g, 0, &ends);
    int cycles = 0, greedy_failures = 0, fixed = 0, inflated = 0, most_backtracks = 0, crossed = 0, crossing = 0, crossed_inflated = 0;
    std::string first_failure;
    for_each_simple_cycle(link, 3, link.n(), [&](const std::vector<int>& c) {
        if (is_vertex_link(link, c)) return true;
        ++cycles;
        std::vector<int> seed;
        for (size_t i = 0; i < c.size(); ++i) seed.push_back(t.face_at(0, ends[c[i]], ends[c[(i + 1) % c.size()]]));
        const auto greedy = grow_sheet(t, seed, {}, SheetGrowth::straight, 0);
        CHECK(greedy.backtracks == 0);
        if (greedy.ok) return true;
        ++greedy_failures;
        if (first_failure.empty()) first_failure = greedy.failure;
        // The same seed, greedily, with a sheet that may cross itself.
        const auto x = grow_sheet(t, seed, {}, SheetGrowth::cross, 0);
        if (x.ok) {
            ++crossed;
            crossing += !x.crossed_at.empty();
            const auto xi = inflate_sheet(m, t, x.faces);
            if (xi.ok) {
                check_valid(xi.mesh);
                ++crossed_inflated;
            }
        }
        const auto s = grow_sheet(t, seed, {}, SheetGrowth::straight, 32);
        if (!s.ok) return true;
        ++fixed;
        most_backtracks = std::max(most_backtracks, s.backtracks);
        CHECK(s.backtracks >= 1);
        const auto inf = inflate_sheet(m, t, s.faces);
        if (inf.ok) {
            check_valid(inf.mesh);
            ++inflated;
        }
        return true;
    });
    CHECK(cycles == 355);
    CHECK(greedy_failures == 179);
    CHECK(first_failure == "edge 0-1 has three sheet faces (the sheet is not manifold there)");
    CHECK(fixed == 179);  // every one
    CHECK(most_backtracks == 2);
    CHECK(inflated == 174);  // the other 5 sheets are manifold, but their copies cannot be placed without inverting a hex
    // Where the greedy growth failed, a greedy sheet that may cross itself
    // grows for 11 of the 179, each crossing itself, and each inflates to a
    // valid mesh (hexes along its crossing edges).
    CHECK(crossed == 11);
    CHECK(crossing == 11);
    CHECK(crossed_inflated == 11);
}
