// bench_quality: the optimiser's cost on the rows of the paper's Table 1 (a
// benchmark, not a test). For each row and each of its two meshes (original,
// decomposed): hexes, the optimised minimum, evaluations, seconds, and the
// seconds as a multiple of one pass of the scaled Jacobian over the same mesh
// (the baseline, measured in the same run: quality_report's cost). At the
// end the peak RSS.
//
//   build/bench_quality [MESHES_DIR]   default ../shared/meshes (its five rows
//                                      are skipped, saying so, when absent)
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "certificate_db.h"
#include "quality_table.h"

int main(int argc, char** argv) {
    const std::string meshes = argc > 1 ? argv[1] : std::string(HEXNODE_SOURCE_DIR) + "/../shared/meshes";
    const std::string db_path = std::string(HEXNODE_SOURCE_DIR) + "/results/certificates-n12.sqlite";
    std::unique_ptr<hexnode::CertificateDb> db;
    if (std::filesystem::exists(db_path)) db = std::make_unique<hexnode::CertificateDb>(db_path, hexnode::DbAccess::read_only);
    const auto t0 = std::chrono::steady_clock::now();
    const auto rows = hexnode::measure_table1(db.get(), meshes);
    const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("%-11s %-10s %6s %8s %6s %6s %9s %9s %11s\n", "row", "mesh", "hexes", "min SJ", "steps", "evals", "seconds", "s/eval", "x baseline");
    double opt = 0;
    for (const auto& r : rows) {
        if (!r.measured) {
            std::printf("%-11s skipped: %s\n", r.name.c_str(), r.missing.c_str());
            continue;
        }
        for (int which = 0; which < 2; ++which) {
            const auto& o = which ? r.decomposed : r.original;
            const long hexes = which ? r.hexes_decomposed : r.hexes;
            const double per = o.evaluations ? o.seconds / o.evaluations : 0;
            std::printf("%-11s %-10s %6ld %8.4f %6d %6ld %9.3f %9.2e %11.1f\n", which ? "" : r.name.c_str(), which ? "decomposed" : "original",
                        hexes, o.after, o.steps, o.evaluations, o.seconds, per, o.baseline_seconds > 0 ? o.seconds / o.baseline_seconds : 0.0);
            opt += o.seconds;
        }
    }
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    std::printf("optimiser %.1f s of %.1f s in all (the rest: local meshes, decompositions); peak RSS %.1f MB\n", opt, total, u.ru_maxrss / 1024.0);
    return 0;
}
