// prover.h - the theorem run: every node type up to a bound is decomposable.
//
// Induction on n. A type is settled when it is a leaf (curve, regular), a
// base type (all degrees <= 5: the eleven types certified in the database),
// or has a split whose children both have fewer vertices (settled by the
// induction, since every smaller type is covered): Proposition 1's
// construction first, then any shrinking split. Every split used is
// re-checked (a simple cycle with two or more vertices on each side, so both
// children are valid and smaller) before it counts.
// The rest are exceptions, resolved afterwards by an exact decomposition
// search (minimal_tree.h).
//
// Work is cut into K chunks (parts of the enumeration); a run takes the
// chunks of its --part, processes them on its threads, and checkpoints each
// completed chunk, so an interrupted run resumes from its last completed
// chunk and part files can be merged.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "option_range.h"
#include "triangulation.h"
#include "vocabulary.h"

namespace hexnode {

/// The verdict on one type. rule is one of leaf, base, prop1, shrinking or
/// exception (vocabulary.h); prop1 says what Proposition 1's construction did.
struct ProveVerdict {
    Rule rule = Rule::exception;
    std::vector<int> cycle;     ///< the split used (prop1, shrinking)
    Prop1Status prop1 = Prop1Status::not_applicable;
};

/// Decide one type (rules above, in order). The split is re-checked (a
/// simple cycle of t with two or more vertices on each side, which makes
/// both children valid and smaller: prover.cpp, recheck); a failed re-check
/// throws std::logic_error (a bug, never an exception of the theorem).
/// Cost: Proposition 1 is O(n deg^2 E); the shrinking search enumerates
/// cycles until one works.
ProveVerdict prove_one(const Triangulation& t);

struct GeneratedMap;

/// prove_one for the types the theorem run meets most, decided on the
/// generator's map (generator.h) without building a triangulation: leaves
/// and base types by their degrees, and Proposition 1's shrinking cycle (the
/// same cycle as on the triangulation: proposition1_shrinking), re-checked
/// on the map. Returns false for the rest (Proposition 1 without a
/// shrinking cycle), which prove_one decides; true sets v exactly as
/// v = prove_one(m.to_triangulation()) would. A failed re-check throws
/// std::logic_error. No allocation once v.cycle has capacity n. Cost: that
/// of Proposition 1, on bit masks.
bool prove_fast(const GeneratedMap& m, ProveVerdict& v);

/// The accepted ranges of ProveOptions' numbers: prove() throws InputError
/// naming the field outside them (option_range.h); min_n lies in 4..max_n.
inline constexpr OptionRange<int> kProveMaxN{"ProveOptions::max_n", 4, 20};
inline constexpr OptionRange<int> kProveChunks{"ProveOptions::chunks", 1, 100000};

struct ProveOptions {
    int max_n = 12, min_n = 4;
    int chunks = 64;            ///< K, the number of chunks of the whole run
    int part = 0, parts = 1;    ///< this run takes chunks k with k % parts == part
    int threads = 1;
    int slack = 2;              ///< exception search universe: n + slack vertices
    int max_splits = 12;        ///< exception search budget
    std::string checkpoint;     ///< JSON file of completed chunks ("" = none)
    /// The certificate stream (certificate_stream.h) of this part ("" =
    /// none): each chunk's frame goes to "<path>.chunk-<k>" when it
    /// completes, and the part's frames are assembled into path at the end.
    /// A chunk in the checkpoint whose frame file is missing is run again.
    /// "-": standard output, each chunk whole when it completes (no
    /// checkpoint: a pipe cannot resume).
    std::string certificates;
    /// The stream's layout (certificate_stream.h): buckets = 0 the second
    /// format; 1..kMaxBuckets one file per bucket ("<path>.bucket-<b>", or
    /// only bucket `only_bucket` when >= 0).
    int buckets = 0, only_bucket = -1;
    /// The run's identifier, written into every bucketed header, so that the
    /// verifier can tell the buckets of one run from another's: every part
    /// of a run must be given the same. 0 = the checkpoint's, or else a
    /// random one.
    uint64_t run_id = 0;
    std::function<void(const std::string&)> progress;
};

/// Run (or resume) the chunks of this part and return the report as JSON:
/// {max_vertices, min_vertices, chunks, part, rows: [{n, total, leaf, base,
/// prop1, shrinking, exceptions, unresolved, prop1_no_path,
/// prop1_not_shrinking, seconds}] (seconds: the time charged to the types
/// of that n, each from the previous type's end to its own, generation
/// included), exceptions: [{key, signature, n,
/// resolved, splits, recipe}], chunks_done: [k...]}; with certificates
/// also certificates: {path, types, records (unless only_bucket), buckets,
/// only_bucket, run_id (16 hex digits, with buckets), files: [{path,
/// bytes}], bytes, bytes_per_type} (bytes null
/// for a stream that is not a regular file). Throws InputError for bad
/// options (a checkpoint with the stream "-", buckets outside
/// 0..kMaxBuckets, a run id that differs from the checkpoint's) or an
/// unreadable/mismatched checkpoint.
nlohmann::json prove(const ProveOptions& o);

/// The induction's base: the database at db_path must hold all 11 base
/// types (every degree <= 5), each a leaf or certified. Throws InputError
/// naming the database and what is missing. Cost: one read of every type.
void check_base_types(const std::string& db_path);

/// A run id as 16 lower-case hex digits; parse_run_id reads them back
/// (InputError naming `where` unless exactly 16 hex digits, not all zero);
/// random_run_id draws one from std::random_device (never 0).
std::string format_run_id(uint64_t id);
uint64_t parse_run_id(const std::string& text, const std::string& where);
uint64_t random_run_id();

/// Sum part reports of one run; throws InputError unless they share N, M, K
/// and cover every chunk exactly once.
nlohmann::json merge_prove_reports(const std::vector<nlohmann::json>& parts);

/// The checksum stored in each chunk record ("checksum": 16 hex digits,
/// FNV-1a over the record without it and the run's N, M, chunks, slack,
/// split budget and the generator's split level, which decides what a chunk
/// holds). Checkpoints and parts whose records do not match are
/// refused; a forged checksum still meets the A000109 check of the totals.
std::string prove_chunk_checksum(const nlohmann::json& chunk, const ProveOptions& o);

}  // namespace hexnode
