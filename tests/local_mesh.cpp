// The star of a node as a hex mesh: its embedding and its quality.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>

#include "generator.h"
#include "local_mesh.h"
#include "mesh_quality.h"
#include "signature.h"

using namespace hexnode;

namespace {
Triangulation only_type(const std::string& signature) {
    const auto types = types_with_signature(parse_signature(signature), 1);
    REQUIRE(types.size() == 1);
    return types[0];
}
}  // namespace

TEST_CASE("local_mesh: the embedding does not gather the vertices into clusters", "[local_mesh]") {
    // (2,0,6), the octahedron with two opposite faces stacked: the mean of
    // the neighbours alone drew its 8 vertices onto two antipodal points,
    // every hex flat (min SJ 0.0000). Placed now, every hex has volume.
    const Triangulation t = only_type("(2,0,6)");
    const auto u = spherical_embedding(t);
    for (size_t a = 0; a < u.size(); ++a)
        for (size_t b = a + 1; b < u.size(); ++b) {
            const double d = std::hypot(u[a][0] - u[b][0], u[a][1] - u[b][1], u[a][2] - u[b][2]);
            INFO(a << " " << b);
            CHECK(d > 0.3);
        }
    CHECK(min_scaled_jacobian(local_mesh(t, false)) > 0.3);
}

TEST_CASE("local_mesh: optimised, the paper's eight local meshes reach their Table 1 minima", "[local_mesh]") {
    // The maximised minimum scaled Jacobian of the original meshes
    // (paper_tables/table1_scaled_jacobian.csv, column "original").
    const std::vector<std::pair<std::string, double>> rows = {{"(4,0,0)", 0.7698}, {"(2,2,2)", 0.8240}, {"(0,4,4)", 0.9079}, {"(1,3,3)", 0.8371},
                                                              {"(0,3,6)", 0.8660}, {"(0,2,8)", 0.8284}, {"(2,0,6)", 0.7697}, {"(0,0,12)", 0.7608}};
    for (const auto& [sig, sj] : rows) {
        INFO(sig);
        const HexMesh m = local_mesh(only_type(sig));
        CHECK(m.hexes.size() == static_cast<size_t>(2 * only_type(sig).n() - 4));
        CHECK(inverted_hexes(m).empty());
        CHECK(min_scaled_jacobian(m) == Approx(sj).margin(5e-4));
    }
}

TEST_CASE("local_mesh: every type with n <= 9 has a star of min SJ 0.61 or more", "[local_mesh]") {
    // Placed on the sphere alone, the worst of the 73 is 0.0005; optimised,
    // (2,4,0,2,0,1)'s 0.6121.
    GeneratorOptions o;
    o.max_n = 9;
    double placed = 1, optimised = 1;
    int types = 0;
    generate(o, [&](const GeneratedMap& gm) {
        const auto t = gm.to_triangulation();
        placed = std::min(placed, min_scaled_jacobian(local_mesh(t, false)));
        optimised = std::min(optimised, min_scaled_jacobian(local_mesh(t)));
        ++types;
    });
    CHECK(types == 73);
    CHECK(placed > 0);
    CHECK(placed < 0.01);
    CHECK(optimised == Approx(0.6121).margin(5e-4));
}
