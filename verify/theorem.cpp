#include "theorem.h"

#include <zstd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <map>
#include <atomic>
#include <condition_variable>
#include <deque>
#include <exception>
#include <memory>
#include <new>
#include <mutex>
#include <thread>

#include "counts.h"
#include "reference.h"
#include "sphere.h"

namespace verify {


namespace {

/// The most chunks a stream may have (hexnode prove --chunks allows 1..100000).
constexpr long kMaxChunks = 100000;

std::string S(long x) { return std::to_string(x); }

/// The decompressed bytes of one file, read on demand: take(n) gives the
/// next n bytes in place (no copy), valid until the next call.
class Reader {
public:
    explicit Reader(const std::string& path) : f_(std::fopen(path.c_str(), "rb")), d_(ZSTD_createDCtx()), in_(ZSTD_DStreamInSize()) {}
    ~Reader() {
        if (f_) std::fclose(f_);
        ZSTD_freeDCtx(d_);
    }
    bool opened() const { return f_ != nullptr; }
    /// The next n bytes, or nullptr when the data ends first.
    const unsigned char* take(size_t n) {
        while (size_ - pos_ < n)
            if (!refill()) return nullptr;
        pos_ += n;
        return out_.data() + pos_ - n;
    }
    /// At the end of the data with nothing left over (or at an error).
    bool at_end() {
        while (pos_ == size_)
            if (!refill()) return true;
        return false;
    }
    const std::string& error() const { return error_; }
    long compressed() const { return compressed_; }

private:
    FILE* f_;
    ZSTD_DCtx* d_;
    std::vector<unsigned char> in_, out_;  // out_[pos_, size_): decompressed, not yet taken
    size_t in_pos_ = 0, in_size_ = 0, pos_ = 0, size_ = 0;
    size_t frame_left_ = 0;  // 0: between frames
    long compressed_ = 0;
    std::string error_;
    /// Moves the bytes not yet taken to the front and decompresses more
    /// after them, straight into out_; false at the end or an error.
    bool refill() {
        if (!error_.empty()) return false;
        if (size_ > pos_) std::memmove(out_.data(), out_.data() + pos_, size_ - pos_);  // never with a null pointer (an empty out_)
        size_ -= pos_, pos_ = 0;
        if (in_pos_ == in_size_) {
            in_size_ = std::fread(in_.data(), 1, in_.size(), f_);
            in_pos_ = 0;
            compressed_ += static_cast<long>(in_size_);
            if (in_size_ == 0) {
                if (frame_left_ != 0) error_ = "the last zstd frame is truncated";
                return false;
            }
        }
        out_.resize(size_ + ZSTD_DStreamOutSize());
        ZSTD_inBuffer in{in_.data(), in_size_, in_pos_};
        ZSTD_outBuffer o{out_.data() + size_, out_.size() - size_, 0};
        const size_t r = ZSTD_decompressStream(d_, &o, &in);
        if (ZSTD_isError(r)) {
            error_ = std::string("zstd: ") + ZSTD_getErrorName(r);
            return false;
        }
        frame_left_ = r;
        in_pos_ = in.pos;
        size_ += o.pos;
        return true;
    }
};

uint64_t le(const unsigned char* b, size_t at, int bytes) {
    uint64_t x = 0;
    for (int i = bytes - 1; i >= 0; --i) x = (x << 8) | b[at + i];
    return x;
}


/// One type record as read, checked later by a worker: its planar code
/// and (kind 1) cycle are byte ranges of the batch's buffer, so that reading
/// a record allocates nothing.
struct Record {
    size_t code_at = 0, code_len = 0;
    size_t cycle_at = 0, cycle_len = 0;  // kind 1
    int kind = 0;
    int file = 0;                        // index into the files
    long chunk = 0, number = 0;
};

struct Batch {
    std::string bytes;
    std::vector<Record> records;
};

/// What the workers found: hashes per n and counts, merged at the end.
/// A batch's hashes collect in `batch_hashes` and then go to the shared
/// arrays (SharedHashes); those that do not fit there stay in `hashes`.
struct Findings {
    std::vector<std::vector<uint64_t>> hashes, batch_hashes;
    std::vector<long> per_n;
    long leaves = 0, splits = 0, database = 0;
    std::vector<std::string> failures;
};

/// The checks of one record (the header's list, first half).
/// `where` names the record (called only on a failure).
template <class Where>
void check_record(const Batch& batch, const Record& r, const Where& where, const std::set<std::string>& certified, int min_n,
                  int max_n, Findings& out) {
    auto fail = [&](const std::string& s) { out.failures.push_back(where(r) + ": " + s); };
    thread_local Rotation rot;  // its lists keep their storage from record to record
    thread_local std::vector<int> cycle;
    thread_local std::vector<uint8_t> canon;
    std::string e = decode_breadth_first(std::string_view(batch.bytes).substr(r.code_at, r.code_len), rot);
    if (e.empty()) e = check_sphere(rot, true);  // the decoder reached every vertex
    const long n = static_cast<long>(rot.size());
    if (e.empty() && (n < min_n || n > max_n)) e = "n = " + S(n) + " outside the run's " + S(min_n) + ".." + S(max_n);
    // The record is its canonical code (certificate_stream.h): labelled
    // breadth-first by the decoding, and no other root of least key gives
    // a smaller code. Then its bytes identify its type.
    if (e.empty()) e = check_least_root(rot);
    if (!e.empty()) return fail(e);
    if (r.kind == 0) {
        ++out.leaves;
        const std::string c = type_class(rot);
        if (c != "curve" && c != "regular") fail("a leaf record of class " + c + " " + signature(rot));
    } else if (r.kind == 1) {
        ++out.splits;
        // The children need not be built: each is one side's closed disk
        // coned off by a new apex, hence a sphere triangulation with minimum
        // degree 3 (a cycle vertex keeps its two cycle neighbours and gains
        // the apex; the apex has degree k >= 3; the apex's edges are new and
        // every other edge lies on one side or on the cycle, so none is
        // doubled), with side + k + 1 vertices.
        int left = 0, right = 0;
        const unsigned char* c = reinterpret_cast<const unsigned char*>(batch.bytes.data() + r.cycle_at);
        cycle.assign(c, c + r.cycle_len);
        const long k = static_cast<long>(cycle.size());
        if (std::string se = split_sides(rot, cycle, left, right); !se.empty()) fail(se);
        else if (left + k + 1 >= n || right + k + 1 >= n)
            fail("the split's children have " + S(left + k + 1) + " and " + S(right + k + 1) + " vertices, not both fewer than " + S(n));
    } else if (r.kind == 2) {
        ++out.database;
        canonical_code(rot, canon);  // the database's key (the same code, rebuilt in its own form)
        if (!certified.count(std::string(canon.begin(), canon.end()))) fail(signature(rot) + " is not a leaf or certified type of the database");
    } else {
        return fail("unknown kind " + S(r.kind));
    }
    out.batch_hashes[n].push_back(code_hash(reinterpret_cast<const uint8_t*>(batch.bytes.data() + r.code_at), r.code_len));
    ++out.per_n[n];
}

/// The hashes of one n from every worker, in one array of A000109(n)
/// entries allocated when the stream's N is known (its pages are touched
/// only as hashes arrive, so it costs 8 bytes per record, as docs/results.md's
/// estimates say, with no vector doubling its capacity past that). Each
/// batch's hashes take the next free range (`used`, atomic); what would
/// run past the end (a stream with too many records, or an allocation
/// that failed) stays with its worker.
struct SharedHashes {
    std::unique_ptr<uint64_t[]> data;
    size_t capacity = 0;
    std::atomic<size_t> used{0};
    /// Moves `from` into the next free range, or what of it fits; the rest
    /// is appended to `overflow`. `from` is left empty.
    void take(std::vector<uint64_t>& from, std::vector<uint64_t>& overflow) {
        const size_t k = from.size(), at = used.fetch_add(k), fits = at >= capacity ? 0 : std::min(k, capacity - at);
        if (fits) std::memcpy(data.get() + at, from.data(), fits * sizeof(uint64_t));
        overflow.insert(overflow.end(), from.begin() + static_cast<long>(fits), from.end());
        from.clear();
    }
    size_t size() const { return std::min(used.load(), capacity); }
};

/// Sorts a[0..n) in place: an in-place radix sort (American flag sort) on
/// the byte at `shift`, then on each bucket by the next byte, down to
/// buckets of fewer than 64, which std::sort finishes. The hashes are
/// uniform, so each pass divides a bucket by about 256: two or three
/// passes and a short sort, with no memory beyond 256 counts per level
/// (the hashes are the verifier's largest memory: no copy of them).
/// About 3x faster than std::sort on the whole array.
void sort_hashes(uint64_t* a, size_t n, int shift = 56) {
    if (n < 64 || shift < 0) return std::sort(a, a + n);
    size_t count[256] = {}, begin[256], next[256];
    for (size_t i = 0; i < n; ++i) ++count[a[i] >> shift & 255];
    for (size_t b = 0, at = 0; b < 256; at += count[b++]) begin[b] = next[b] = at;
    // Each bucket in turn: an entry out of place is swapped into the next
    // free slot of its own bucket until this bucket's entry comes back.
    for (size_t b = 0; b < 256; ++b)
        for (const size_t end = begin[b] + count[b]; next[b] < end;) {
            uint64_t x = a[next[b]];
            for (size_t c = x >> shift & 255; c != b; c = x >> shift & 255) std::swap(x, a[next[c]++]);
            a[next[b]++] = x;
        }
    for (size_t b = 0; b < 256; ++b) sort_hashes(a + begin[b], count[b], shift - 8);
}


/// Names a record for a failure message: its file, chunk and number.
struct RecordName {
    const std::vector<std::string>& files;
    std::string operator()(const Record& r) const { return files[r.file] + ", chunk " + S(r.chunk) + ", record " + S(r.number); }
};

/// The workers: the reader (the calling thread) hands them batches of
/// records, at most 4 per worker in flight, and each checks its batches
/// with check_record into its own Findings. A worker's exception
/// (bad_alloc) is kept and rethrown by finish() after the join, not left to
/// std::terminate; the workers then only drain the queue, so that the
/// reader never waits for space that does not come.
class Workers {
public:
    Workers(int threads, const RecordName& name, const std::set<std::string>& certified, std::vector<SharedHashes>& shared, int header_n)
        : name_(name), certified_(certified), shared_(shared), header_n_(header_n), found_(reference() ? 1 : std::max(1, threads)) {
        for (auto& f : found_) f.hashes.assign(header_n + 1, {}), f.batch_hashes.assign(header_n + 1, {}), f.per_n.assign(header_n + 1, 0);
        if (!inline_)
            for (auto& f : found_) pool_.emplace_back([this, &f] { work(f); });
    }
    ~Workers() { join(); }
    Workers(const Workers&) = delete;
    Workers& operator=(const Workers&) = delete;

    std::atomic<int> min_n{4}, max_n{20};  ///< the run's bounds, set from the first header before any batch

    /// Queue `batch` (waiting while the queue is full) and give back an
    /// empty one, reusing a spare batch's storage (a fresh 400 KB buffer
    /// per batch would be fresh pages, each a page fault).
    void hand_over(Batch& batch) {
        if (batch.records.empty()) return;
        if (inline_) {  // --reference: no worker, each hash kept in its own list
            check_batch(batch, found_[0]);
            batch.bytes.clear(), batch.records.clear();
            return;
        }
        std::unique_lock<std::mutex> lock(mu_);
        space_.wait(lock, [&] { return queue_.size() < 4 * found_.size(); });
        queue_.push_back(std::move(batch));
        batch = Batch();
        if (!spare_.empty()) batch = std::move(spare_.back()), spare_.pop_back();
        ready_.notify_one();
    }

    /// Wait for every batch to be checked; the workers' findings, or a
    /// worker's exception rethrown.
    std::vector<Findings>& finish() {
        join();
        if (failure_) std::rethrow_exception(failure_);
        return found_;
    }

private:
    /// Checks every record of the batch into `out`; the batch's hashes go
    /// to the shared arrays (inline: to out's own lists).
    void check_batch(const Batch& batch, Findings& out) {
        for (const Record& r : batch.records) check_record(batch, r, name_, certified_, min_n, max_n, out);
        for (int n = 0; n <= header_n_; ++n) {
            auto& h = out.batch_hashes[n];
            if (inline_) out.hashes[n].insert(out.hashes[n].end(), h.begin(), h.end()), h.clear();
            else if (!h.empty()) shared_[n].take(h, out.hashes[n]);
        }
    }
    void work(Findings& out) {
        for (;;) {
            Batch batch;
            {
                std::unique_lock<std::mutex> lock(mu_);
                ready_.wait(lock, [&] { return finished_ || !queue_.empty(); });
                if (queue_.empty()) return;
                batch = std::move(queue_.front());
                queue_.pop_front();
            }
            space_.notify_one();
            try {
                if (!failed_) check_batch(batch, out);
            } catch (...) {
                std::lock_guard<std::mutex> lock(mu_);
                if (!failure_) failure_ = std::current_exception();
                failed_ = true;
            }
            batch.bytes.clear(), batch.records.clear();
            std::lock_guard<std::mutex> lock(mu_);
            spare_.push_back(std::move(batch));
        }
    }
    void join() {
        {
            std::lock_guard<std::mutex> lock(mu_);
            finished_ = true;
        }
        ready_.notify_all();
        for (auto& t : pool_)
            if (t.joinable()) t.join();
    }

    const bool inline_ = reference();  // checked on the reader's thread, one record after another
    const RecordName& name_;
    const std::set<std::string>& certified_;
    std::vector<SharedHashes>& shared_;
    const int header_n_;
    std::vector<Findings> found_;
    std::mutex mu_;
    std::condition_variable ready_, space_;
    std::deque<Batch> queue_;
    std::vector<Batch> spare_;  // batches the workers are done with, for the reader to fill again
    bool finished_ = false;
    std::exception_ptr failure_;
    std::atomic<bool> failed_{false};
    std::vector<std::thread> pool_;  // last: started when everything above exists
};

/// The reader's side of check_theorem: the chunks seen and the report's
/// counts, as the files are read.
struct StreamReading {
    TheoremReport& rep;
    const RecordName& name;
    std::vector<SharedHashes>& shared;
    Workers& workers;
    int header_n;
    std::map<long, std::string> seen_chunks;  // chunk -> file
    bool header_known = false;
    Batch batch;  // the batch being filled
    void fail(const std::string& s) { rep.failures.push_back(s); }
};

/// Read and check the header (b, 11 bytes) of chunk k of `file`. The first header fixes
/// K, N and M (bounded before any count is used: a header claiming 2^31 - 1
/// chunks made one message per missing chunk) and allocates the shared
/// hash arrays; the later ones must agree. Returns false when the stream
/// cannot be read on (N, M or K out of range).
bool check_chunk_header(StreamReading& st, const unsigned char* b, const std::string& file, const std::string& where, long k) {
    TheoremReport& rep = st.rep;
    const long K = static_cast<long>(le(b, 5, 4));
    const int N = b[9], M = b[10];
    if (!st.header_known) {
        st.header_known = true;
        rep.chunks = static_cast<int>(K), rep.max_n = N, rep.min_n = M;
        if (N < 4 || N > 20 || M != 4 || K < 1 || K > kMaxChunks) {
            st.fail(where + ": N = " + S(N) + ", M = " + S(M) + ", K = " + S(K) + " (the theorem needs M = 4, 4 <= N <= 20, 1 <= K <= " +
                    S(kMaxChunks) + ")");
            rep.chunks = 0, rep.max_n = 0;  // nothing of this header is used
            return false;
        }
        st.workers.min_n = M;
        st.workers.max_n = std::min(N, st.header_n);
        // Before any record is handed to a worker.
        for (int n = M; n <= st.workers.max_n; ++n) try {
                st.shared[n].data.reset(new uint64_t[static_cast<size_t>(a000109(n))]);
                st.shared[n].capacity = static_cast<size_t>(a000109(n));
            } catch (const std::bad_alloc&) {
                st.shared[n].capacity = 0;  // too large here: the workers keep the hashes of this n
            }
    } else if (K != rep.chunks || N != rep.max_n || M != rep.min_n) {
        st.fail(where + ": N, M, K = " + S(N) + ", " + S(M) + ", " + S(K) + " differ from the first chunk's " + S(rep.max_n) + ", " +
                S(rep.min_n) + ", " + S(rep.chunks));
    }
    if (k >= K) st.fail(where + ": chunk number outside 0.." + S(K - 1));
    else if (!st.seen_chunks.emplace(k, file).second) st.fail(where + ": occurs twice (also in " + st.seen_chunks[k] + ")");
    return true;
}

/// Read a chunk's records up to its end record into batches for the
/// workers; each record's code and cycle bytes go straight into the batch.
/// Returns false when the chunk is broken (the file cannot be read on).
bool read_chunk_records(StreamReading& st, Reader& rd, int file, long k, const std::string& where) {
    long records = 0;
    const unsigned char* b;
    bool ok = true;
    for (;;) {
        if (!(b = rd.take(1))) {
            st.fail(where + ": the chunk ends without its end record" + (rd.error().empty() ? "" : " (" + rd.error() + ")"));
            ok = false;
            break;
        }
        if (b[0] == 'E') {
            if (!(b = rd.take(8))) {
                st.fail(where + ": truncated end record");
                ok = false;
            } else if (static_cast<long>(le(b, 0, 8)) != records) {
                st.fail(where + ": the end record counts " + S(static_cast<long>(le(b, 0, 8))) + " records, the chunk has " + S(records));
            }
            break;
        }
        if (b[0] != 'T') {
            st.fail(where + ": record " + S(records + 1) + " has tag " + S(b[0]) + " (expected 'T' or 'E')");
            ok = false;
            break;
        }
        Record r;
        r.file = file, r.chunk = k, r.number = ++records;
        auto append = [&](size_t& at, size_t& len) {
            const unsigned char* l = rd.take(1);
            const unsigned char* p = l ? rd.take(len = *l) : nullptr;
            if (p) at = st.batch.bytes.size(), st.batch.bytes.append(reinterpret_cast<const char*>(p), len);
            return p != nullptr;
        };
        if (!append(r.code_at, r.code_len) || !(b = rd.take(1))) {
            st.fail(st.name(r) + ": truncated");
            ok = false;
            break;
        }
        r.kind = b[0];
        if (r.kind == 1 && !append(r.cycle_at, r.cycle_len)) {
            st.fail(st.name(r) + ": truncated cycle");
            ok = false;
            break;
        }
        st.batch.records.push_back(r);
        if (st.batch.records.size() == 4096) st.workers.hand_over(st.batch);
    }
    st.rep.records += records;
    return ok;
}

/// Read one file: a sequence of chunks (header, records, end).
void read_stream_file(StreamReading& st, int fi) {
    const std::string& file = st.name.files[fi];
    Reader rd(file);
    if (!rd.opened()) return st.fail(file + ": cannot be opened");
    while (!rd.at_end()) {
        const unsigned char* b = rd.take(11);
        if (!b || b[0] != 'H') {
            if (b && b[0] == 'C')
                st.fail(file + ": a chunk header of the first stream format ('C'), whose records are not in canonical labelling; "
                               "this verifier reads the second ('H'): write the stream again with this version's hexnode prove --certificates");
            else
                st.fail(file + ": expected a chunk header" + (rd.error().empty() ? "" : " (" + rd.error() + ")"));
            break;
        }
        const long k = static_cast<long>(le(b, 1, 4));
        const std::string where = file + ", chunk " + S(k);
        if (!check_chunk_header(st, b, file, where, k) || !read_chunk_records(st, rd, fi, k, where)) break;
    }
    if (!rd.error().empty()) st.fail(file + ": " + rd.error());
    st.rep.compressed_bytes += rd.compressed();
}

/// Whether the hashes of one n, the shared array's and each worker's
/// overflow, hold a value twice: each sorted in place, then one merged
/// pass over them all (no copy: the hashes are the verifier's largest
/// memory).
bool has_duplicate(SharedHashes& shared, std::vector<Findings>& found, int n) {
    if (reference()) {  // one list, std::sort, neighbours compared
        std::vector<uint64_t> all(shared.data.get(), shared.data.get() + shared.size());
        for (auto& f : found) all.insert(all.end(), f.hashes[n].begin(), f.hashes[n].end());
        std::sort(all.begin(), all.end());
        return std::adjacent_find(all.begin(), all.end()) != all.end();
    }
    struct Span {
        uint64_t* data;
        size_t size;
    };
    std::vector<Span> lists{{shared.data.get(), shared.size()}};
    for (auto& f : found) lists.push_back({f.hashes[n].data(), f.hashes[n].size()});
    for (const Span& l : lists) sort_hashes(l.data, l.size);
    std::vector<size_t> at(lists.size(), 0);
    bool duplicate = false, first = true;
    uint64_t last = 0;
    for (;;) {
        int pick = -1;
        for (size_t i = 0; i < lists.size(); ++i)
            if (at[i] < lists[i].size && (pick < 0 || lists[i].data[at[i]] < lists[pick].data[at[pick]])) pick = static_cast<int>(i);
        if (pick < 0) break;
        const uint64_t h = lists[pick].data[at[pick]++];
        if (!first && h == last) duplicate = true;
        first = false;
        last = h;
    }
    return duplicate;
}

/// The whole-run checks, once every record is checked: the workers'
/// findings merged, every chunk present, per n no duplicate and A000109's
/// count.
void check_run(TheoremReport& rep, const std::map<long, std::string>& seen_chunks, std::vector<SharedHashes>& shared, std::vector<Findings>& found,
               int header_n) {
    auto fail = [&](const std::string& s) { rep.failures.push_back(s); };
    rep.per_n.assign(header_n + 1, 0);
    for (auto& f : found) {
        rep.leaves += f.leaves, rep.splits += f.splits, rep.database += f.database;
        rep.failures.insert(rep.failures.end(), f.failures.begin(), f.failures.end());
        for (int n = 0; n <= header_n; ++n) rep.per_n[n] += f.per_n[n];
    }
    long missing = 0;  // named up to 10, then counted
    for (long k = 0; k < rep.chunks; ++k)
        if (!seen_chunks.count(k) && ++missing <= 10) fail("chunk " + S(k) + " of " + S(rep.chunks) + " is missing");
    if (missing > 10) fail(S(missing - 10) + " more of the " + S(rep.chunks) + " chunks are missing");
    for (int n = 4; n <= std::min(rep.max_n, header_n); ++n) {
        if (has_duplicate(shared[n], found, n)) fail("n = " + S(n) + ": two records are the same type (equal 64-bit hashes of their canonical codes)");
        if (rep.per_n[n] != a000109(n))
            fail("n = " + S(n) + ": " + S(rep.per_n[n]) + " types, but there are " + S(a000109(n)) + " (OEIS A000109)");
        shared[n].data.reset();
        for (auto& f : found) std::vector<uint64_t>().swap(f.hashes[n]);
    }
    rep.per_n.resize(std::max(rep.max_n, 4) + 1);
}

}  // namespace

TheoremReport check_theorem(const std::vector<std::string>& files, const std::set<std::string>& certified, size_t max_failures, int threads) {
    const auto t0 = std::chrono::steady_clock::now();
    TheoremReport rep;
    const int header_n = 20;  // hashes are indexed up to the largest N allowed
    const RecordName name{files};
    std::vector<SharedHashes> shared(header_n + 1);
    Workers workers(threads, name, certified, shared, header_n);
    StreamReading st{rep, name, shared, workers, header_n, {}, false, {}};
    for (size_t fi = 0; fi < files.size(); ++fi) read_stream_file(st, static_cast<int>(fi));
    workers.hand_over(st.batch);
    check_run(rep, st.seen_chunks, shared, workers.finish(), header_n);
    if (!st.header_known) rep.failures.push_back("the stream holds no chunk");
    if (rep.failures.size() > max_failures) {
        const size_t more = rep.failures.size() - max_failures;
        rep.failures.resize(max_failures);
        rep.failures.push_back("... and " + S(static_cast<long>(more)) + " more failures");
    }
    rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return rep;
}

}  // namespace verify
