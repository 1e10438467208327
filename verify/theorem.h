// theorem.h - the verifier's check of a theorem run's certificate stream
// (the format: src/certify/certificate_stream.h; written by `hexnode prove
// --certificates`). Part of the trusted base: it reads the records, checks
// each against its own sphere code (sphere.h), and searches nothing.
#pragma once

#include <cstdint>
#include <set>
#include <string>
#include <vector>

namespace verify {

struct TheoremReport {
    int max_n = 0, min_n = 0, chunks = 0;
    long records = 0, leaves = 0, splits = 0, database = 0;
    std::vector<long> per_n;           ///< records per n (index n)
    std::vector<std::string> failures;
    long compressed_bytes = 0;
    double seconds = 0;
};

/// Check the stream, given as one or more files (the parts of a run, in any
/// order), against `certified`: the canonical codes (canonical_code, as
/// bytes) of the database's leaf and certified types, whose certificates
/// the caller has verified. Establishes, or adds a failure naming the file,
/// the chunk and the record:
///   - every file is a sequence of intact zstd frames (content checksums),
///     each one chunk: header, type records, an end with the record count;
///   - all frames share K, N and M, with M = 4, and every chunk 0..K-1
///     occurs exactly once;
///   - each record is a sphere triangulation with minimum degree 3 and
///     M <= n <= N; a leaf is a curve or the octahedron; a split's cycle is
///     a simple cycle with at least two vertices on each side, so that both
///     children (each a side coned off by a new apex: sphere triangulations
///     with minimum degree 3, theorem.cpp says why) have fewer vertices; a
///     database record's canonical code is in `certified`;
///   - no type occurs twice (a 64-bit hash of each canonical code; equal
///     hashes are reported as a duplicate: a false alarm is possible, a
///     missed duplicate is not);
///   - the records per n are OEIS A000109's for every n = 4..N.
/// Together: every node type with n <= N is a leaf, certified in the
/// database, or splits into smaller types, which by induction decompose.
/// Cost: per record one canonical code (O(n^2) per root, roots at the
/// vertices of least degree) and one side count (O(n + E)), on `threads` workers (>= 1) while this thread reads; memory
/// 8 bytes per record (the hashes), plus 4 batches of 4096 records per worker.
TheoremReport check_theorem(const std::vector<std::string>& files, const std::set<std::string>& certified, size_t max_failures, int threads);


}  // namespace verify
