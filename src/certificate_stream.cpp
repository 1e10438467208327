#include "certificate_stream.h"

#include <algorithm>

#include <zstd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "atomic_file.h"
#include "error.h"
#include "planar_code.h"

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
    p.push_back('C');
    put_le(p, static_cast<uint64_t>(chunk), 4);
    put_le(p, static_cast<uint64_t>(chunks), 4);
    p.push_back(static_cast<char>(max_n));
    p.push_back(static_cast<char>(min_n));
}

CertificateStream::~CertificateStream() = default;

void CertificateStream::record(const Triangulation& t, int kind, const std::vector<int>& cycle) {
    if (t.n() > 255) throw std::logic_error("certificate stream: a planar code longer than 255 bytes");
    thread_local std::string code;
    code.clear();
    append_planar_code(t, code);
    std::copy(code.begin(), code.end(), begin_record(code.size()));
    end_record(kind, cycle);
}

char* CertificateStream::begin_record(size_t code_len) {
    if (code_len > 255) throw std::logic_error("certificate stream: a planar code longer than 255 bytes");
    std::string& p = impl_->pending;
    const size_t at = p.size();
    p.resize(at + 2 + code_len);
    p[at] = 'T';
    p[at + 1] = static_cast<char>(code_len);
    return p.data() + at + 2;
}

void CertificateStream::end_record(int kind, const std::vector<int>& cycle) {
    std::string& p = impl_->pending;
    p.push_back(static_cast<char>(kind));
    if (kind == kSplit) {
        p.push_back(static_cast<char>(cycle.size()));
        for (int v : cycle) p.push_back(static_cast<char>(v));
    }
    ++records_;
    if (p.size() >= (1u << 16)) impl_->flush(false);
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
