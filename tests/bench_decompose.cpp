// bench_decompose: decompose's speed on real meshes (a benchmark, not a
// test). For each mesh: hexes, nodes before and after, inflations, the
// candidates tried, total seconds and seconds per inflation, then the
// seconds of each stage of the pipeline (input measured, inflations, shape
// optimisation) with its minimum scaled Jacobian; at the end the peak RSS of
// the process.
//
//   build/bench_decompose [MESH ...]   default: cactus.mesh, hex_sphere.vtk,
//                                      Cpadded.vtk, hex_ellipsoid_coarse.vtk
//                                      from ../shared/meshes (say so when absent)
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "certificate_db.h"
#include "decomposition.h"
#include "mesh_format.h"

int main(int argc, char** argv) {
    std::vector<std::string> meshes(argv + 1, argv + argc);
    const std::string shared = std::string(HEXNODE_SOURCE_DIR) + "/../shared/meshes";
    if (meshes.empty()) {
        if (!std::filesystem::is_directory(shared)) {
            std::printf("bench_decompose: %s is absent; name meshes on the command line\n", shared.c_str());
            return 0;
        }
        for (const char* f : {"cactus.mesh", "hex_sphere.vtk", "Cpadded.vtk", "hex_ellipsoid_coarse.vtk"}) meshes.push_back(shared + "/" + f);
    }
    const std::string db_path = std::string(HEXNODE_SOURCE_DIR) + "/results/certificates-n12.sqlite";
    std::unique_ptr<hexnode::CertificateDb> db;
    if (std::filesystem::exists(db_path)) db = std::make_unique<hexnode::CertificateDb>(db_path, hexnode::DbAccess::read_only);
    std::printf("%-28s %7s %6s %6s %10s %10s %9s %12s\n", "mesh", "hexes", "nodes", "left", "inflations", "candidates", "total s", "s/inflation");
    for (const auto& path : meshes) {
        const auto m = hexnode::read_hex_mesh(path);
        const auto t0 = std::chrono::steady_clock::now();
        const auto r = hexnode::decompose(m, db.get(), {});
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        char per[32] = "-";
        if (!r.steps.empty()) std::snprintf(per, sizeof per, "%.3f", s / r.steps.size());
        std::printf("%-28s %7zu %6ld %6zu %10zu %10ld %9.2f %12s\n", std::filesystem::path(path).filename().c_str(), m.hexes.size(), r.nodes_before,
                    r.nodes_left.size(), r.steps.size(), r.candidates_tried, s, per);
        for (const auto& st : r.stages)
            std::printf("    stage %-19s %8.2f s  min SJ %.4f  %ld hexes  boundary %.3f%% / %.3f%%\n", st.name.c_str(), st.seconds, st.min_sj, st.hexes,
                        100 * st.to_input, 100 * st.from_input);
    }
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    std::printf("peak RSS: %.1f MB\n", u.ru_maxrss / 1024.0);
    return 0;
}
