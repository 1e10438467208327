// certificate_stream.h - the theorem run's certificates: one compact record
// per node type, checked by `hexnode-verify --theorem` without any search.
//
// The stream is the concatenation of zstd frames (Debian's libzstd: the
// records compress about 4x, frames concatenate, and each frame carries a
// content checksum, so damage is detected before any record is believed),
// one frame per chunk of the run (prover.h). Decompressed, a frame is
//
//   offset  bytes  field
//   0       1      'H' (0x48): chunk header (the second stream format; the
//                  first, whose header was 'C', stored the generator's
//                  labelling, and the verifier refuses it by name)
//   1       4      chunk k, little-endian           0 <= k < K
//   5       4      chunks K, little-endian
//   9       1      N (max vertices)   10  1  M (min vertices)
//   then per type, in the generator's order:
//   0       1      'T' (0x54)
//   1       1      L, the code's length (6n - 10 bytes)
//   2       L      the type's code (below): n, then each vertex's list
//   2+L     1      kind: 0 leaf (a curve or the octahedron),
//                        1 split (both children have fewer vertices),
//                        2 certified in the database (a base type, whose
//                          degrees are all <= 5, or an exception)
//   3+L     1      kind 1 only: k, the cycle's length
//   4+L     k      kind 1 only: the cycle, 0-based vertex labels of the
//                  code, in order (either direction)
//   last:
//   0       1      'E' (0x45): chunk end
//   1       8      the number of type records in the frame, little-endian
//
// The type's code. A root is a dart v->w with an orientation; its key is
// the degrees of v's neighbours read from w in that orientation; the roots
// that count are those at vertices of least degree with the least key. A
// root's breadth-first code numbers the vertices 1, 2, ... as first met and
// lists each vertex's neighbours, from the dart by which it was met, in the
// root's orientation, each list ended by 0. The canonical code is the least
// code over the roots that count (verify/sphere.h, canonical_code, the same
// rule), and the record is that code, labels 0-based, written compactly:
// each list without its first entry (the vertex it was met from; vertex 0's
// list whole), an earlier vertex w as seen - w (seen: the vertices labelled
// so far, 1 <= seen - w <= seen), a vertex met for the first time as 0 (it
// takes label seen), each list ended by 255. The tetrahedron:
//
//   canonical code   2 3 4 0 | 1 4 3 0 | 1 2 4 0 | 1 3 2 0
//   record           4 | 0 0 0 255 | 1 2 255 | 3 1 255 | 2 3 255
//
// (the new vertices are 1, 2, 3 in vertex 0's list; then seen = 4, and in
// vertex 1's list after 0, label 3 is 4 - 3 = 1 and label 2 is 2.) Where
// the least code came from a clockwise root, the record is the mirror image
// of the generated map, the same type. So a record's bytes are a function
// of its type alone; its labelling is breadth-first by construction (the
// new vertices take the next labels, each list starts where its vertex was
// met), so the verifier only tries the other roots of least key, each as
// far as it agrees with the record, and hashes the bytes for its duplicate
// check. The compact form is 6n - 10 bytes (a planar code is 7n - 11), and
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

    /// The record kinds (the table above).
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

/// The record's code of m, in its canonical labelling (the table above):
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
