#include <catch2/catch.hpp>

#include <algorithm>
#include <set>
#include <fstream>
#include <filesystem>
#include <map>
#include <numeric>
#include <random>

#include "boundary_surface.h"
#include "hex_topology.h"
#include "mesh_quality.h"
#include "shape_comparison.h"
#include "sheet.h"
#include "certificate_db.h"
#include "decomposition.h"
#include "fixtures.h"
#include "generator.h"
#include "hex_mesh.h"
#include "hex_refinement.h"
#include "local_mesh.h"
#include "mesh_format.h"
#include "signature.h"
#include "singular_graph.h"

using namespace hexnode;
namespace fs = std::filesystem;

namespace {
const std::string db_path = std::string(HEXNODE_SOURCE_DIR) + "/results/certificates-n12.sqlite";

/// The local mesh of the one type with this signature, labelled as the
/// generator (and `hexnode local-mesh`) labels it.
HexMesh generated_local_mesh(const std::string& signature, bool optimised = true) {
    const auto types = types_with_signature(parse_signature(signature), 1);
    REQUIRE(types.size() == 1);
    return local_mesh(types[0], optimised);
}

std::map<int, int> curves_per_valence(const HexMesh& m) {
    std::map<int, int> c;
    for (auto& x : singular_graph(m).curves) ++c[x.valence];
    return c;
}
}  // namespace

TEST_CASE("decomposition: local meshes of the paper's nodes", "[decomposition]") {
    CertificateDb db(db_path, DbAccess::read_only);
    struct Case {
        fixtures::Faces t;
        std::string signature;
        size_t inflations;        // the paper: 1, 1, 1, 2, 3, 5, 7, 7
        std::map<int, int> curves;
    };
    const std::vector<Case> cases{
        {fixtures::tetrahedron(), "(4,0,0)", 1, {{3, 2}}},
        {fixtures::insert_in_face(fixtures::bipyramid(3), 0), "(2,2,2)", 1, {{3, 1}, {5, 1}}},
        {fixtures::snub_disphenoid(), "(0,4,4)", 1, {{5, 2}}},
        {fixtures::insert_in_face(fixtures::bipyramid(4), 0), "(1,3,3)", 2, {{3, 1}, {5, 2}}},
        {fixtures::triaugmented_prism(), "(0,3,6)", 3, {{5, 3}}},
        {fixtures::gyroelongated_bipyramid(4), "(0,2,8)", 5, {{5, 4}}},
        // The paper: 7. Four is the proven fewest splits (minimal_tree).
        {fixtures::gyroelongated_bipyramid(3), "(2,0,6)", 4, {{3, 2}, {5, 2}, {6, 1}}},
        // The paper: 7, ending in six valence-5 curves too. The database's
        // recipe (the paper's) leads to a dead end first: one restart. (The
        // labelling matters: this is the generator's, as `local-mesh` uses.)
        // Ranked, every step lowers the potential by one split: 9 (8 in
        // vertex order, 7 with --first-fit --seed 6; the paper's seven need
        // a sheet chosen for the nodes that a later sheet splits together).
        {{}, "(0,0,12)", 9, {{5, 6}}},
    };
    for (auto& c : cases) {
        INFO(c.signature);
        const HexMesh m = c.t.empty() ? generated_local_mesh(c.signature) : local_mesh(fixtures::from(c.t));
        DecomposeOptions paper;  // the paper's protocol: the boundary free
        paper.keep_shape = false;
        auto r = decompose(m, &db, paper);
        REQUIRE(r.complete);
        CHECK(r.nodes_before == 1);
        CHECK(r.steps.size() == c.inflations);
        CHECK(r.steps.front().signature == c.signature);
        CHECK(r.restarts == (c.signature == "(0,0,12)" ? 1 : 0));
        CHECK(r.nodes_left.empty());
        CHECK(curves_per_valence(r.mesh) == c.curves);
        CHECK(inverted_hexes(r.mesh).empty());
        CHECK(singular_graph(r.mesh).nodes.empty());
    }
}

TEST_CASE("decomposition: without restarts the (0,0,12) local mesh stops at its best state", "[decomposition]") {
    CertificateDb db(db_path, DbAccess::read_only);
    DecomposeOptions o;
    o.rank = false;  // the nodes in vertex order: the dead end below (ranked, the search meets others)
    o.restarts = 0;
    o.escapes = 0, o.relax_placements = 0;  // none of the dead-end rescues
    auto r = decompose(generated_local_mesh("(0,0,12)"), &db, o);
    CHECK_FALSE(r.complete);
    CHECK(r.restarts == 0);
    CHECK(r.steps.size() == 7);  // the paper's recipe first; two (0,4,4) nodes are left whose sheets add nodes
    CHECK(r.nodes_left.size() == 2);
    CHECK(r.stop_reason.find("no split of any of the 2 remaining nodes") == 0);
    o.restarts = -1;
    CHECK_THROWS_WITH(decompose(r.mesh, &db, o), Catch::Contains("DecomposeOptions::restarts = -1 outside 0..100000"));
    o.restarts = 0;
    o.backtracks = 10001;
    CHECK_THROWS_WITH(decompose(r.mesh, &db, o), Catch::Contains("DecomposeOptions::backtracks = 10001 outside 0..10000"));
    o.backtracks = DecomposeOptions().backtracks;
    o.escapes = 1001;
    CHECK_THROWS_WITH(decompose(r.mesh, &db, o), Catch::Contains("DecomposeOptions::escapes = 1001 outside 0..1000"));
    o.escapes = 0;
    o.rings = 0;
    CHECK_THROWS_WITH(decompose(r.mesh, &db, o), Catch::Contains("DecomposeOptions::rings = 0 outside 1..16"));
}

TEST_CASE("decomposition: escapes from dead ends complete the (0,0,12) local mesh without restarts, relaxed or not", "[decomposition]") {
    // Where the run above stops (7 inflations, two (0,4,4) nodes whose every
    // valid sheet adds a node or keeps the potential), an escape takes the
    // sheet that raised the potential least; twice, and then the potential
    // falls to 0.
    CertificateDb db(db_path, DbAccess::read_only);
    DecomposeOptions o;
    o.keep_shape = false;  // the search's mechanics, with the boundary free
    o.rank = false;        // on the path of the test above
    o.restarts = 0;
    o.escapes = 4;
    o.relax_placements = 0;  // escapes only
    auto r = decompose(generated_local_mesh("(0,0,12)"), &db, o);
    REQUIRE(r.complete);
    CHECK(r.steps.size() == 12);
    std::vector<size_t> escapes;
    for (size_t i = 0; i < r.steps.size(); ++i)
        if (r.steps[i].escape) escapes.push_back(i + 1);
    CHECK(escapes == std::vector<size_t>{8, 10});
    CHECK(r.steps[7].potential_after > r.steps[6].potential_after);  // 2 -> 3
    CHECK(r.mesh.hexes.size() == 300);
    CHECK(curves_per_valence(r.mesh) == std::map<int, int>{{3, 1}, {5, 7}});
    CHECK(inverted_hexes(r.mesh).empty());
    // Relaxing first (free boundary) does not open these dead ends (their
    // sheets keep the potential): each is relaxed, then left by the same
    // escape, and the step records the relaxation.
    o.relax = true;
    auto x = decompose(generated_local_mesh("(0,0,12)"), &db, o);
    REQUIRE(x.complete);
    CHECK(x.relaxations == 2);
    CHECK(x.steps.size() == 12);
    for (size_t i = 0; i < x.steps.size(); ++i) {
        INFO(i + 1);
        const DecomposeStep& s = x.steps[i];
        CHECK(s.relaxed == (i + 1 == 8 || i + 1 == 10));
        CHECK(s.escape == s.relaxed);
        if (!s.relaxed) continue;
        CHECK(s.relax_min_after > s.relax_min_before);
        CHECK(s.relax_min_after >= 0.866);
        CHECK(s.relax_boundary_drift > 0);
    }
    CHECK(x.mesh.hexes.size() == 300);
    CHECK(inverted_hexes(x.mesh).empty());
    o.relax = false;
    // With the restarts (the default), the restart comes first and no escape
    // is needed: the 8 inflations of the local meshes' test.
    o.restarts = DecomposeOptions().restarts;
    auto d = decompose(generated_local_mesh("(0,0,12)"), &db, o);
    REQUIRE(d.complete);
    CHECK(d.steps.size() == 8);
    for (auto& s : d.steps) CHECK_FALSE(s.escape);
    // From the 7-inflation dead end itself, with the restarts: its first
    // step can only escape (there is nothing to restart to), and no later
    // dead end restarts from before that escape (which would find the
    // step's candidates used and stop): escapes at steps 1 and 3.
    DecomposeOptions p;
    p.keep_shape = false;
    p.rank = false;
    p.restarts = 0;
    p.escapes = 0, p.relax_placements = 0;
    const auto partial = decompose(generated_local_mesh("(0,0,12)"), &db, p);
    REQUIRE(partial.nodes_left.size() == 2);
    o.escapes = 4;
    auto e = decompose(partial.mesh, &db, o);
    REQUIRE(e.complete);
    CHECK(e.restarts == 0);
    REQUIRE(e.steps.size() == 5);
    std::vector<size_t> at;
    for (size_t i = 0; i < e.steps.size(); ++i)
        if (e.steps[i].escape) at.push_back(i + 1);
    CHECK(at == std::vector<size_t>{1, 3});
    CHECK(inverted_hexes(e.mesh).empty());
}

TEST_CASE("decomposition: a sheet whose copies cannot be placed is placed by relaxing the inflated mesh", "[decomposition]") {
    // The (2,2,2) local mesh refined once (64 hexes), its interior vertex 86
    // pushed by (-0.17, -0.03, 0.61), which inverts hexes 2, 3, 52 and 53
    // (so the input is taken as it is, keep_inverted): every candidate's
    // copies stay inverted after untangling, so the default stops with the
    // node. (A push that keeps the input valid, scaled by 0.3 to 0.61, lets
    // every placement succeed.)
    CertificateDb db(db_path, DbAccess::read_only);
    HexMesh m = refine_hex_mesh(generated_local_mesh("(2,2,2)", false), 1);
    REQUIRE(m.hexes.size() == 64);
    m.points[86][0] -= 0.17, m.points[86][1] -= 0.03, m.points[86][2] += 0.61;
    REQUIRE(inverted_hexes(m) == std::vector<int>{2, 3, 52, 53});
    CHECK_THROWS_WITH(decompose(m, &db, DecomposeOptions()), Catch::Contains("the input has 4 inverted or flat hexes (hex 2, 3, 52, 53)"));
    DecomposeOptions o;
    o.keep_inverted = true;
    o.keep_shape = false;  // relaxing with a free boundary (below, with the shape kept)
    o.restarts = 0;
    o.escapes = 0, o.relax_placements = 0;
    auto a = decompose(m, &db, o);
    CHECK_FALSE(a.complete);
    CHECK(a.nodes_left.size() == 1);
    CHECK_THAT(a.stop_reason, Catch::Contains("the copies cannot be placed without inverting a hex"));
    CHECK(a.placement_relaxations == 0);
    // One relaxed placement (the whole inflated mesh optimised, free
    // boundary) places the recipe's sheet, (2,2,2) = (2,3,0) +4 (0,5,2): a
    // valence-3 and a valence-5 curve, as the plain local mesh gives.
    o.relax_placements = 1;
    o.max_boundary_distance = 0.2;  // it leaves the boundary 10.76% off the input's surface, over the default's 10%
    auto b = decompose(m, &db, o);
    REQUIRE(b.complete);
    CHECK(b.placement_relaxations == 1);
    REQUIRE(b.steps.size() == 1);
    const DecomposeStep& s = b.steps[0];
    CHECK(s.placed_by_relaxation);
    CHECK(s.placement_min_before < 0);
    CHECK(s.placement_min_after > 0.8);
    CHECK(s.placement_boundary_drift > 0);
    CHECK(s.split == "(2,2,2) = (2,3,0) +4 (0,5,2)");
    CHECK(s.split_source == "recipe (database)");
    CHECK(curves_per_valence(b.mesh) == std::map<int, int>{{3, 1}, {5, 1}});
    CHECK(inverted_hexes(b.mesh).empty());
    CHECK(s.placement_boundary_distance == Approx(0.1076).margin(1e-4));
    CHECK(b.boundary_distance == Approx(BoundarySurface(m).farthest(b.mesh)));
    CHECK(b.placements_too_far == 0);
    // The same placement is refused when its boundary may not leave the
    // input's surface at all: the node stays.
    DecomposeOptions tight = o;
    tight.max_boundary_distance = 0;
    auto c = decompose(m, &db, tight);
    CHECK_FALSE(c.complete);
    CHECK(c.placements_too_far == 1);
    CHECK(c.boundary_distance == 0);
    tight.max_boundary_distance = 1.5;
    CHECK_THROWS_WITH(decompose(m, &db, tight), Catch::Contains("DecomposeOptions::max_boundary_distance = 1.5 outside 0..1"));
    o.relax_placements = 101;
    CHECK_THROWS_WITH(decompose(m, &db, o), Catch::Contains("DecomposeOptions::relax_placements = 101 outside 0..100"));
}

TEST_CASE("decomposition: a padded tetrahedron built in code", "[decomposition]") {
    CertificateDb db(db_path, DbAccess::read_only);
    const HexMesh m = fixtures::pad(local_mesh(fixtures::from(fixtures::tetrahedron())));
    auto r = decompose(m, &db, {});
    REQUIRE(r.complete);
    CHECK(r.nodes_before == 5);
    CHECK(r.steps.size() == 3);
    CHECK(curves_per_valence(r.mesh) == std::map<int, int>{{3, 5}});  // as tetpadded.vtk: one of them closed
    long closed = 0;
    for (auto& x : singular_graph(r.mesh).curves) closed += x.closed;
    CHECK(closed == 1);
    CHECK(inverted_hexes(r.mesh).empty());
}

TEST_CASE("decomposition: a padded grid (the sphere's structure) with one sheet", "[decomposition]") {
    // A 4 x 4 x 4 grid centred at the origin, padded once: eight (4,0,0)
    // nodes at the core's corners, joined by the twelve valence-3 curves of
    // the core's edges (4 edges each) and each with a valence-3 curve to the
    // boundary, as hex_sphere.vtk. One sheet can pass through all eight nodes
    // (it bounds the core and two opposite pads). The sheet's closures along
    // a curve must agree: closed independently, neighbouring curve vertices
    // chose different sides and every sheet crossed itself.
    CertificateDb db(db_path, DbAccess::read_only);
    HexMesh core = fixtures::grid(4, 4, 4);
    for (auto& p : core.points)
        for (double& x : p) x -= 2;
    const HexMesh padded = fixtures::pad(core);
    // Seed 0: the grid's own numbering, where the closures agreed by luck;
    // seeds 1..5 shuffle the vertex numbers (before the fix, four of these
    // five orders failed).
    for (unsigned seed = 0; seed <= 5; ++seed) {
        INFO("shuffle seed " << seed);
        std::vector<int> perm(padded.points.size());
        std::iota(perm.begin(), perm.end(), 0);
        if (seed) std::shuffle(perm.begin(), perm.end(), std::mt19937(seed));
        HexMesh m = padded;
        for (size_t v = 0; v < perm.size(); ++v) m.points[perm[v]] = padded.points[v];
        for (auto& h : m.hexes)
            for (int& v : h) v = perm[v];
        REQUIRE(singular_graph(m).nodes.size() == 8);
        REQUIRE(curves_per_valence(m) == std::map<int, int>{{3, 20}});
        auto r = decompose(m, &db, {});
        REQUIRE(r.complete);
        // Which sheet comes first depends on the numbering (ties between
        // closures): one through all eight nodes, or up to four sheets.
        CHECK(r.steps.size() <= 4);
        CHECK(r.steps[0].passed.size() >= 2);
        for (auto& [k, count] : curves_per_valence(r.mesh)) CHECK(k == 3);
        CHECK(inverted_hexes(r.mesh).empty());
        if (seed == 0) {  // this numbering finds the one sheet
            CHECK(r.steps.size() == 1);
            CHECK(r.steps[0].passed.size() == 8);
            CHECK(curves_per_valence(r.mesh) == std::map<int, int>{{3, 6}});
        }
    }
}

TEST_CASE("decomposition: bad options and invalid meshes are named", "[decomposition][errors]") {
    const HexMesh m = local_mesh(fixtures::from(fixtures::tetrahedron()));
    DecomposeOptions o;
    o.max_inflations = 0;
    CHECK_THROWS_WITH(decompose(m, nullptr, o), Catch::Contains("DecomposeOptions::max_inflations = 0 outside 1..100000"));
    HexMesh three = fixtures::grid(1, 1, 2);
    three.hexes.push_back(three.hexes[0]);
    CHECK_THROWS_WITH(decompose(three, nullptr, {}), Catch::Contains("shared by more than two hexes"));
    // Two 2 x 2 x 2 grids glued at their centres: vertex 13's hexes form two
    // spheres (a non-manifold vertex).
    HexMesh two = fixtures::grid(2, 2, 2);
    const HexMesh other = fixtures::grid(2, 2, 2);
    const int base = static_cast<int>(two.points.size());
    for (auto p : other.points) two.points.push_back({p[0] + 10, p[1], p[2]});
    for (auto h : other.hexes) {
        for (int& x : h) x = x == 13 ? 13 : x + base;
        two.hexes.push_back(h);
    }
    CHECK_THROWS_WITH(decompose(two, nullptr, {}),
                      Catch::Contains("the input mesh is not valid: vertex 13: its hexes do not form a sphere around it (a non-manifold vertex)"));
}

TEST_CASE("decomposition: node types do not depend on the hexes' corner order", "[decomposition][scan]") {
    HexMesh m = local_mesh(fixtures::from(fixtures::snub_disphenoid()));
    auto& h = m.hexes[3];
    h = {h[4], h[5], h[6], h[7], h[0], h[1], h[2], h[3]};  // mirrored: inverted, same cell
    auto g = singular_graph(m);
    REQUIRE(g.nodes.size() == 1);
    CHECK(signature_of(vertex_link(m, g, g.nodes[0])).str() == "(0,4,4)");
    CHECK(inverted_hexes(m) == std::vector<int>{3});
}

TEST_CASE("decomposition: the shared meshes that decompose completely", "[decomposition][meshes]") {
    const std::string dir = fixtures::shared_meshes_or_skip();
    if (dir.empty()) return;
    CertificateDb db(db_path, DbAccess::read_only);
    struct Case {
        std::string file;
        long nodes;
        size_t inflations;
        std::map<int, int> curves;
        long closed;
        double off;  // the two-sided boundary distance stays below this (over the diagonal)
        long features, kept;  // the input's feature-edge samples, and those kept (30 degrees, within 0.5%)
    };
    const std::vector<Case> cases{
        {"sing1.vtk", 1, 1, {{3, 2}}, 0, 1e-6, 24, 24},
        {"sing3.vtk", 1, 1, {{3, 1}, {5, 1}}, 0, 0.002, 41, 41},
        {"tetpadded.vtk", 5, 3, {{3, 5}}, 1, 0.0125, 24, 24},  // issue 39's goal is 0.005: a miss
        {"cube_minus_sphere.mesh", 1, 2, {{3, 1}, {5, 2}}, 0, 0.005, 60, 60},
        {"hex_ellipsoid_coarse.vtk", 8, 1, {{3, 6}}, 2, 0.005, 55, 52},     // one sheet through all eight nodes
        {"Cpadded.vtk", 16, 1, {{3, 8}, {5, 2}}, 2, 0.005, 108, 108},         // G2; the paper ends with 12 curves, 2 closed
        {"hex_sphere.vtk", 8, 1, {{3, 6}}, 2, 0.005, 0, 0},               // the same one sheet as the ellipsoid
        {"Lpadded.vtk", 12, 1, {{3, 7}, {5, 1}}, 2, 0.005, 60, 56},         // G1; the paper ends with 7 curves, 1 closed
        // With its shape kept, bone stopped with 4 nodes left: the copies of
        // vertices on feature curves fell back on the vertices they were
        // copied from (sheet.cpp, 6a). Ranked, 4 inflations (8 in vertex
        // order). 15 s. Every feature sample kept since the shape stage
        // opens the curves' edges a placement tilted (shape_optimizer.h).
        {"bone.mesh", 18, 4, {{3, 10}, {5, 4}}, 2, 0.005, 173, 173},
        // cactus (a minute with its shape kept) is in results/decompose/summary.md.
    };
    for (auto& c : cases) {
        INFO(c.file);
        auto r = decompose(read_hex_mesh(dir + "/" + c.file), &db, {});
        REQUIRE(r.complete);
        CHECK(r.nodes_before == c.nodes);
        CHECK(r.steps.size() == c.inflations);
        CHECK(curves_per_valence(r.mesh) == c.curves);
        long closed = 0;
        for (auto& x : singular_graph(r.mesh).curves) closed += x.closed;
        CHECK(closed == c.closed);
        CHECK(inverted_hexes(r.mesh).empty());
        const ShapeComparison shape = compare_shapes(read_hex_mesh(dir + "/" + c.file), r.mesh);
        CHECK(shape.hausdorff() < c.off);
        CHECK(shape.a_features == c.features);
        CHECK(shape.a_features_kept == c.kept);
    }
}

TEST_CASE("decomposition: bone.mesh decomposes with backtracking over closures, or greedily with crossing sheets (2 minutes)", "[decomposition][meshes][.slow]") {
    // Without backtracking (the greedy growth of every sheet), bone ends
    // with two (2,3,0,2) nodes: no sheet through them could be closed.
    const std::string dir = fixtures::shared_meshes_or_skip();
    if (dir.empty()) return;
    CertificateDb db(db_path, DbAccess::read_only);
    const HexMesh m = read_hex_mesh(dir + "/bone.mesh");
    DecomposeOptions o;
    o.keep_shape = false;  // the search's figures, with the boundary free
    auto r = decompose(m, &db, o);
    REQUIRE(r.complete);
    CHECK(r.nodes_before == 18);
    CHECK(r.steps.size() == 8);
    CHECK(curves_per_valence(r.mesh) == std::map<int, int>{{3, 12}, {5, 3}, {6, 1}});
    long closed = 0;
    for (auto& x : singular_graph(r.mesh).curves) closed += x.closed;
    CHECK(closed == 3);
    CHECK(inverted_hexes(r.mesh).empty());
    long backtracked = 0;
    for (auto& s : r.steps) backtracked += s.backtracks > 0;
    CHECK(backtracked >= 1);
    DecomposeOptions greedy;
    greedy.keep_shape = false;
    greedy.backtracks = 0;
    greedy.crossing = false;
    greedy.escapes = 0, greedy.relax_placements = 0;  // the growth alone
    const auto g = decompose(m, &db, greedy);
    CHECK_FALSE(g.complete);
    CHECK(g.nodes_left.size() == 2);
    // Greedy growth with sheets that may cross themselves completes it.
    greedy.crossing = true;
    const auto x = decompose(m, &db, greedy);
    CHECK(x.complete);
    CHECK(x.steps.size() == 5);
    long crossing = 0;
    for (auto& s : x.steps) crossing += s.crossing_edges > 0;
    CHECK(crossing == 2);
    CHECK(x.mesh.hexes.size() == 2920);
    CHECK(curves_per_valence(x.mesh) == std::map<int, int>{{3, 10}, {5, 4}});
    CHECK(inverted_hexes(x.mesh).empty());
}

TEST_CASE("decomposition: G1 (Lpadded.vtk) has 30 curves, not the paper's 36", "[decomposition][meshes]") {
    const std::string dir = fixtures::shared_meshes_or_skip();
    if (dir.empty()) return;
    const HexMesh m = read_hex_mesh(dir + "/Lpadded.vtk");
    auto g = singular_graph(m);
    CHECK(g.nodes.size() == 12);
    REQUIRE(g.curves.size() == 30);
    // 18 curves join two nodes and 12 join a node to the boundary: 2 x 18 + 12
    // = 48 curve ends, the singular edges at the 10 (4,0,0) and 2 (2,2,2)
    // nodes (4 each). No boundary edge is singular, so no count of curves
    // reaches 36 (G2's 40, counted the same way, is the paper's).
    std::vector<char> node(m.points.size(), 0);
    for (int v : g.nodes) node[v] = 1;
    int both = 0, one = 0;
    for (auto& c : g.curves) {
        const int k = node[c.vertices.front()] + node[c.vertices.back()];
        both += k == 2;
        one += k == 1;
    }
    CHECK(both == 18);
    CHECK(one == 12);
}

TEST_CASE("decomposition: every committed decomposed mesh (results/decompose/decomposed) has no node and no inverted hex, one per complete row", "[decomposition]") {
    const fs::path dir = fs::path(HEXNODE_SOURCE_DIR) / "results/decompose";
    std::ifstream summary(dir / "summary.md");
    REQUIRE(summary);
    std::set<std::string> complete, rows;
    for (std::string line; std::getline(summary, line);) {
        if (line.rfind("| ", 0) != 0 || line.rfind("| mesh ", 0) == 0 || line.rfind("| (", 0) == 0) continue;
        const std::string name = line.substr(2, line.find(' ', 2) - 2);
        rows.insert(name);
        if (line.size() >= 6 && line.compare(line.size() - 6, 6, " yes |") == 0) complete.insert(name);
    }
    CHECK(rows.size() >= 8);  // the local meshes at least
    std::set<std::string> meshes;
    for (auto& f : fs::directory_iterator(dir / "decomposed")) {
        const std::string name = f.path().stem().string();
        meshes.insert(name);
        INFO(name);
        const HexMesh m = read_hex_mesh(f.path().string(), true);
        CHECK(singular_graph(m).nodes.empty());
        CHECK(inverted_hexes(m).empty());
    }
    CHECK(meshes == complete);
}

TEST_CASE("decomposition: knob and lever_arm decompose with a free boundary, past their dead ends (40 minutes)", "[decomposition][meshes][.slow]") {
    const std::string dir = fixtures::shared_meshes_or_skip();
    if (dir.empty()) return;
    CertificateDb db(db_path, DbAccess::read_only);
    struct Case {
        std::string file;
        size_t inflations, hexes;
        std::map<int, int> curves;
    };
    for (const Case& c : {Case{"knob.mesh", 23, 4655, {{3, 27}, {5, 13}, {6, 3}, {7, 1}}}, Case{"lever_arm.mesh", 20, 5448, {{3, 18}, {5, 12}, {6, 4}}}}) {
        INFO(c.file);
        DecomposeOptions free;  // the search's figures when relaxed placements may move the boundary
        free.keep_shape = false;
        const auto r = decompose(read_hex_mesh(dir + "/" + c.file), &db, free);
        REQUIRE(r.complete);
        CHECK(r.steps.size() == c.inflations);
        CHECK(r.mesh.hexes.size() == c.hexes);
        CHECK(curves_per_valence(r.mesh) == c.curves);
        CHECK(inverted_hexes(r.mesh).empty());
        long relaxed = 0;
        for (auto& s : r.steps) relaxed += s.placed_by_relaxation;
        CHECK(relaxed >= 1);
        CHECK(r.boundary_distance > 0);  // the relaxed placements moved the boundary
        CHECK(r.boundary_distance <= DecomposeOptions().max_boundary_distance);
    }
}

TEST_CASE("decomposition: the committed knob without nodes (results/decompose/rescue) is a valid mesh with the curves its report gives", "[decomposition]") {
    // rescue.sh's result: knob taken to 0 nodes by escapes, a free-boundary
    // optimisation and one more sheet (rescue/knob.md).
    const HexMesh m = read_hex_mesh(std::string(HEXNODE_SOURCE_DIR) + "/results/decompose/rescue/knob.vtk", true);
    CHECK(m.hexes.size() == 5619);
    const auto g = singular_graph(m);
    CHECK(g.nodes.empty());
    CHECK(curves_per_valence(m) == std::map<int, int>{{3, 30}, {5, 10}, {6, 6}, {7, 1}});
    CHECK(std::count_if(g.curves.begin(), g.curves.end(), [](const auto& c) { return c.closed; }) == 1);
    CHECK(inverted_hexes(m).empty());
}

TEST_CASE("decomposition: the committed lever_arm without nodes (results/decompose/rescue) is a valid mesh with the curves its report gives", "[decomposition]") {
    // rescue.sh's result: lever_arm's 4 nodes left by the default, taken to
    // 0 by sheets placed by relaxing the inflated mesh, and escapes
    // (rescue/lever_arm.md).
    const HexMesh m = read_hex_mesh(std::string(HEXNODE_SOURCE_DIR) + "/results/decompose/rescue/lever_arm.vtk", true);
    CHECK(m.hexes.size() == 5448);
    const auto g = singular_graph(m);
    CHECK(g.nodes.empty());
    CHECK(curves_per_valence(m) == std::map<int, int>{{3, 18}, {5, 12}, {6, 4}});
    CHECK(std::count_if(g.curves.begin(), g.curves.end(), [](const auto& c) { return c.closed; }) == 6);
    CHECK(inverted_hexes(m).empty());
}

TEST_CASE("decomposition: a box around a pillowed hex comes back with its boundary and its 12 feature edges exactly", "[decomposition][shape]") {
    // The centre hex of a 3 x 3 x 3 grid pillowed: 8 (4,0,0) and 8 (1,3,3)
    // nodes inside the box [0,3]^3.
    const HexMesh g = fixtures::grid(3, 3, 3);
    const HexTopology t = hex_topology(g);
    const std::vector<int> pillow(t.hex_faces[13].begin(), t.hex_faces[13].end());
    const Inflated p = inflate_sheet(g, t, pillow);
    REQUIRE(p.ok);
    REQUIRE(node_potential(p.mesh, nullptr).nodes == 16);
    const DecomposeResult r = decompose(p.mesh, nullptr, {});
    REQUIRE(r.complete);
    CHECK(inverted_hexes(r.mesh).empty());
    // Every boundary vertex on the box, on a face, an edge or at a corner;
    // the corners are the box's 8.
    const HexTopology rt = hex_topology(r.mesh);
    int corners = 0;
    for (size_t v = 0; v < r.mesh.points.size(); ++v) {
        if (!rt.boundary_vertex[v]) continue;
        int planes = 0;
        for (double x : r.mesh.points[v]) planes += x == 0 || x == 3;
        CHECK(planes >= 1);
        corners += planes == 3;
    }
    CHECK(corners == 8);
    const ShapeComparison c = compare_shapes(p.mesh, r.mesh);
    CHECK(c.a_to_b < 1e-12);
    CHECK(c.b_to_a < 1e-12);
    CHECK(c.a_features == 36);
    CHECK(c.a_features_kept == 36);
    CHECK(c.b_features_kept == c.b_features);  // no feature edge that the box does not have
    // The stages: the input, the inflations, the shape optimisation.
    REQUIRE(r.stages.size() == 3);
    CHECK(r.stages[0].nodes == 16);
    CHECK(r.stages[1].nodes == 0);
    CHECK(r.stages[2].nodes == 0);
    CHECK(r.stages[2].hexes == static_cast<long>(r.mesh.hexes.size()));
    CHECK(r.stages[2].min_sj >= r.stages[1].min_sj);
    CHECK(r.stages[2].min_sj == Approx(min_scaled_jacobian(r.mesh)));
    CHECK(r.stages[2].features_kept == 36);
}

TEST_CASE("decomposition: an input with inverted hexes is refused by name, or untangled first with its shape kept", "[decomposition][errors]") {
    // Issue 40: decompose never checked its input; one with inverted hexes
    // came back inverted with exit 0. The 4 x 4 x 4 grid with its 27
    // interior vertices mirrored in x: 32 of its 64 hexes have an inverted
    // corner; the boundary is the grid's.
    HexMesh g = fixtures::grid(4, 4, 4);
    for (auto& p : g.points)
        if (p[0] > 0 && p[0] < 4 && p[1] > 0 && p[1] < 4 && p[2] > 0 && p[2] < 4) p[0] = 4 - p[0];
    REQUIRE(inverted_hexes(g).size() == 32);
    CertificateDb db(db_path, DbAccess::read_only);
    CHECK_THROWS_WITH(decompose(g, &db, DecomposeOptions()), Catch::Contains("the input has 32 inverted or flat hexes (hex 1, 2, 5, 6, 9, ...): untangle it first"));
    DecomposeOptions o;
    o.untangle = true;
    const auto r = decompose(g, &db, o);
    CHECK(r.complete);
    CHECK(r.steps.empty());  // a grid: no node
    CHECK(inverted_hexes(r.mesh).empty());
    REQUIRE(r.stages.size() == 4);
    CHECK(r.stages[1].name == "untangling");
    CHECK(r.stages[1].inverted == 0);
    CHECK(r.stages[1].min_sj > 0.97);
    CHECK(r.stages[1].to_input < 1e-12);  // the boundary kept
    CHECK(r.stages[1].from_input < 1e-12);
    CHECK(r.stages[1].features_kept == r.stages[1].features);
    CHECK(r.stages[3].min_sj >= r.stages[1].min_sj);
}

TEST_CASE("decomposition: ranked nodes, the sheet through most nodes first", "[decomposition]") {
    // The (0,4,4) local mesh padded once: 13 nodes, the (0,4,4) at vertex 0
    // and 12 on the old boundary. In vertex order the first sheet splits
    // node 0 alone; ranked, the first sheet is the one through 12 nodes
    // (potential 13 -> 3), and the mesh ends with fewer hexes.
    CertificateDb db(db_path, DbAccess::read_only);
    const HexMesh m = fixtures::pad(generated_local_mesh("(0,4,4)"));
    REQUIRE(m.hexes.size() == 48);
    struct Expected {
        bool rank;
        std::vector<size_t> passed;
        std::vector<long> potential;
        size_t hexes;
    };
    for (const Expected& e : {Expected{true, {12, 2, 1}, {3, 1, 0}, 157}, Expected{false, {1, 12, 2}, {12, 2, 0}, 176}}) {
        INFO("rank " << e.rank);
        DecomposeOptions o;
        o.rank = e.rank;
        const auto r = decompose(m, &db, o);
        REQUIRE(r.complete);
        CHECK(r.nodes_before == 13);
        std::vector<size_t> passed;
        std::vector<long> potential;
        for (const auto& s : r.steps) passed.push_back(s.passed.size()), potential.push_back(s.potential_after);
        CHECK(passed == e.passed);
        CHECK(potential == e.potential);
        CHECK(r.mesh.hexes.size() == e.hexes);
        CHECK(inverted_hexes(r.mesh).empty());
        CHECK(singular_graph(r.mesh).nodes.empty());
    }
}
