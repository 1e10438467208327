// cost_estimate.h - what a theorem run of the bucketed pipeline
// (enumerate/cluster/) will cost at a given N, from two runs measured on
// this machine.
//
// Each stage's cost per type grows with n (longer records, more roots, more
// cycles): it is fitted, not assumed constant. From runs at N_a < N_b
// (normally 16 and 17) the cost per type of the top layer n = N_b is
// (X_b - X_a) / (T_b - T_a), that of n = N_a is taken as X_a / T_a (its
// lower layers, 14% of the types at N_a = 16, are cheaper: the growth comes
// out a little high, so the estimate errs high), and their ratio g is the
// growth per n: layer n costs A000109(n) c_b g^(n - N_b). Memory is not
// fitted but computed as the programs allocate it: a bucket's verifier holds
// 8 bytes per hash of its share of A000109 (the capacity it reserves) plus
// what the measured bucket held besides; a prove part holds its measured
// peak, less the frames its threads filled (one per bucket), plus those of
// the estimated run. (A piped part also holds a chunk's share of the stream
// per thread: not estimated.)
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace hexnode {

/// One measured pipeline run: a folder of enumerate/cluster/prove-parallel.sh
/// (its prove.json: the merged prove report with cpu_seconds and
/// peak_memory_bytes; its verify.json: hexnode-verify --join --json).
struct MeasuredRun {
    std::string folder;
    int max_n = 0, chunks = 0, buckets = 0, threads = 1;
    double types = 0, prove_cpu = 0, verify_cpu = 0, bytes = 0;
    double prove_peak = 0, verify_peak = 0;
};

/// Read a measured run from `folder`. Throws InputError naming the file and
/// the field when a report is missing, unverified or lacks its costs.
MeasuredRun read_measured_run(const std::string& folder);

struct EstimateOptions {
    int max_n = 18;     ///< N, 5..20 (above the larger measured N)
    int buckets = 16;   ///< m, 1..4096
    int parts = 1;      ///< prove parts, 1..100000
    int chunks = 0;     ///< K (0: as the cluster scripts choose it)
    int threads = 1;    ///< threads per prove part (chunk buffers are per thread)
    int cores = 2;      ///< for the wall-clock hours
};

/// The estimate as JSON: {max_vertices, types, buckets, parts, chunks,
/// growth: {prove, verify, bytes} (g per n), stages: [{stage (prove,
/// verify, join), cpu_hours, wall_hours (on `cores`), processes,
/// peak_memory_bytes (per process), bytes (written, or read)}], stream:
/// {bytes, bytes_per_part, bytes_per_bucket_file}, measured: [folders]}.
/// Throws InputError when the runs are not two different N below max_n, or
/// an option is out of range. Cost O(N).
nlohmann::json estimate_theorem_cost(const MeasuredRun& a, const MeasuredRun& b, const EstimateOptions& o);

}  // namespace hexnode
