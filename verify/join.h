// join.h - the last step of a bucketed theorem check: the buckets' reports
// (hexnode-verify --theorem ... --bucket b/m --json, one per bucket) add up
// to the theorem. Part of the trusted base: it reads only those reports.
#pragma once

#include <string>
#include <vector>

namespace verify {

struct JoinReport {
    int max_n = 0, buckets = 0, chunks = 0;
    std::string run_id, database_sha256;
    long types = 0, leaves = 0, splits = 0, database = 0, collisions = 0;
    std::vector<long> per_n;        ///< summed over the buckets (index n)
    double cpu_seconds = 0;         ///< summed
    long peak_memory_bytes = 0;     ///< the largest bucket's
    long compressed_bytes = 0;      ///< the buckets' files, summed
    std::vector<std::string> failures;
};

/// Join the bucket reports at `paths` (any order). Establishes, or adds a
/// failure naming the report:
///   - every report says its bucket was verified (no failures);
///   - all are of one prove run (run id), with the same N, K, m and
///     database (its SHA-256), and checked one bucket each;
///   - every bucket 0..m-1 occurs exactly once;
///   - the types per n, summed over the buckets, are OEIS A000109's for
///     every n = 4..N.
/// Each bucket's report established that its records are valid, belong in
/// it, and are distinct, and that every chunk of the run is there; since
/// a type's records can only fall into one bucket, the sums are distinct
/// types: together the theorem for n <= N. Throws std::runtime_error naming
/// a report that cannot be read or is not a bucket report (the caller's
/// exit code 2). Cost: reading the reports.
JoinReport join_bucket_reports(const std::vector<std::string>& paths);

}  // namespace verify
