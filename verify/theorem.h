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

/// What a check reads and how: the whole stream, or (bucket >= 0) bucket
/// `bucket` of a stream in `buckets` buckets, each verified alone.
struct TheoremOptions {
    int bucket = -1, buckets = 0;
    /// The most bytes the check may hold (0: no bound): its hashes, its
    /// batches and a fixed allowance (kFixedMemory, kThreadMemory per
    /// worker). A stream that would need more is refused before it is read,
    /// or fails when it turns out to.
    size_t memory = 0;
    /// The bits of each 64-bit hash that the duplicate check compares (the
    /// top ones); fewer than 64 only to test the resolution of collisions.
    int hash_bits = 64;
    size_t max_failures = 20;
    int threads = 1;
    /// Compute each file's SHA-256 (FileDigest::sha256; about 6% of the
    /// CPU time at n = 15): for the --json report, which publishes them.
    bool digests = true;
};
/// The memory the check holds besides its hashes (the database's codes, zstd,
/// the reader) and per worker (its batches): tests/certificate_stream.cpp
/// measures the peak against the bound.
inline constexpr size_t kFixedMemory = size_t{48} << 20, kThreadMemory = size_t{4} << 20;

/// A file as read: its path ("-": standard input), its bytes and their SHA-256.
struct FileDigest {
    std::string path;
    long bytes = 0;
    std::string sha256;
};

struct TheoremReport {
    char format = 0;                   ///< 'H' (no buckets) or 'B'
    int bucket = -1, buckets = 0;      ///< the headers' (bucket: the one checked, with TheoremOptions::bucket)
    uint64_t run_id = 0;               ///< the headers' ('B')
    long collisions = 0;               ///< equal hashes of distinct codes, resolved by comparing the codes
    size_t memory_bound = 0;           ///< TheoremOptions::memory
    std::vector<FileDigest> files;
    int max_n = 0, min_n = 0, chunks = 0;
    long records = 0, leaves = 0, splits = 0, database = 0;
    std::vector<long> per_n;           ///< records per n (index n)
    std::vector<std::string> failures;
    long compressed_bytes = 0;
    double seconds = 0;
};

/// Check the stream, given as one or more files (the parts of a run, in any
/// order; "-" is standard input), against `certified`: the canonical codes
/// (canonical_code, as bytes) of the database's leaf and certified types,
/// whose certificates the caller has verified. Establishes, or adds a
/// failure naming the file, the chunk and the record:
///   - every file is a sequence of intact zstd frames (content checksums)
///     holding chunks: header, type records, an end with the record count;
///   - all headers have one format ('H', or 'B' with buckets) and share K,
///     N and M, with M = 4, and (format 'B') m and the run id; every chunk
///     0..K-1 of every bucket checked (all m, or options.bucket) occurs
///     exactly once;
///   - each record is a sphere triangulation with minimum degree 3 and
///     M <= n <= N; a leaf is a curve or the octahedron; a split's cycle is
///     a simple cycle with at least two vertices on each side, so that both
///     children (each a side coned off by a new apex: sphere triangulations
///     with minimum degree 3, theorem.cpp says why) have fewer vertices; a
///     database record's canonical code is in `certified`; format 'B': the
///     record belongs in its header's bucket (code_hash % m);
///   - no type occurs twice: records with equal 64-bit hashes of their
///     canonical codes are read again and their codes compared, so that a
///     collision is resolved, not reported (a stream read from standard
///     input cannot be read again: equal hashes there fail, saying so);
///   - without options.bucket: the records per n are OEIS A000109's for
///     every n = 4..N (with it, `hexnode-verify --join` adds the buckets'
///     counts up).
/// Together: every node type with n <= N is a leaf, certified in the
/// database, or splits into smaller types, which by induction decompose.
/// Cost: per record one canonical code (O(n^2) per root, roots at the
/// vertices of least degree) and one side count (O(n + E)), on
/// options.threads workers (>= 1) while this thread reads; memory 8 bytes
/// per record (the hashes; with a bucket, of its records only), plus 4
/// batches of 4096 records per worker, and at most options.memory.
TheoremReport check_theorem(const std::vector<std::string>& files, const std::set<std::string>& certified, const TheoremOptions& options);

/// A run id as the prover prints it: 16 lower-case hex digits.
std::string run_id_text(uint64_t id);

}  // namespace verify
