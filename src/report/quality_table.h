// quality_table.h - the paper's Table 1 measured: the maximised minimum
// scaled Jacobian of 13 meshes before and after singular decomposition.
//
// Rows, in the paper's order: the local meshes (local_mesh.h) of the eight
// nodes (4,0,0), (2,2,2), (0,4,4), (1,3,3), (0,3,6), (0,2,8), (2,0,6),
// (0,0,12), then Sphere, Padded Tet, G1, G2 and Ellipsoid, read from a
// meshes folder (hex_sphere.vtk, tetpadded.vtk, Lpadded.vtk, Cpadded.vtk,
// hex_ellipsoid_coarse.vtk). For each mesh M:
//
//   original   = optimize_mesh(M)                (free boundary, defaults)
//   decomposed = optimize_mesh(decompose(M))     (decomposition.h defaults;
//                                                 when nodes are left, the
//                                                 mesh as far as it got)
//   bound      = min_sj_upper_bound(decompose(M))
//
// Everything is deterministic (the same inputs give the same table text);
// the optimiser's seconds are kept in the rows for the JSON report only.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hex_mesh.h"
#include "mesh_optimizer.h"
#include "paper_tables.h"

namespace hexnode {

class CertificateDb;

/// An upper bound on the minimum scaled Jacobian of any mesh with m's
/// singular structure (the paper, Sec. 5.2): every interior edge of valence
/// k bounds it by sin(2 pi / k) (k hexes share the full turn around the
/// edge: for k >= 5 one dihedral angle is at most 2 pi / k, for k = 3 one is
/// at least 2 pi / 3); a (4,0,0) node by 4 / (3 sqrt 3), a (0,0,12) node by
/// sqrt(2 (5 + sqrt 5)) / 5. 1 when nothing bounds it. `why` (may be null)
/// gets what attains it: "valence-3 edges", "a (4,0,0) node", "none".
/// Cost O(hexes log hexes) plus one link per node.
double min_sj_upper_bound(const HexMesh& m, std::string* why = nullptr);

struct QualityRow {
    std::string name;    ///< as in the paper: "(4,0,0)", "Sphere", "G1"
    std::string source;  ///< "local-mesh (4,0,0)" or the file name
    std::string paper_original, paper_decomposed, paper_bound;  ///< as printed
    bool measured = false;
    std::string missing;  ///< why not measured (the file is absent)
    long hexes = 0, hexes_decomposed = 0;
    long nodes = 0, nodes_left = 0;
    int inflations = 0;
    double original_bound = 1;  ///< min_sj_upper_bound of the input
    double bound = 1;           ///< min_sj_upper_bound of the decomposed mesh
    std::string bound_why;
    OptimizeResult original, decomposed;
    double decompose_seconds = 0;
};

/// Measure the 13 rows: first every decomposition, in order (`db` gives
/// recipes; may be null: on the fly), then the 26 optimisations on
/// `threads` threads (1..256), largest first; the results do not depend on
/// the thread count. `meshes_dir` is where the five whole meshes are (a row
/// whose file is absent is returned with measured = false and says why).
/// `progress` gets one line per stage (may be null; called under a lock).
/// Throws InputError for an unreadable mesh or a bad thread count, and
/// std::logic_error if an optimised minimum exceeds its upper bound (a bug).
/// Cost: about 2.5 minutes of CPU, most of it the sphere's 4,860 hexes
/// after decomposition.
std::vector<QualityRow> measure_table1(CertificateDb* db, const std::string& meshes_dir,
                                       const std::function<void(const std::string&)>& progress = nullptr, int threads = 1);

/// The rows as paper_tables' Table "table1_scaled_jacobian", with notes on
/// every row below the paper's figure (why) and on rows not measured.
/// `meshes_label` names the meshes folder in the notes.
Table table1_scaled_jacobian(const std::vector<QualityRow>& rows, const std::string& meshes_label);

/// The rows with every measurement, the optimiser's seconds and
/// evaluations included.
nlohmann::json to_json(const std::vector<QualityRow>& rows);

}  // namespace hexnode
