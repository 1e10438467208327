#include "certificate_stream.h"

#include <algorithm>
#include <cstring>

#include <zstd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "atomic_file.h"
#include "error.h"

namespace hexnode {

struct CertificateStream::Impl {
    AtomicFile file;
    ZSTD_CCtx* cctx = nullptr;
    std::string pending;  // uncompressed bytes not yet handed to zstd
    std::string out;      // compressed output buffer
    explicit Impl(const std::string& path) : file(path, true) {
        cctx = ZSTD_createCCtx();
        if (!cctx) throw std::bad_alloc();
        ZSTD_CCtx_setParameter(cctx, ZSTD_c_compressionLevel, 3);
        ZSTD_CCtx_setParameter(cctx, ZSTD_c_checksumFlag, 1);
        // Compress on a zstd worker thread, while the caller goes on
        // deciding types (the same frame format; where the library was
        // built without threads this fails and compression stays inline).
        ZSTD_CCtx_setParameter(cctx, ZSTD_c_nbWorkers, 1);
        // Jobs of 512 KB (zstd's least), so that the worker starts well
        // before the chunk ends (a chunk is a few MB; the default job is 8).
        ZSTD_CCtx_setParameter(cctx, ZSTD_c_jobSize, 512 * 1024);
        out.resize(ZSTD_CStreamOutSize());
    }
    ~Impl() { ZSTD_freeCCtx(cctx); }
    /// Compress `pending` (and with end, finish the frame).
    void flush(bool end) {
        ZSTD_inBuffer in{pending.data(), pending.size(), 0};
        for (;;) {
            ZSTD_outBuffer o{out.data(), out.size(), 0};
            const size_t left = ZSTD_compressStream2(cctx, &o, &in, end ? ZSTD_e_end : ZSTD_e_continue);
            if (ZSTD_isError(left)) throw InputError(std::string("zstd: ") + ZSTD_getErrorName(left));
            file.stream().write(out.data(), static_cast<std::streamsize>(o.pos));
            if (end ? left == 0 : in.pos == in.size) break;
        }
        pending.clear();
    }
};

namespace {

void put_le(std::string& s, uint64_t x, int bytes) {
    for (int i = 0; i < bytes; ++i) s.push_back(static_cast<char>((x >> (8 * i)) & 0xff));
}

}  // namespace

CertificateStream::CertificateStream(const std::string& path, int chunk, int chunks, int max_n, int min_n)
    : impl_(std::make_unique<Impl>(path)) {
    if (max_n < 4 || max_n > 255 || min_n < 4 || min_n > max_n || chunk < 0 || chunk >= chunks)
        throw InputError("certificate stream " + path + ": bad chunk header");
    std::string& p = impl_->pending;
    p.push_back('H');
    put_le(p, static_cast<uint64_t>(chunk), 4);
    put_le(p, static_cast<uint64_t>(chunks), 4);
    p.push_back(static_cast<char>(max_n));
    p.push_back(static_cast<char>(min_n));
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
    std::string& p = impl_->pending;
    const size_t at = p.size(), len = record_code_size(m.n);
    uint8_t label[kGeneratorMaxN];
    p.resize(at + 2 + len);
    p[at] = 'T';
    p[at + 1] = static_cast<char>(len);
    canonical_record_code(m, p.data() + at + 2, label);
    p.push_back(static_cast<char>(kind));
    if (kind == kSplit) {
        if (cycle.size() > 255) throw std::logic_error("certificate stream: a cycle longer than 255");
        p.push_back(static_cast<char>(cycle.size()));
        for (int v : cycle) p.push_back(static_cast<char>(label[v]));
    }
    ++records_;
    if (p.size() >= (1u << 16)) impl_->flush(false);
}

void CertificateStream::record(const Triangulation& t, int kind, const std::vector<int>& cycle) {
    thread_local GeneratedMap m;  // 4 KB: kept, not on the stack
    m.assign(t);
    record(m, kind, cycle);
}

void CertificateStream::commit() {
    std::string& p = impl_->pending;
    p.push_back('E');
    put_le(p, static_cast<uint64_t>(records_), 8);
    impl_->flush(true);
    impl_->file.commit();
}

std::string certificate_chunk_path(const std::string& path, int chunk) { return path + ".chunk-" + std::to_string(chunk); }

void assemble_certificate_stream(const std::string& path, const std::vector<int>& chunks) {
    for (int k : chunks)
        if (!std::filesystem::is_regular_file(certificate_chunk_path(path, k)))
            throw InputError("certificate stream " + path + ": the file of chunk " + std::to_string(k) + " (" +
                             certificate_chunk_path(path, k) + ") is missing");
    AtomicFile out(path, true);
    std::vector<char> buf(1 << 20);
    for (int k : chunks) {
        std::ifstream in(certificate_chunk_path(path, k), std::ios::binary);
        if (!in) throw InputError("cannot read " + certificate_chunk_path(path, k));
        while (in) {
            in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
            out.stream().write(buf.data(), in.gcount());
        }
    }
    out.commit();
    for (int k : chunks) std::filesystem::remove(certificate_chunk_path(path, k));
}

}  // namespace hexnode
