// fixtures.h - triangulations built in code for the tests, each from an
// independent construction (no generator involved).
#pragma once

#include <array>
#include <random>
#include <string>
#include <vector>

#include "hex_mesh.h"
#include "triangulation.h"

namespace fixtures {

using Faces = std::vector<std::array<int, 3>>;

hexnode::Triangulation from(const Faces& f);  // from_faces + validate

Faces tetrahedron();
/// Two apexes (0 = north, 1 = south) over a ring of k vertices 2..k+1.
Faces bipyramid(int k);
/// A k-gonal antiprism capped by two k-gonal pyramids (k = 3: (2,0,6),
/// k = 4: (0,2,8), k = 5: the icosahedron).
Faces gyroelongated_bipyramid(int k);
/// The triaugmented triangular prism, (0,3,6).
Faces triaugmented_prism();
/// The snub disphenoid, (0,4,4): the pentagonal bipyramid with one
/// apex-ring edge replaced by a degree-4 vertex.
Faces snub_disphenoid();
/// Replace face number `face` by three faces around a new vertex.
Faces insert_in_face(Faces f, size_t face);

struct Named {
    std::string signature;  // expected, paper notation
    std::string cls;        // expected class
    hexnode::Triangulation t;
};
/// The 11 triangulations with all degrees <= 5, in the order
/// (4,0,0) (2,3,0) (0,6,0) (2,2,2) (0,5,2) (1,3,3) (0,4,4) (2,0,6) (0,3,6) (0,2,8) (0,0,12).
std::vector<Named> degree5_family();

/// A random triangulation with n vertices (n >= 4): random insertions into
/// faces followed by `flips` random edge flips that keep the graph simple and
/// the minimum degree >= 3.
hexnode::Triangulation random_triangulation(int n, int flips, std::mt19937& rng);
/// A random simple cycle (length >= 3) of t, by a self-avoiding walk.
std::vector<int> random_cycle(const hexnode::Triangulation& t, std::mt19937& rng);

/// One layer of padding: every boundary quad extruded outwards (points
/// scaled by 2 from the origin; the meshes here are star-shaped around it).
hexnode::HexMesh pad(const hexnode::HexMesh& m);


/// The nx x ny x nz grid of unit cubes, corner (0,0,0), VTK corner order.
hexnode::HexMesh grid(int nx, int ny, int nz);
/// Whether b's hexes are a's, each perhaps turned about its axis from face
/// 0 1 2 3 to 4 5 6 7 (formats that do not keep a hex's first corner:
/// OpenVolumeMesh, ovm_mesh.h).
bool same_hexes_up_to_turn(const std::vector<std::array<int, 8>>& a, const std::vector<std::array<int, 8>>& b);

/// Run a shell command, capture stdout, return exit status.
int run(const std::string& cmd, std::string& out);
/// A fresh temporary directory for a test.
std::string temp_dir();

/// Run the verifier `verifier` with `args` (shell words, redirections
/// allowed), capture stdout, return exit status; and run it again with
/// --reference (the plain checks, verify/reference.h), checking (Catch
/// CHECKs) that both give the same exit status and output, their speeds
/// ("... types/s") aside.
int run_verifier(const std::string& verifier, const std::string& args, std::string& out);

/// Say that the calling test case cannot run here, and why: prints
/// "[skipped] <reason>" on standard output, which ctest's
/// SKIP_REGULAR_EXPRESSION turns into a test reported as skipped (not
/// passed). The caller returns right after. Use only for what the machine
/// lacks (a tool, ../shared/meshes), never for a failing check.
void skip(const std::string& reason);

/// ../shared/meshes next to the source tree, or "" (and a skip) when absent.
std::string shared_meshes_or_skip();
/// A file's bytes ("" when it cannot be read).
std::string slurp(const std::string& path);
/// The mesh files of ../shared/meshes (any extension of mesh_format.h),
/// sorted; empty, saying the tests were skipped, where it is absent.
std::vector<std::string> shared_mesh_files_or_skip();

}  // namespace fixtures
