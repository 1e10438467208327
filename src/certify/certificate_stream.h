// certificate_stream.h - the theorem run's certificates: one compact record
// per node type, checked by `hexnode-verify --theorem` without any search.
//
// The format is specified with its checker, in verify/README.md ("The
// stream format"): zstd frames (Debian's libzstd: the records compress
// about 4x, frames concatenate, and each frame carries a content checksum,
// so damage is detected before any record is believed), one per chunk of
// the run (prover.h); in each a header ('H', k, K, N, M), one record per
// type in the generator's order ('T', the type's canonical code in 6n - 10
// bytes, its kind, and a split's cycle in the code's labels), and an end
// ('E', the record count). Where the least code came from a clockwise
// root, the record is the mirror image of the generated map, the same
// type. The compact code is 6n - 10 bytes (a planar code is 7n - 11), and
// its small, repetitive entries compress better.
//
// A chunk's frame is written to "<stream>.chunk-<k>" (atomically) when the
// chunk completes; a finished part concatenates them, in chunk order, into
// the stream and removes them.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "generator.h"
#include "triangulation.h"

namespace hexnode {

/// The records of one chunk, compressed as they come (zstd level 3, with a
/// content checksum) into "<path>.tmp-<pid>", renamed to path by commit().
/// Throws InputError when the file cannot be written (naming it). Cost per
/// record O(n), plus the compression.
class CertificateStream {
public:
    CertificateStream(const std::string& path, int chunk, int chunks, int max_n, int min_n);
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
    /// Write the chunk end, finish the frame, rename into place.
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

/// The file of chunk k of the stream at `path`: "<path>.chunk-<k>".
std::string certificate_chunk_path(const std::string& path, int chunk);

/// Concatenate the chunk files `chunks` (in the order given) into `path`,
/// atomically, then remove them. Throws InputError naming a missing or
/// unreadable chunk file (nothing is then written or removed).
void assemble_certificate_stream(const std::string& path, const std::vector<int>& chunks);

}  // namespace hexnode
