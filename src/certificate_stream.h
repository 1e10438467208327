// certificate_stream.h - the theorem run's certificates: one compact record
// per node type, checked by `hexnode-verify --theorem` without any search.
//
// The stream is the concatenation of zstd frames (Debian's libzstd: the
// records compress about 4x, frames concatenate, and each frame carries a
// content checksum, so damage is detected before any record is believed),
// one frame per chunk of the run (prover.h). Decompressed, a frame is
//
//   offset  bytes  field
//   0       1      'C' (0x43): chunk header
//   1       4      chunk k, little-endian           0 <= k < K
//   5       4      chunks K, little-endian
//   9       1      N (max vertices)   10  1  M (min vertices)
//   then per type, in the generator's order:
//   0       1      'T' (0x54)
//   1       1      L, the planar code's length (7n - 11 bytes)
//   2       L      binary planar_code: n, then each vertex's neighbours
//                  clockwise, 1-based, each list ended by 0 (planar_code.h)
//   2+L     1      kind: 0 leaf (a curve or the octahedron),
//                        1 split (both children have fewer vertices),
//                        2 certified in the database (a base type, whose
//                          degrees are all <= 5, or an exception)
//   3+L     1      kind 1 only: k, the cycle's length
//   4+L     k      kind 1 only: the cycle, 0-based vertex labels of the
//                  planar code, in order (either direction)
//   last:
//   0       1      'E' (0x45): chunk end
//   1       8      the number of type records in the frame, little-endian
//
// A chunk's frame is written to "<stream>.chunk-<k>" (atomically) when the
// chunk completes; a finished part concatenates them, in chunk order, into
// the stream and removes them.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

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

    void leaf(const Triangulation& t) { record(t, kLeaf, {}); }
    void split(const Triangulation& t, const std::vector<int>& cycle) { record(t, kSplit, cycle); }
    void database(const Triangulation& t) { record(t, kDatabase, {}); }
    /// A record whose binary planar code (n <= 255: n, then each vertex's
    /// clockwise list, 1-based, 0-ended; GeneratedMap::write_planar_code)
    /// the caller writes in place: begin_record returns where to write
    /// exactly code_len bytes (<= 255; else std::logic_error), valid until
    /// end_record, which adds the kind and the cycle (kSplit only).
    char* begin_record(size_t code_len);
    void end_record(int kind, const std::vector<int>& cycle);
    /// Write the chunk end, finish the frame, rename into place.
    void commit();
    long records() const { return records_; }

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    long records_ = 0;
    void record(const Triangulation& t, int kind, const std::vector<int>& cycle);
};

/// The file of chunk k of the stream at `path`: "<path>.chunk-<k>".
std::string certificate_chunk_path(const std::string& path, int chunk);

/// Concatenate the chunk files `chunks` (in the order given) into `path`,
/// atomically, then remove them. Throws InputError naming a missing or
/// unreadable chunk file (nothing is then written or removed).
void assemble_certificate_stream(const std::string& path, const std::vector<int>& chunks);

}  // namespace hexnode
