#include "certificate_stream.h"

#include <unistd.h>
#include <zstd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <stdexcept>

#include "atomic_file.h"
#include "error.h"

namespace hexnode {

namespace {

void put_le(std::string& s, uint64_t x, int bytes) {
    for (int i = 0; i < bytes; ++i) s.push_back(static_cast<char>((x >> (8 * i)) & 0xff));
}

/// Standard output carries whole chunks, one writer at a time.
std::mutex stdout_lock;

}  // namespace

/// One bucket of the chunk: its records not yet compressed (`pending`), and
/// its finished frames: appended to its temporary file as they come (a
/// file's stream), or kept in `frames` until commit (standard output).
struct BucketBuffer {
    std::string pending, frames, file, temp;  // file: its chunk file ("" for "-"); temp: "<file>.tmp-<pid>"
    bool started = false;                     // temp exists
    long records = 0;
};

struct CertificateStream::Impl {
    std::string path;
    StreamLayout layout;
    int chunk = 0;
    size_t frame = 0;                  // frame_bytes(m)
    std::vector<BucketBuffer> buckets;  // one per bucket written (one for 'H' or `only`)
    ZSTD_CCtx* cctx = nullptr;
    bool committed = false;
    Impl() {
        cctx = ZSTD_createCCtx();
        if (!cctx) throw std::bad_alloc();
        ZSTD_CCtx_setParameter(cctx, ZSTD_c_compressionLevel, 3);
        ZSTD_CCtx_setParameter(cctx, ZSTD_c_checksumFlag, 1);
    }
    ~Impl() {
        ZSTD_freeCCtx(cctx);
        // An exception (or an interrupt that unwinds): no partial chunk file
        // is left. A signal that ends the process leaves the temporary files
        // to the next run's remove_stale_temporaries.
        if (!committed)
            for (auto& bb : buckets)
                if (bb.started) std::remove(bb.temp.c_str());
    }
    /// The buffer of bucket b, or null when the layout drops it.
    BucketBuffer* buffer(int b) {
        if (layout.only >= 0) return b == layout.only ? &buckets[0] : nullptr;
        return &buckets[static_cast<size_t>(b)];
    }
    /// Compress `pending` into one whole frame, appended to the bucket's
    /// temporary file (opened for each frame: one descriptor at a time
    /// whatever m is), or to `frames` for standard output.
    void compress(BucketBuffer& bb) {
        if (bb.pending.empty()) return;
        thread_local std::string out;  // one frame's room, kept from frame to frame
        std::string& into = bb.file.empty() ? bb.frames : out;
        const size_t at = bb.file.empty() ? into.size() : 0;
        into.resize(at + ZSTD_compressBound(bb.pending.size()));
        const size_t k = ZSTD_compress2(cctx, into.data() + at, into.size() - at, bb.pending.data(), bb.pending.size());
        if (ZSTD_isError(k)) throw InputError(std::string("zstd: ") + ZSTD_getErrorName(k));
        into.resize(at + k);
        bb.pending.clear();
        if (bb.file.empty()) return;
        std::FILE* f = std::fopen(bb.temp.c_str(), bb.started ? "ab" : "wb");
        bb.started = bb.started || f != nullptr;
        const bool ok = f && std::fwrite(out.data(), 1, k, f) == k;
        if (!f || std::fclose(f) != 0 || !ok)
            throw InputError("certificate stream: cannot write " + bb.temp + " (" + std::strerror(errno) + ")");
    }
};

CertificateStream::CertificateStream(const std::string& path, int chunk, int chunks, int max_n, int min_n, const StreamLayout& layout)
    : impl_(std::make_unique<Impl>()) {
    if (max_n < 4 || max_n > 255 || min_n < 4 || min_n > max_n || chunk < 0 || chunk >= chunks)
        throw InputError("certificate stream " + path + ": bad chunk header");
    if (layout.buckets < 0 || layout.buckets > kMaxBuckets || layout.only < -1 || layout.only >= std::max(1, layout.buckets) ||
        (layout.buckets == 0 && layout.only > 0))
        throw InputError("certificate stream " + path + ": buckets = " + std::to_string(layout.buckets) + ", only = " +
                         std::to_string(layout.only) + " (expected 0..." + std::to_string(kMaxBuckets) + " buckets and one of them)");
    Impl& I = *impl_;
    I.path = path, I.layout = layout, I.chunk = chunk, I.frame = frame_bytes(std::max(1, layout.buckets));
    const int m = std::max(1, layout.buckets);
    I.buckets.resize(layout.only >= 0 ? 1 : static_cast<size_t>(m));
    if (path != "-") {
        const auto files = certificate_files(path, layout);
        for (size_t i = 0; i < files.size(); ++i) {
            BucketBuffer& bb = I.buckets[i];
            bb.file = certificate_chunk_path(files[i], chunk);
            remove_stale_temporaries(bb.file);
            bb.temp = bb.file + ".tmp-" + std::to_string(getpid());
        }
    }
    for (int b = 0; b < m; ++b) {
        BucketBuffer* bb = I.buffer(b);
        if (!bb) continue;
        std::string& p = bb->pending;
        p.push_back(layout.buckets == 0 ? 'H' : 'B');
        put_le(p, static_cast<uint64_t>(chunk), 4);
        put_le(p, static_cast<uint64_t>(chunks), 4);
        p.push_back(static_cast<char>(max_n));
        p.push_back(static_cast<char>(min_n));
        if (layout.buckets > 0) {
            put_le(p, static_cast<uint64_t>(b), 4);
            put_le(p, static_cast<uint64_t>(layout.buckets), 4);
            put_le(p, layout.run_id, 8);
        }
    }
}

CertificateStream::~CertificateStream() = default;

namespace {

/// The index of v in w's list (m is a triangulation: v is listed there),
/// 16 entries at a time: the first match is v's entry, since the entries
/// past the list (stale bytes of the row) all come after it.
int index_in(const GeneratedMap& m, int w, int v) {
    using Bytes = uint8_t __attribute__((vector_size(16)));
    for (int base = 0; base < kGeneratorMaxN; base += 16) {
        Bytes row;
        std::memcpy(&row, m.adj[w] + base, 16);
        const Bytes eq = row == static_cast<uint8_t>(v);
        uint64_t half[2];
        std::memcpy(half, &eq, 16);
        if (half[0]) return base + (__builtin_ctzll(half[0]) >> 3);
        if (half[1]) return base + 8 + (__builtin_ctzll(half[1]) >> 3);
    }
    throw std::logic_error("canonical_record_code: " + std::to_string(v) + " is not listed at " + std::to_string(w));
}

/// The record's code of m (without its first byte, n) from root (v0, i0)
/// in direction Dir (+1 counter-clockwise), written straight in the
/// record's form (certificate_stream.h), into rec, with num[v] = v's
/// breadth-first number (1-based): built only while it is not larger than
/// `best` (null: no bound). Returns -1 smaller (or no best), 0 equal, 1
/// larger (then rec and num are partial).
///
/// Records compare as their canonical codes do, reversed: where two codes
/// agree so far, both have labelled the same `seen` vertices, and at the
/// next entry the record holds seen + 1 - x for the code's x (x = seen + 1,
/// a new vertex, gives 0) and 255 for its 0, so a larger record entry is a
/// smaller code entry. The dropped first entries (the vertex a list was
/// reached from) are equal wherever the codes before them are.
template <int Dir>
int bounded_record(const GeneratedMap& m, int v0, int i0, uint8_t* rec, uint8_t* num, const uint8_t* best) {
    uint8_t order[kGeneratorMaxN], start[kGeneratorMaxN];
    std::memset(num, 0, static_cast<size_t>(m.n));
    int seen = 1;
    order[0] = static_cast<uint8_t>(v0), start[0] = static_cast<uint8_t>(i0), num[v0] = 1;
    bool less = best == nullptr;
    size_t p = 0;
    for (int q = 0; q < seen; ++q) {
        const int v = order[q], d = m.deg[v];
        const uint8_t* row = m.adj[v];
        int j = start[q];
        auto step = [&j, d] {
            if constexpr (Dir > 0) j = j + 1 == d ? 0 : j + 1;
            else j = j == 0 ? d - 1 : j - 1;
        };
        int t = 0;
        if (q > 0) step(), t = 1;  // the entry it was reached from: not written
        for (; t < d; ++t, step()) {
            const int w = row[j];
            int e;
            if (!num[w]) {
                e = 0;
                order[seen] = static_cast<uint8_t>(w);
                start[seen] = static_cast<uint8_t>(index_in(m, w, v));
                num[w] = static_cast<uint8_t>(++seen);
            } else {
                e = seen + 1 - num[w];
            }
            rec[p] = static_cast<uint8_t>(e);
            if (!less && e != best[p]) {
                if (e < best[p]) return 1;
                less = true;
            }
            ++p;
        }
        rec[p] = 255;
        if (!less && best[p] != 255) less = true;  // this list ends first
        ++p;
    }
    return less ? -1 : 0;
}

}  // namespace

void canonical_record_code(const GeneratedMap& m, char* out, uint8_t* label) {
    const int n = m.n;
    if (n < 4 || n > kGeneratorMaxN) throw std::logic_error("canonical_record_code: n = " + std::to_string(n));
    int d = kGeneratorMaxN;
    for (int v = 0; v < n; ++v) d = std::min(d, static_cast<int>(m.deg[v]));
    const int keyed = d <= 8 ? d : 0;  // as the verifier keys roots (a sphere has d <= 5)
    // The roots of least key, found in one pass: (v, i, orientation) packed.
    uint32_t roots[2 * kGeneratorMaxN * kGeneratorMaxN];
    int count = 0;
    uint64_t least = ~uint64_t{0};
    for (int v = 0; v < n; ++v) {
        if (m.deg[v] != d) continue;
        uint8_t deg[8];
        for (int t = 0; t < keyed; ++t) deg[t] = m.deg[m.adj[v][t]];
        for (int i = 0; i < d; ++i) {
            uint64_t ccw = 0, cw = 0;
            for (int t = 0, j = i, jj = i; t < keyed; ++t, j = j + 1 == d ? 0 : j + 1, jj = jj == 0 ? d - 1 : jj - 1)
                ccw = ccw << 8 | deg[j], cw = cw << 8 | deg[jj];
            if (ccw < least) least = ccw, count = 0;
            if (ccw == least) roots[count++] = static_cast<uint32_t>(v << 16 | i << 8);
            if (cw < least) least = cw, count = 0;
            if (cw == least) roots[count++] = static_cast<uint32_t>(v << 16 | i << 8 | 1);
        }
    }
    // The least code over those roots, each built against the least so far.
    uint8_t rec[2][kGeneratorMaxN * 7], num[2][kGeneratorMaxN];
    int best = -1;
    for (int k = 0; k < count; ++k) {
        const uint32_t r = roots[k];
        const int cur = best == 0 ? 1 : 0, v = static_cast<int>(r >> 16), i = static_cast<int>(r >> 8 & 255);
        const uint8_t* bound = best < 0 ? nullptr : rec[best];
        if (((r & 1) ? bounded_record<-1>(m, v, i, rec[cur], num[cur], bound) : bounded_record<1>(m, v, i, rec[cur], num[cur], bound)) < 0)
            best = cur;
    }
    *out = static_cast<char>(n);
    std::memcpy(out + 1, rec[best], record_code_size(n) - 1);
    for (int v = 0; v < n; ++v) label[v] = static_cast<uint8_t>(num[best][v] - 1);
}

void CertificateStream::record(const GeneratedMap& m, int kind, const std::vector<int>& cycle) {
    Impl& I = *impl_;
    const size_t len = record_code_size(m.n);
    char code[kGeneratorMaxN * 7];
    uint8_t label[kGeneratorMaxN];
    canonical_record_code(m, code, label);
    ++records_;
    BucketBuffer* bb = I.buffer(I.layout.buckets == 0 ? 0 : record_bucket(code, len, I.layout.buckets));
    if (!bb) return;
    std::string& p = bb->pending;
    p.push_back('T');
    p.push_back(static_cast<char>(len));
    p.append(code, len);
    p.push_back(static_cast<char>(kind));
    if (kind == kSplit) {
        if (cycle.size() > 255) throw std::logic_error("certificate stream: a cycle longer than 255");
        p.push_back(static_cast<char>(cycle.size()));
        for (int v : cycle) p.push_back(static_cast<char>(label[v]));
    }
    ++bb->records;
    if (p.size() >= I.frame) I.compress(*bb);
}

void CertificateStream::record(const Triangulation& t, int kind, const std::vector<int>& cycle) {
    thread_local GeneratedMap m;  // 4 KB: kept, not on the stack
    m.assign(t);
    record(m, kind, cycle);
}

void CertificateStream::commit() {
    Impl& I = *impl_;
    const int m = std::max(1, I.layout.buckets);
    for (int b = 0; b < m; ++b) {
        BucketBuffer* bb = I.buffer(b);
        if (!bb) continue;
        bb->pending.push_back('E');
        put_le(bb->pending, static_cast<uint64_t>(bb->records), 8);
        I.compress(*bb);
    }
    if (I.path == "-") {
        std::lock_guard<std::mutex> lock(stdout_lock);
        for (auto& bb : I.buckets)
            if (std::fwrite(bb.frames.data(), 1, bb.frames.size(), stdout) != bb.frames.size())
                throw InputError("certificate stream: cannot write to standard output");
        if (std::fflush(stdout) != 0) throw InputError("certificate stream: cannot write to standard output");
        return;
    }
    for (auto& bb : I.buckets)
        if (std::rename(bb.temp.c_str(), bb.file.c_str()) != 0)
            throw InputError("certificate stream: cannot rename " + bb.temp + " to " + bb.file + " (" + std::strerror(errno) + ")");
    I.committed = true;
}

int record_bucket(const char* code, size_t size, int m) {
    // The verifier's code_hash (verify/sphere.cpp), by its definition in
    // verify/README.md: 8 bytes at a time, little-endian, the last word
    // padded with zeros, the length mixed in first; then a final mix.
    const auto* c = reinterpret_cast<const unsigned char*>(code);
    auto word = [&](size_t at, size_t len) {
        uint64_t w = 0;
        for (size_t j = 0; j < len; ++j) w |= uint64_t{c[at + j]} << (8 * j);
        return w;
    };
    uint64_t h = 1469598103934665603ull ^ size;
    size_t i = 0;
    for (; i + 8 <= size; i += 8) {
        h = (h ^ word(i, 8)) * 0x9e3779b97f4a7c15ull;
        h ^= h >> 29;
    }
    h = (h ^ word(i, size - i)) * 0x9e3779b97f4a7c15ull;
    h ^= h >> 33;
    h *= 0xff51afd7ed558ccdull;
    h ^= h >> 33;
    return static_cast<int>(h % static_cast<uint64_t>(m));
}

size_t frame_bytes(int buckets) { return std::clamp<size_t>((size_t{32} << 20) / static_cast<size_t>(std::max(1, buckets)), 16 << 10, 1 << 20); }

std::string certificate_chunk_path(const std::string& path, int chunk) { return path + ".chunk-" + std::to_string(chunk); }

std::string certificate_bucket_path(const std::string& path, int bucket) { return path + ".bucket-" + std::to_string(bucket); }

std::vector<std::string> certificate_files(const std::string& path, const StreamLayout& layout) {
    if (layout.buckets == 0) return {path};
    if (layout.only >= 0) return {certificate_bucket_path(path, layout.only)};
    std::vector<std::string> files;
    for (int b = 0; b < layout.buckets; ++b) files.push_back(certificate_bucket_path(path, b));
    return files;
}

void assemble_certificate_stream(const std::vector<std::string>& files, const std::vector<int>& chunks) {
    for (const auto& path : files)
        for (int k : chunks)
            if (!std::filesystem::is_regular_file(certificate_chunk_path(path, k)))
                throw InputError("certificate stream " + path + ": the file of chunk " + std::to_string(k) + " (" +
                                 certificate_chunk_path(path, k) + ") is missing");
    // Each chunk file is removed once it is copied, so that the disk holds
    // the stream once (and a chunk), not twice. Interrupted, the run loses
    // the file being assembled and the chunk files copied into it; the
    // checkpoint then finds those chunks' files missing and runs them again.
    std::vector<char> buf(1 << 20);
    for (const auto& path : files) {
        AtomicFile out(path, true);
        for (int k : chunks) {
            {
                std::ifstream in(certificate_chunk_path(path, k), std::ios::binary);
                if (!in) throw InputError("cannot read " + certificate_chunk_path(path, k));
                while (in) {
                    in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
                    out.stream().write(buf.data(), in.gcount());
                }
            }
            out.stream().flush();
            if (!out.stream()) throw InputError("certificate stream " + path + ": cannot write (disk full?)");
            std::filesystem::remove(certificate_chunk_path(path, k));
        }
        out.commit();
    }
}

}  // namespace hexnode
