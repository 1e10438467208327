// certificate_stream.h - the theorem run's certificates: one compact record
// per node type, checked by `hexnode-verify --theorem` without any search.
//
// The format is specified with its checker, in verify/README.md ("The
// stream format"): zstd frames (Debian's libzstd: the records compress
// about 4x, frames concatenate, and each frame carries a content checksum,
// so damage is detected before any record is believed); per chunk of the
// run (prover.h) one or more frames, holding a header ('H', k, K, N, M), one record per
// type in the generator's order ('T', the type's canonical code in 6n - 10
// bytes, its kind, and a split's cycle in the code's labels), and an end
// ('E', the record count). Where the least code came from a clockwise
// root, the record is the mirror image of the generated map, the same
// type. The compact code is 6n - 10 bytes (a planar code is 7n - 11), and
// its small, repetitive entries compress better.
//
// The third format ('B' headers) partitions the records into m buckets by
// a hash of the record's code (record_bucket: the verifier's code_hash), so
// that two records of one type always share a bucket and each bucket can be
// verified alone (hexnode-verify --theorem ... --bucket b/m). Its header
// adds the bucket, m and the run's identifier.
//
// A chunk's records are compressed into frames of at most
// frame_bytes(m) bytes per bucket as they come, each frame appended to the
// bucket's "<bucket file>.chunk-<k>.tmp-<pid>" (the bucket file: the
// stream itself, or "<stream>.bucket-<b>"), which commit() renames into
// place. For the stream "-" the frames are kept in memory (a chunk's share
// of the stream, about 14-22 bytes a type) and commit() writes them to
// standard output under a lock, whole chunks one after another. A finished
// part concatenates its chunk files, in chunk order, into the bucket files
// and removes them.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "generator.h"
#include "triangulation.h"

namespace hexnode {

/// How a run's records are laid out: buckets = 0 is the second format ('H'
/// headers, one file), 1..kMaxBuckets the third ('B', one file per bucket,
/// the run's identifier in every header); `only` >= 0 keeps bucket `only`
/// alone (the others' records are dropped: a run that writes one bucket to
/// a pipe).
struct StreamLayout {
    int buckets = 0;
    int only = -1;
    uint64_t run_id = 0;
};
inline constexpr int kMaxBuckets = 4096;

/// The records of one chunk k of the stream at `path` (certificate_chunk_path
/// files, or "-"), compressed as they come (zstd level 3, frames with
/// content checksums), put in place by commit(); destroyed without it, it
/// removes its temporary files. Throws InputError for a bad header (N
/// outside 4..255, M outside 4..N, k outside 0..chunks-1, a layout outside
/// its ranges) and when a file cannot be written (naming it). Memory: up to
/// frame_bytes(m) per bucket, and for "-" the chunk's compressed records.
/// Cost per record O(n), plus the compression.
class CertificateStream {
public:
    CertificateStream(const std::string& path, int chunk, int chunks, int max_n, int min_n, const StreamLayout& layout = {});
    ~CertificateStream();
    CertificateStream(const CertificateStream&) = delete;
    CertificateStream& operator=(const CertificateStream&) = delete;

    /// The record kinds (verify/README.md, "The stream format").
    static constexpr int kLeaf = 0, kSplit = 1, kDatabase = 2;

    /// A record of t (n <= kGeneratorMaxN, else std::logic_error) in its
    /// canonical labelling, with the cycle (kSplit only; t's labels, written
    /// relabelled). Cost as record(GeneratedMap), plus O(n + E) to copy t.
    void leaf(const Triangulation& t) { record(t, kLeaf, {}); }
    void split(const Triangulation& t, const std::vector<int>& cycle) { record(t, kSplit, cycle); }
    void database(const Triangulation& t) { record(t, kDatabase, {}); }
    /// The record of a generated map m (n <= 64), of `kind`, with the cycle
    /// (kSplit only; m's labels, written relabelled): m's
    /// canonical code (canonical_record_code) and the cycle go into the
    /// frame. Cost O(n + E) per root of least key tried (1.2 on average at
    /// n = 15), plus the compression.
    void record(const GeneratedMap& m, int kind, const std::vector<int>& cycle);
    /// Write each bucket's chunk end, finish its frames and write them out
    /// (files renamed into place; "-": standard output, one chunk whole).
    void commit();
    long records() const { return records_; }

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    long records_ = 0;
    void record(const Triangulation& t, int kind, const std::vector<int>& cycle);
};

/// The length of a record's code for n vertices: 6n - 10 bytes (n, then
/// the darts less the n - 1 first entries, and n list ends).
constexpr size_t record_code_size(int n) { return static_cast<size_t>(6 * n - 10); }

/// The record's code of m, in its canonical labelling (verify/README.md):
/// writes exactly record_code_size(m.n) bytes at out, and
/// label[v] = the new label of m's vertex v (0-based). Precondition: m is
/// a sphere triangulation (the generator's); throws std::logic_error for
/// n outside 4..kGeneratorMaxN. Cost O(n + E) per root of least key (1.2
/// on average at n = 15, about 300 ns in all); every root's code is built
/// only while it is not larger than the least so far.
void canonical_record_code(const GeneratedMap& m, char* out, uint8_t* label);

/// The bucket (0..m-1) of a record's code: the verifier's code_hash of its
/// bytes (verify/README.md, "The stream format") modulo m, computed here on
/// its own (the library does not link the verifier; tests/certificate_stream.cpp
/// checks that the two agree). Precondition m >= 1. Cost O(size).
int record_bucket(const char* code, size_t size, int m);

/// The uncompressed bytes per frame of each bucket: 1 MB for m = 1, less
/// for more buckets (32 MB in all), at least 16 KB.
size_t frame_bytes(int buckets);

/// The file of chunk k of the stream (or bucket file) at `path`: "<path>.chunk-<k>".
std::string certificate_chunk_path(const std::string& path, int chunk);
/// The file of bucket b of the stream at `path`: "<path>.bucket-<b>".
std::string certificate_bucket_path(const std::string& path, int bucket);
/// The files the layout writes for `path`: the stream itself (buckets = 0),
/// or the bucket files (every bucket, or `only`'s).
std::vector<std::string> certificate_files(const std::string& path, const StreamLayout& layout);

/// Concatenate the chunk files `chunks` (in the order given) of each of
/// `files` into that file, atomically, removing each chunk file once it is
/// copied (the disk holds the stream once). Throws InputError naming a
/// missing chunk file (checked first: nothing is then written or removed)
/// or a failed write (the file being assembled is then removed, and with
/// the chunk files already copied into it: the checkpoint runs those chunks
/// again).
void assemble_certificate_stream(const std::vector<std::string>& files, const std::vector<int>& chunks);

}  // namespace hexnode
