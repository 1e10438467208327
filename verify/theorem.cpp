#include "theorem.h"

#include <zstd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <tuple>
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
#include "sha256.h"
#include "sphere.h"

namespace verify {


namespace {

/// The most chunks a stream may have (hexnode prove --chunks allows 1..100000),
/// and the most buckets (hexnode prove --buckets allows 1..4096).
constexpr long kMaxChunks = 100000, kMaxBuckets = 4096;

std::string S(long x) { return std::to_string(x); }

/// The decompressed bytes of one file, read on demand: take(n) gives the
/// next n bytes in place (no copy), valid until the next call.
class Reader {
public:
    /// "-" reads standard input; `digest`: keep the SHA-256 of the bytes read.
    Reader(const std::string& path, bool digest)
        : f_(path == "-" ? stdin : std::fopen(path.c_str(), "rb")), own_(path != "-"), digest_(digest), d_(ZSTD_createDCtx()),
          in_(ZSTD_DStreamInSize()) {}
    ~Reader() {
        if (f_ && own_) std::fclose(f_);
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
    /// The SHA-256 of the bytes read (all of them once at_end()), or "" without a digest.
    std::string sha256() { return digest_ ? sha_.hex() : std::string(); }

private:
    FILE* f_;
    bool own_, digest_;
    Sha256 sha_;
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
            if (digest_) sha_.update(in_.data(), in_size_);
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
    int bucket = 0;                      // its header's (format 'B')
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

/// What every record is held to, fixed by the first header before any
/// record is checked: n in min_n..max_n, its bucket (buckets > 0), and the
/// hash bits the duplicate check keeps (hash >> shift).
struct Rules {
    int min_n = 4, max_n = 20, buckets = 0, shift = 0;
};

/// The checks of one record (the header's list, first half).
/// `where` names the record (called only on a failure).
template <class Where>
void check_record(const Batch& batch, const Record& r, const Where& where, const std::set<std::string>& certified, const Rules& rules,
                  Findings& out) {
    const int min_n = rules.min_n, max_n = rules.max_n;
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
    // Its bucket is its code's hash modulo m (verify/README.md).
    const uint64_t h = code_hash(reinterpret_cast<const uint8_t*>(batch.bytes.data() + r.code_at), r.code_len);
    if (const long b = rules.buckets > 0 ? static_cast<long>(h % static_cast<uint64_t>(rules.buckets)) : 0; b != r.bucket)
        return fail("belongs in bucket " + S(b) + " of " + S(rules.buckets) + " (its code's hash), not in bucket " + S(r.bucket));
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
    out.batch_hashes[n].push_back(h >> rules.shift);
    ++out.per_n[n];
}

/// The hashes of one n from every worker, in one array of A000109(n)
/// entries allocated when the stream's N is known (its pages are touched
/// only as hashes arrive, so it costs 8 bytes per record, as docs/results.md's
/// estimates say, with no vector doubling its capacity past that). Each
/// batch's hashes take the next free range (`used`, atomic); what would
/// run past the end (a stream with too many records, or an allocation
/// that failed) stays with its worker.
/// Under a memory bound (TheoremOptions::memory) what does not fit counts
/// against `spare` (shared by every n), and once that is spent the hashes
/// are dropped and `exceeded` is set: the check then fails, saying so.
struct SharedHashes {
    std::unique_ptr<uint64_t[]> data;
    size_t capacity = 0;
    std::atomic<size_t> used{0};
    std::atomic<long>* spare = nullptr;  // hashes the bound still allows beyond the arrays (null: no bound)
    std::atomic<bool>* exceeded = nullptr;
    /// Moves `from` into the next free range, or what of it fits; the rest
    /// is appended to `overflow`. `from` is left empty.
    void take(std::vector<uint64_t>& from, std::vector<uint64_t>& overflow) {
        const size_t k = from.size(), at = used.fetch_add(k), fits = at >= capacity ? 0 : std::min(k, capacity - at);
        if (fits) std::memcpy(data.get() + at, from.data(), fits * sizeof(uint64_t));
        const long rest = static_cast<long>(k - fits);
        // The overflow vector may double its capacity: twice its entries count.
        if (spare && rest > 0 && spare->fetch_sub(2 * rest) < 2 * rest) *exceeded = true;
        if (!exceeded || !*exceeded) overflow.insert(overflow.end(), from.begin() + static_cast<long>(fits), from.end());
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

    Rules rules;  ///< set from the first header, before any batch (the queue's lock orders it before the workers read it)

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
        for (const Record& r : batch.records) check_record(batch, r, name_, certified_, rules, out);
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

/// A chunk header as read: 'H' (11 bytes: chunk, K, N, M) or 'B' (27: also
/// the bucket, m and the run id).
struct Header {
    char format = 0;
    long chunk = 0, chunks = 0, bucket = 0, buckets = 0;
    int max_n = 0, min_n = 0;
    uint64_t run_id = 0;
};

/// The second pass, where hashes repeated: per n the repeated hashes
/// (sorted), and every record found with one of them.
struct Collisions {
    std::vector<std::vector<uint64_t>> keys;
    struct Found {
        uint64_t key;
        std::string code, where;
    };
    std::vector<Found> found;
};

/// The reader's side of check_theorem: the chunks seen and the report's
/// counts, as the files are read.
struct StreamReading {
    TheoremReport& rep;
    const TheoremOptions& opt;
    const RecordName& name;
    std::vector<SharedHashes>& shared;
    Workers& workers;
    int header_n;
    std::atomic<long>& spare;      // SharedHashes::spare
    std::atomic<bool>& exceeded;   // SharedHashes::exceeded
    std::map<std::pair<long, long>, std::string> seen_chunks;  // (bucket, chunk) -> file
    bool header_known = false;
    Batch batch;                   // the batch being filled
    Collisions* collect = nullptr;  // the second pass: records are matched against collect->keys, not checked
    bool unusable = false;          // the first header cannot be used: nothing more is read
    void fail(const std::string& s) { rep.failures.push_back(s); }
};

/// The hashes of one n that one bucket of m can be expected to hold: its
/// share of A000109(n) and 8 standard deviations more (the records fall
/// into buckets as a uniform hash puts them).
size_t bucket_capacity(int n, long m) {
    const double share = static_cast<double>(a000109(n)) / static_cast<double>(m);
    return std::min(static_cast<size_t>(a000109(n)), static_cast<size_t>(share + 8 * std::sqrt(share) + 64));
}

std::string megabytes(double bytes) { return S(static_cast<long>(std::ceil(bytes / (1 << 20)))) + " MB"; }

/// The first header: fixes the format, K, N, M (bounded before any count is
/// used: a header claiming 2^31 - 1 chunks made one message per missing
/// chunk), m and the run id, sets the workers' rules, and allocates the
/// hash arrays within the memory bound. Returns false when the stream
/// cannot be read on.
bool take_first_header(StreamReading& st, const Header& h, const std::string& where) {
    TheoremReport& rep = st.rep;
    const TheoremOptions& opt = st.opt;
    rep.format = h.format, rep.chunks = static_cast<int>(h.chunks), rep.max_n = h.max_n, rep.min_n = h.min_n;
    rep.buckets = static_cast<int>(h.buckets), rep.run_id = h.run_id;
    if (h.max_n < 4 || h.max_n > 20 || h.min_n != 4 || h.chunks < 1 || h.chunks > kMaxChunks) {
        st.fail(where + ": N = " + S(h.max_n) + ", M = " + S(h.min_n) + ", K = " + S(h.chunks) +
                " (the theorem needs M = 4, 4 <= N <= 20, 1 <= K <= " + S(kMaxChunks) + ")");
        rep.chunks = 0, rep.max_n = 0;  // nothing of this header is used
        return false;
    }
    if (h.format == 'B' && (h.buckets < 1 || h.buckets > kMaxBuckets)) {
        st.fail(where + ": m = " + S(h.buckets) + " buckets (1 <= m <= " + S(kMaxBuckets) + ")");
        rep.chunks = 0, rep.max_n = 0;
        return false;
    }
    if (opt.bucket >= 0 && h.format != 'B') {
        st.fail(where + ": a stream without buckets (its headers are 'H'); --bucket " + S(opt.bucket) + "/" + S(opt.buckets) +
                " checks one bucket of a bucketed stream (hexnode prove --buckets m)");
        rep.chunks = 0, rep.max_n = 0;
        return false;
    }
    Rules& rules = st.workers.rules;
    rules.min_n = h.min_n, rules.max_n = std::min(h.max_n, st.header_n);
    rules.buckets = h.format == 'B' ? static_cast<int>(h.buckets) : 0;
    rules.shift = 64 - opt.hash_bits;
    // The hash arrays: the whole stream's A000109(n) per n, or one bucket's share.
    const long share = opt.bucket >= 0 ? h.buckets : 1;
    std::vector<size_t> capacity(st.header_n + 1, 0);
    double hashes = 0;
    for (int n = h.min_n; n <= rules.max_n; ++n) capacity[n] = bucket_capacity(n, share), hashes += 8.0 * static_cast<double>(capacity[n]);
    const double bytes = hashes + static_cast<double>(kFixedMemory + kThreadMemory * static_cast<size_t>(std::max(1, opt.threads)));
    if (opt.memory > 0) {
        if (bytes > static_cast<double>(opt.memory)) {
            st.fail(where + ": " + (opt.bucket >= 0 ? "bucket " + S(opt.bucket) + " of " + S(h.buckets) : std::string("the stream")) +
                    " (n <= " + S(h.max_n) + ") needs about " + megabytes(bytes) + " (" + megabytes(hashes) +
                    " of hashes), more than --memory " + megabytes(static_cast<double>(opt.memory)) + " allows: take more buckets");
            rep.chunks = 0, rep.max_n = 0;
            return false;
        }
        st.spare = static_cast<long>((static_cast<double>(opt.memory) - bytes) / 8);
    }
    // Before any record is handed to a worker.
    for (int n = h.min_n; n <= rules.max_n; ++n) {
        if (opt.memory > 0) st.shared[n].spare = &st.spare, st.shared[n].exceeded = &st.exceeded;
        try {
            st.shared[n].data.reset(new uint64_t[capacity[n]]);
            st.shared[n].capacity = capacity[n];
        } catch (const std::bad_alloc&) {
            st.shared[n].capacity = 0;  // too large here: the workers keep the hashes of this n
        }
    }
    return true;
}

/// Check the header h of `file` (its first, or one that must agree with
/// the first) and register its (bucket, chunk). Returns false when the file
/// cannot be read on.
bool check_chunk_header(StreamReading& st, const Header& h, const std::string& file, const std::string& where) {
    TheoremReport& rep = st.rep;
    if (!st.header_known) {
        st.header_known = true;
        if (!take_first_header(st, h, where)) return !(st.unusable = true);
    } else if (h.format != rep.format) {
        st.fail(where + ": a chunk of the " + (h.format == 'B' ? "bucketed" : "unbucketed") + " format in a stream whose first chunk is " +
                (rep.format == 'B' ? "bucketed" : "unbucketed"));
        return false;
    } else if (h.chunks != rep.chunks || h.max_n != rep.max_n || h.min_n != rep.min_n) {
        st.fail(where + ": N, M, K = " + S(h.max_n) + ", " + S(h.min_n) + ", " + S(h.chunks) + " differ from the first chunk's " + S(rep.max_n) +
                ", " + S(rep.min_n) + ", " + S(rep.chunks));
    } else if (h.format == 'B' && (h.buckets != rep.buckets || h.run_id != rep.run_id)) {
        st.fail(where + ": of prove run " + run_id_text(h.run_id) + " in " + S(h.buckets) + " buckets, but the first chunk is of run " +
                run_id_text(rep.run_id) + " in " + S(rep.buckets) + ": buckets of different runs");
        return false;
    }
    if (h.format == 'B' && st.opt.bucket >= 0 && (h.bucket != st.opt.bucket || h.buckets != st.opt.buckets)) {
        st.fail(where + ": bucket " + S(h.bucket) + " of " + S(h.buckets) + ", not the bucket checked (--bucket " + S(st.opt.bucket) + "/" +
                S(st.opt.buckets) + ")");
        return false;
    }
    if (h.format == 'B' && h.bucket >= h.buckets) {
        st.fail(where + ": bucket number outside 0.." + S(h.buckets - 1));
        return false;
    }
    if (h.chunk >= h.chunks) st.fail(where + ": chunk number outside 0.." + S(h.chunks - 1));
    else if (!st.seen_chunks.emplace(std::make_pair(h.bucket, h.chunk), file).second)
        st.fail(where + ": occurs twice (also in " + st.seen_chunks[{h.bucket, h.chunk}] + ")");
    return true;
}

/// Read a chunk's records up to its end record into batches for the
/// workers; each record's code and cycle bytes go straight into the batch.
/// Returns false when the chunk is broken (the file cannot be read on).
bool read_chunk_records(StreamReading& st, Reader& rd, int file, const Header& h, const std::string& where) {
    const long k = h.chunk;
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
        r.file = file, r.chunk = k, r.number = ++records, r.bucket = static_cast<int>(h.bucket);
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
        if (st.collect) {  // the second pass: only records whose hash repeated are kept, with their names
            const unsigned char* code = reinterpret_cast<const unsigned char*>(st.batch.bytes.data() + r.code_at);
            const int n = r.code_len > 0 ? code[0] : 0;
            const uint64_t key = code_hash(code, r.code_len) >> st.workers.rules.shift;
            if (n < static_cast<int>(st.collect->keys.size()) && std::binary_search(st.collect->keys[n].begin(), st.collect->keys[n].end(), key))
                st.collect->found.push_back({key, std::string(reinterpret_cast<const char*>(code), r.code_len), st.name(r)});
            st.batch.bytes.clear();
            continue;
        }
        st.batch.records.push_back(r);
        if (st.batch.records.size() == 4096) st.workers.hand_over(st.batch);
    }
    if (!st.collect) st.rep.records += records;
    return ok;
}

/// Read one file: a sequence of chunks (header, records, end).
void read_stream_file(StreamReading& st, int fi) {
    const std::string& file = st.name.files[fi];
    Reader rd(file, st.opt.digests && !st.collect);
    if (!rd.opened()) return st.fail(file + ": cannot be opened");
    while (!rd.at_end()) {
        const unsigned char* b = rd.take(11);
        if (!b || (b[0] != 'H' && b[0] != 'B')) {
            if (b && b[0] == 'C')
                st.fail(file + ": a chunk header of the first stream format ('C'), whose records are not in canonical labelling; "
                               "this verifier reads the second ('H') and the third ('B'): write the stream again with this version's hexnode prove --certificates");
            else
                st.fail(file + ": expected a chunk header" + (rd.error().empty() ? "" : " (" + rd.error() + ")"));
            break;
        }
        Header h;
        h.format = static_cast<char>(b[0]);
        h.chunk = static_cast<long>(le(b, 1, 4)), h.chunks = static_cast<long>(le(b, 5, 4)), h.max_n = b[9], h.min_n = b[10];
        if (h.format == 'B') {
            if (!(b = rd.take(16))) {
                st.fail(file + ": a bucketed chunk header cut short");
                break;
            }
            h.bucket = static_cast<long>(le(b, 0, 4)), h.buckets = static_cast<long>(le(b, 4, 4)), h.run_id = le(b, 8, 8);
        }
        const std::string where = file + (h.format == 'B' ? ", bucket " + S(h.bucket) : std::string()) + ", chunk " + S(h.chunk);
        if (!st.collect && !check_chunk_header(st, h, file, where)) break;
        if (!read_chunk_records(st, rd, fi, h, where)) break;
    }
    if (st.collect) return;
    if (!rd.error().empty()) st.fail(file + ": " + rd.error());
    st.rep.compressed_bytes += rd.compressed();
    st.rep.files.push_back({file, rd.compressed(), rd.sha256()});
}

/// The hashes of one n that occur more than once, the shared array's and
/// each worker's overflow together: each list sorted in place, then one
/// merged pass over them all (no copy: the hashes are the verifier's
/// largest memory). Sorted.
std::vector<uint64_t> repeated_hashes(SharedHashes& shared, std::vector<Findings>& found, int n) {
    std::vector<uint64_t> repeated;
    auto note = [&](uint64_t h) {
        if (repeated.empty() || repeated.back() != h) repeated.push_back(h);
    };
    if (reference()) {  // one list, std::sort, neighbours compared
        std::vector<uint64_t> all(shared.data.get(), shared.data.get() + shared.size());
        for (auto& f : found) all.insert(all.end(), f.hashes[n].begin(), f.hashes[n].end());
        std::sort(all.begin(), all.end());
        for (size_t i = 1; i < all.size(); ++i)
            if (all[i] == all[i - 1]) note(all[i]);
        return repeated;
    }
    struct Span {
        uint64_t* data;
        size_t size;
    };
    std::vector<Span> lists{{shared.data.get(), shared.size()}};
    for (auto& f : found) lists.push_back({f.hashes[n].data(), f.hashes[n].size()});
    for (const Span& l : lists) sort_hashes(l.data, l.size);
    std::vector<size_t> at(lists.size(), 0);
    bool first = true;
    uint64_t last = 0;
    for (;;) {
        int pick = -1;
        for (size_t i = 0; i < lists.size(); ++i)
            if (at[i] < lists[i].size && (pick < 0 || lists[i].data[at[i]] < lists[pick].data[at[pick]])) pick = static_cast<int>(i);
        if (pick < 0) break;
        const uint64_t h = lists[pick].data[at[pick]++];
        if (!first && h == last) note(h);
        first = false;
        last = h;
    }
    return repeated;
}

/// The buckets whose chunks a check must see: the one asked for, every one
/// of a bucketed stream, or the single one of an unbucketed stream.
std::vector<long> buckets_checked(const TheoremReport& rep, const TheoremOptions& opt) {
    if (opt.bucket >= 0) return {opt.bucket};
    std::vector<long> all;
    for (long b = 0; b < (rep.format == 'B' ? rep.buckets : 1); ++b) all.push_back(b);
    return all;
}

/// The whole-run checks, once every record is checked: the workers'
/// findings merged, every chunk present, per n A000109's count (without a
/// bucket). Returns per n the hashes that repeated (the shared arrays are
/// freed).
std::vector<std::vector<uint64_t>> check_run(TheoremReport& rep, const TheoremOptions& opt, const std::map<std::pair<long, long>, std::string>& seen_chunks,
                                             std::vector<SharedHashes>& shared, std::vector<Findings>& found, int header_n) {
    auto fail = [&](const std::string& s) { rep.failures.push_back(s); };
    rep.per_n.assign(header_n + 1, 0);
    for (auto& f : found) {
        rep.leaves += f.leaves, rep.splits += f.splits, rep.database += f.database;
        rep.failures.insert(rep.failures.end(), f.failures.begin(), f.failures.end());
        for (int n = 0; n <= header_n; ++n) rep.per_n[n] += f.per_n[n];
    }
    long missing = 0;  // named up to 10, then counted
    const std::vector<long> buckets = buckets_checked(rep, opt);
    for (long b : buckets)
        for (long k = 0; k < rep.chunks; ++k)
            if (!seen_chunks.count({b, k}) && ++missing <= 10)
                fail((rep.format == 'B' ? "bucket " + S(b) + ", " : std::string()) + "chunk " + S(k) + " of " + S(rep.chunks) + " is missing");
    if (missing > 10) fail(S(missing - 10) + " more of the " + S(rep.chunks * static_cast<long>(buckets.size())) + " chunks are missing");
    std::vector<std::vector<uint64_t>> repeated(header_n + 1);
    for (int n = 4; n <= std::min(rep.max_n, header_n); ++n) {
        repeated[n] = repeated_hashes(shared[n], found, n);
        if (opt.bucket < 0 && rep.per_n[n] != a000109(n))
            fail("n = " + S(n) + ": " + S(rep.per_n[n]) + " types, but there are " + S(a000109(n)) + " (OEIS A000109)");
        shared[n].data.reset();
        for (auto& f : found) std::vector<uint64_t>().swap(f.hashes[n]);
    }
    rep.per_n.resize(std::max(rep.max_n, 4) + 1);
    return repeated;
}

/// Where hashes repeated: read the files again, keep the records with those
/// hashes, and compare their codes. Equal codes are a duplicate (named);
/// distinct codes are a collision, resolved (counted in rep.collisions).
void resolve_repeated(StreamReading& st, std::vector<std::vector<uint64_t>> repeated) {
    long keys = 0;
    for (auto& r : repeated) keys += static_cast<long>(r.size());
    if (keys == 0) return;
    for (const auto& f : st.name.files)
        if (f == "-")
            return st.fail(S(keys) + " hashes occur more than once; the stream read from standard input cannot be read again to compare "
                                     "those records: verify it from files");
    Collisions c;
    c.keys = std::move(repeated);
    st.collect = &c;
    for (size_t fi = 0; fi < st.name.files.size(); ++fi) read_stream_file(st, static_cast<int>(fi));
    std::stable_sort(c.found.begin(), c.found.end(), [](const Collisions::Found& a, const Collisions::Found& b) {  // stable: in reading order
        return std::make_tuple(a.code[0], a.key, std::string_view(a.code)) < std::make_tuple(b.code[0], b.key, std::string_view(b.code));
    });
    // Within each n (a code's first byte) and hash: equal neighbours are a duplicate, the others a collision.
    for (size_t i = 0; i < c.found.size(); ++i) {
        if (i == 0 || c.found[i].key != c.found[i - 1].key || c.found[i].code[0] != c.found[i - 1].code[0]) continue;
        if (c.found[i].code == c.found[i - 1].code)
            st.fail("n = " + S(static_cast<unsigned char>(c.found[i].code[0])) + ": two records are the same type (" + c.found[i - 1].where + " and " +
                    c.found[i].where + ")");
        else
            ++st.rep.collisions;
    }
}

}  // namespace

std::string run_id_text(uint64_t id) {
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(id));
    return buf;
}

TheoremReport check_theorem(const std::vector<std::string>& files, const std::set<std::string>& certified, const TheoremOptions& opt) {
    const auto t0 = std::chrono::steady_clock::now();
    TheoremReport rep;
    rep.bucket = opt.bucket, rep.memory_bound = opt.memory;
    const int header_n = 20;  // hashes are indexed up to the largest N allowed
    const RecordName name{files};
    std::atomic<long> spare{0};
    std::atomic<bool> exceeded{false};
    std::vector<SharedHashes> shared(header_n + 1);
    Workers workers(opt.threads, name, certified, shared, header_n);
    StreamReading st{rep, opt, name, shared, workers, header_n, spare, exceeded, {}, false, {}, nullptr};
    for (size_t fi = 0; fi < files.size() && !st.unusable; ++fi) read_stream_file(st, static_cast<int>(fi));
    workers.hand_over(st.batch);
    auto repeated = check_run(rep, opt, st.seen_chunks, shared, workers.finish(), header_n);
    if (exceeded)
        rep.failures.push_back("the records hold more hashes than --memory " + megabytes(static_cast<double>(opt.memory)) +
                               " allows (some were dropped, so the duplicate check is incomplete): take more buckets");
    else if (!st.unusable)
        resolve_repeated(st, std::move(repeated));
    if (!st.header_known) rep.failures.push_back("the stream holds no chunk");
    if (rep.failures.size() > opt.max_failures) {
        const size_t more = rep.failures.size() - opt.max_failures;
        rep.failures.resize(opt.max_failures);
        rep.failures.push_back("... and " + S(static_cast<long>(more)) + " more failures");
    }
    rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return rep;
}

}  // namespace verify
