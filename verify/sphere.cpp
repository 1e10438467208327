#include "sphere.h"

#include "reference.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <map>
#include <set>

namespace verify {

// The checks return "" for "no problem" as `return {}`: an empty string
// made from the literal "" would cost a strlen per call, per record.

namespace {
std::string S(long x) { return std::to_string(x); }

int index_of(Rotation::List l, int w) {
    for (size_t i = 0; i < l.size(); ++i)
        if (l[i] == w) return static_cast<int>(i);
    return -1;
}

constexpr uint8_t kNone = Rotation::kNoPosition;

/// The vertices reached from `from` along edges inside `inside`: `from`
/// and every vertex of `inside` joined to it by a path whose vertices after
/// the first lie in `inside`. adj: the neighbour sets of vertices 0..n-1.
/// Cost O(n) set operations, on one word when n <= 64, else four.
/// Written into `seen` word by word (a VertexSet returned whole, just after
/// its words were stored, would be read back by wide loads that wait for
/// those stores).
void reach(const VertexSet* adj, int n, const VertexSet& from, const VertexSet& inside, VertexSet& seen) {
    if (n <= 64) {
        uint64_t s = from.w[0], t = from.w[0];
        const uint64_t in = inside.w[0];
        while (t) {
            const int v = __builtin_ctzll(t);
            const uint64_t fresh = adj[v].w[0] & in & ~s;
            s |= fresh, t = (t & (t - 1)) | fresh;
        }
        seen.w[0] = s, seen.w[1] = seen.w[2] = seen.w[3] = 0;
        return;
    }
    VertexSet todo = from;
    seen = from;
    for (int i = 0; i < 4;) {
        if (todo.w[i] == 0) {
            ++i;
            continue;
        }
        const int v = 64 * i + __builtin_ctzll(todo.w[i]);
        todo.w[i] &= todo.w[i] - 1;
        int low = i;
        for (int j = 0; j < 4; ++j) {
            const uint64_t fresh = adj[v].w[j] & inside.w[j] & ~seen.w[j];
            seen.w[j] |= fresh, todo.w[j] |= fresh;
            if (fresh && j < low) low = j;
        }
        i = low;  // a vertex below the current word was found: go back to it
    }
}

/// BFS code from root (v, i) in orientation dir (+1 ccw, -1 cw), bounded by
/// `best` (stops early when larger). Returns -1 smaller, 0 equal, 1 larger
/// (then `code` is partial). r is a valid triangulation (check_sphere), so
/// every code has n + darts entries.
int bfs_code(const Rotation& r, int v0, int i0, int dir, std::vector<uint8_t>& code, const std::vector<uint8_t>* best) {
    const int n = static_cast<int>(r.size());
    // Scratch kept between calls (this runs once per root and orientation),
    // used through plain pointers: a thread_local is looked up per access.
    thread_local std::vector<int> num_s, order_s, start_s;
    num_s.assign(n, 0);
    order_s.resize(n);
    start_s.resize(n);
    int *num = num_s.data(), *order = order_s.data(), *start = start_s.data();
    const uint8_t* at = r.positions();
    const size_t len = static_cast<size_t>(n + r.darts());
    code.resize(len);
    uint8_t* out = code.data();
    const uint8_t* b = best && best->size() == len ? best->data() : nullptr;  // else no bound
    bool less = b == nullptr;
    int seen = 1;
    order[0] = v0;
    start[0] = i0;
    num[v0] = 1;
    size_t p = 0;
    for (int q = 0; q < seen; ++q) {
        const int v = order[q];
        const Rotation::List l = r[v];
        const int d = static_cast<int>(l.size());
        for (int t = 0, j = start[q]; t < d; ++t, j = dir > 0 ? (j + 1 == d ? 0 : j + 1) : (j == 0 ? d - 1 : j - 1)) {
            const int w = l[j];
            if (!num[w]) {
                order[seen] = w;
                start[seen] = at[w * n + v];
                num[w] = ++seen;
            }
            const uint8_t x = static_cast<uint8_t>(num[w]);
            out[p] = x;
            if (!less) {
                if (x > b[p]) return 1;
                if (x < b[p]) less = true;
            }
            ++p;
        }
        out[p] = 0;
        if (!less && b[p] != 0) less = true;
        ++p;
    }
    code.resize(p);  // n + darts for a connected map
    return less ? -1 : 0;
}
}  // namespace

VertexSet VertexSet::first(int n) {
    VertexSet s;
    for (int i = 0; i < 4; ++i) {
        const int bits = std::clamp(n - 64 * i, 0, 64);
        s.w[i] = bits == 64 ? ~uint64_t{0} : (uint64_t{1} << bits) - 1;
    }
    return s;
}

const uint8_t* Rotation::positions() const {
    if (positioned_) return at_.data();
    const int n = static_cast<int>(size());
    at_.assign(static_cast<size_t>(n) * n, kNoPosition);
    before_.assign(static_cast<size_t>(n) * n, kNoPosition);
    tails_.resize(nb_.size()), after_.resize(nb_.size());
    adj_.assign(n, VertexSet());
    simple_ = true;
    uint8_t* at = at_.data();  // locals: a byte store may alias anything, a local does not move
    uint8_t* before = before_.data();
    const int* first = first_.data();
    const int* nb = nb_.data();
    auto byte = [n](int w) { return static_cast<uint8_t>(w >= 0 && w < n ? w : kNoPosition); };
    for (int v = 0; v < n; ++v)
        for (int i = 0, d = first[v + 1] - first[v]; i < d; ++i) {
            const int w = nb[first[v] + i], u = nb[first[v] + (i == 0 ? d - 1 : i - 1)];
            tails_[first[v] + i] = static_cast<uint8_t>(v), after_[first[v] + i] = byte(nb[first[v] + (i + 1 == d ? 0 : i + 1)]);
            const bool in = w >= 0 && w < n;
            simple_ = simple_ && in && w != v && at[v * n + w] == kNoPosition;  // not yet listed at v
            if (in) at[v * n + w] = static_cast<uint8_t>(i), before[v * n + w] = static_cast<uint8_t>(u >= 0 && u < n ? u : kNoPosition), adj_[v].insert(w);
        }
    positioned_ = true;
    return at;
}

void Rotation::prepare(int n, size_t darts) {
    positioned_ = false;
    first_.resize(n + 1);
    if (nb_.size() < darts) nb_.resize(darts);
    if (tails_.size() < darts) tails_.resize(darts), after_.resize(darts);
    at_.assign(static_cast<size_t>(n) * n, kNoPosition);
    before_.assign(static_cast<size_t>(n) * n, kNoPosition);
    adj_.resize(n);
}

const uint8_t* Rotation::predecessors() const {
    positions();
    return before_.data();
}

const uint8_t* Rotation::dart_tails() const {
    positions();
    return tails_.data();
}

const uint8_t* Rotation::dart_after() const {
    positions();
    return after_.data();
}

const VertexSet* Rotation::neighbours() const {
    positions();
    return adj_.data();
}

bool Rotation::lists_simple() const {
    positions();
    return simple_;
}

std::string decode_planar_code(std::string_view b, Rotation& out) {
    if (reference()) return plain::decode_planar_code(b, out);
    if (b.empty()) return "empty planar code";
    const int n = static_cast<unsigned char>(b[0]);
    if (n < 4) return "planar code with n = " + S(n);
    // Filled in place, with no call per vertex: out's arrays are sized
    // once (nb to the bytes, an upper bound, trimmed at the end) and keep
    // their storage from record to record.
    out.prepare(n, b.size());
    out.adj_.assign(n, VertexSet());
    int* first = out.first_.data();
    int* nb = out.nb_.data();
    uint8_t* at = out.at_.data();
    uint8_t* before = out.before_.data();
    uint8_t *tails = out.tails_.data(), *after = out.after_.data();
    VertexSet* adj = out.adj_.data();
    auto fail = [&out](std::string e) {
        out.clear();  // no half-decoded map is left behind
        return e;
    };
    size_t p = 1;
    int a = 0;  // darts so far
    bool simple = true;
    for (int v = 0; v < n; ++v) {
        const size_t from = p;
        for (; p < b.size() && b[p] != 0; ++p)
            if (static_cast<unsigned char>(b[p]) > n)
                return fail("planar code: neighbour " + S(static_cast<unsigned char>(b[p])) + " of vertex " + S(v + 1) + " > n = " + S(n));
        if (p >= b.size()) return fail("planar code truncated at vertex " + S(v + 1));
        if (p - from >= kNone) return fail("planar code: vertex " + S(v + 1) + " has degree " + S(static_cast<long>(p - from)) + " >= 255");
        first[v] = a;
        uint8_t i = 0;
        uint64_t low = 0;  // adj[v]'s first word, in a register: a store per entry would wait for the last
        int u = static_cast<unsigned char>(b[from]) - 1;  // the entry before, cyclically: first the list's last
        for (size_t q = p; q-- > from; ++i) {  // clockwise -> counter-clockwise
            const int w = static_cast<unsigned char>(b[q]) - 1;
            tails[a] = static_cast<uint8_t>(v);
            if (i > 0) after[a - 1] = static_cast<uint8_t>(w);
            nb[a++] = w;
            at[v * n + w] = i;  // the later index of a w listed twice, as positions() has it
            before[v * n + w] = static_cast<uint8_t>(u);
            u = w;
            if (w < 64) low |= uint64_t{1} << w;
            else adj[v].insert(w);
        }
        if (i > 0) after[a - 1] = static_cast<uint8_t>(nb[first[v]]);
        adj[v].w[0] = low;
        // Distinct entries other than v (all are in range) exactly when the
        // set has as many members as the list. (Not by reading `at` before
        // each write: those bytes were just cleared by wide stores, and a
        // byte load from a store in flight stalls.)
        simple = simple && !adj[v].contains(v) && adj[v].count() == static_cast<int>(p - from);
        ++p;  // the list's 0
    }
    first[n] = a;
    if (p != b.size()) return fail("planar code has " + S(static_cast<long>(b.size() - p)) + " trailing bytes");
    out.nb_.resize(a);
    out.simple_ = simple;
    out.positioned_ = true;
    return {};
}

std::string decode_breadth_first(std::string_view b, Rotation& out) {
    if (reference()) return plain::decode_breadth_first(b, out);
    if (b.empty()) return "empty record code";
    const int n = static_cast<unsigned char>(b[0]);
    if (n < 4 || n > 254) return "record code with n = " + S(n);
    const unsigned char* c = reinterpret_cast<const unsigned char*>(b.data());
    const size_t size = b.size();
    // Every list ends with 255, so a scan for the end of a list stops
    // inside the code once the last byte is one.
    if (c[size - 1] != 255) return "record code truncated (its last byte is not a list end)";
    // As decode_planar_code: arrays sized once, kept from record to record
    // (nb: one entry per byte, plus each list's first, an upper bound);
    // each neighbour set is written whole once its list is read.
    out.prepare(n, size + n);
    uint8_t *tails = out.tails_.data(), *after = out.after_.data();
    int* first = out.first_.data();
    int* nb = out.nb_.data();
    uint8_t* at = out.at_.data();
    uint8_t* before = out.before_.data();
    VertexSet* adj = out.adj_.data();
    auto fail = [&out](std::string e) {
        out.clear();
        return e;
    };
    int by[256];  // by[w]: the vertex whose list reached w (its list starts there)
    size_t p = 1;
    int a = 0, seen = 1;  // darts so far; vertices labelled so far
    bool simple = true;
    for (int q = 0; q < n; ++q) {
        if (q >= seen) return fail("record code: vertex " + S(q) + " is not reached before its list");
        if (p >= size) return fail("record code truncated at vertex " + S(q));
        first[q] = a;
        // q's neighbour set, word by word in locals, stored once at the end
        // (a copy of a whole VertexSet just after a word of it is written
        // waits for that store: a wide load cannot take a narrow store's
        // value on its way).
        uint64_t low = 0, high[3] = {0, 0, 0};
        uint8_t *row = at + q * n, *prev = before + q * n;
        int i = 0, last = 0, head = 0;  // last: the entry before (the first entry's is set at the list's end)
        auto put = [&](int w) {
            prev[w] = static_cast<uint8_t>(last);
            tails[a] = static_cast<uint8_t>(q);
            if (i == 0) head = w;
            else after[a - 1] = static_cast<uint8_t>(w);
            last = w;
            nb[a++] = w;
            row[w] = static_cast<uint8_t>(i++);  // wraps past degree 255, which fails below
            if (w < 64) low |= uint64_t{1} << w;
            else high[(w >> 6) - 1] |= uint64_t{1} << (w & 63);
        };
        if (q > 0) put(by[q]);
        for (; c[p] != 255; ++p) {
            const int x = c[p];
            const bool fresh = x == 0;
            const int w = fresh ? seen : seen - x;
            // One test for both faults: x > seen (w < 0) and a new vertex
            // beyond n (w = n).
            if (static_cast<unsigned>(w) >= static_cast<unsigned>(n))
                return fail(fresh ? "record code: vertex " + S(q) + " meets a new vertex beyond n = " + S(n)
                                  : "record code: vertex " + S(q) + " refers " + S(x) + " back, past vertex 0");
            by[fresh ? w : 255] = q;  // slot 255: a write that does nothing, instead of a branch
            seen += fresh;
            put(w);
        }
        ++p;  // the list's 255
        if (i >= kNone) return fail("record code: vertex " + S(q) + " has degree " + S(i) + " >= 255");
        if (i > 0) prev[head] = static_cast<uint8_t>(last), after[a - 1] = static_cast<uint8_t>(head);  // the cycle closes
        VertexSet& set = adj[q];
        set.w[0] = low, set.w[1] = high[0], set.w[2] = high[1], set.w[3] = high[2];
        const int members = (high[0] | high[1] | high[2]) == 0 ? VertexSet::count_word(low) : set.count();
        simple = simple && !(q < 64 ? low >> q & 1 : high[(q >> 6) - 1] >> (q & 63) & 1) && members == i;
    }
    first[n] = a;
    if (p != size) return fail("record code has " + S(static_cast<long>(size - p)) + " trailing bytes");
    out.nb_.resize(a);
    out.simple_ = simple;
    out.positioned_ = true;
    return {};
}

namespace {
/// The end of check_sphere, once every face is a triangle.
std::string euler_and_connectivity(const Rotation& r, bool connected) {
    const int n = static_cast<int>(r.size());
    if (!connected) {
        VertexSet start;
        start.insert(0);
        VertexSet reached;
        reach(r.neighbours(), n, start, VertexSet::first(n), reached);
        if (reached.count() != n) return "not connected";
    }
    const long e = r.darts() / 2, f = r.darts() / 3;
    if (n - e + f != 2) return "Euler characteristic " + S(n - e + f);
    return {};
}
}  // namespace

std::string check_sphere(const Rotation& r, bool connected) {
    if (reference()) return plain::check_sphere(r);
    const int n = static_cast<int>(r.size());
    if (n < 4) return "fewer than 4 vertices";
    if (n > 255) return S(n) + " vertices (at most 255)";
    const uint8_t* at = r.positions();  // at[v * n + w]: the index of w in r[v], or kNone
    for (int v = 0; v < n; ++v) {
        const long d = static_cast<long>(r[v].size());
        if (d < 3) return "vertex " + S(v) + " has degree " + S(d) + " < 3";
        if (d >= n) return "vertex " + S(v) + " has degree " + S(d) + " >= n = " + S(n) + ": an edge is doubled";
    }
    // When every list names distinct vertices in range other than its own
    // (known from building the positions), the face loop below need not
    // look for those three problems.
    const bool lists_ok = r.lists_simple();
    // The face rule (below) first over the predecessors table, one byte per
    // dart; only if it fails somewhere, again dart by dart for the message.
    if (lists_ok) {
        const uint8_t* before = r.predecessors();
        bool faces = true;
        // All darts in one loop: dart a is v -> w with v = tails[a], w =
        // nb[a] and x = after[a], and the rule asks pred_w(v) = x.
        const uint8_t *tails = r.dart_tails(), *after = r.dart_after();
        const int* nb = r.darts() ? r[0].data() : nullptr;
        for (long a = 0, e = r.darts(); a < e; ++a) faces &= before[nb[a] * n + tails[a]] == after[a];
        if (faces) return euler_and_connectivity(r, connected);
    }
    auto pos = [at, n](int v, int w) { return at[v * n + w]; };
    // Faces. The face left of the dart v->w goes on with w->pred_w(v),
    // pred_w(v) being the neighbour before v around w. Rule, at each dart:
    // pred_w(v) = succ_v(w), the neighbour after w around v. If it holds at
    // every dart, the face of v->w, with x = succ_v(w), runs
    //   v->w, w->x (the rule at v->w), x->v (at w->x: pred_x(w) = succ_w(x),
    //   which is v as x = pred_w(v)), v->w (pred_v(x) = w as x = succ_v(w)):
    // every face is a triangle, F = darts / 3, and every link is a cycle
    // (w and succ_v(w) are adjacent). If it fails somewhere, that face is
    // not the triangle v, w, succ_v(w), and the message says so.
    for (int v = 0; v < n; ++v) {
        const Rotation::List l = r[v];
        const int d = static_cast<int>(l.size());
        for (int i = 0; i < d; ++i) {
            const int w = l[i], x = l[i + 1 == d ? 0 : i + 1];
            if (!lists_ok) {  // then the first problem in list order, as if looked for at every dart
                if (w < 0 || w >= n) return "vertex " + S(v) + " lists " + S(w) + ", out of range";
                if (w == v) return "loop at vertex " + S(v);
                if (pos(v, w) != i) return "double edge " + S(v) + "-" + S(w);  // w is listed again later
            }
            const int j = pos(w, v);
            if (j == kNone) return "edge " + S(v) + "-" + S(w) + " is not listed at " + S(w);
            const Rotation::List lw = r[w];
            if (lw[j == 0 ? lw.size() - 1 : j - 1] != x)
                return "the face left of " + S(v) + "->" + S(w) + " is not the triangle " + S(v) + ", " + S(w) + ", " + S(x);
        }
    }
    return euler_and_connectivity(r, connected);
}

int max_degree(const Rotation& r) {
    size_t m = 0;
    for (size_t v = 0; v < r.size(); ++v) m = std::max(m, r[v].size());
    return static_cast<int>(m);
}

std::string signature(const Rotation& r) {
    std::vector<int> c(std::max(3, max_degree(r) - 2), 0);
    for (size_t v = 0; v < r.size(); ++v) ++c[r[v].size() - 3];
    std::string s = "(";
    for (size_t i = 0; i < c.size(); ++i) {
        if (i) s += ',';
        s += S(c[i]);
    }
    return s + ")";
}

std::string type_class(const Rotation& r) {
    std::vector<size_t> odd;
    for (size_t v = 0; v < r.size(); ++v)
        if (r[v].size() != 4) odd.push_back(r[v].size());
    if (odd.empty()) return "regular";
    if (odd.size() >= 3) return "node";
    if (odd.size() == 2 && odd[0] == odd[1]) return "curve";
    return "anomaly";
}

std::string graph6(const Rotation& r) {
    const int n = static_cast<int>(r.size());
    std::string s;
    if (n < 63) s += static_cast<char>(63 + n);
    else s += {static_cast<char>(126), static_cast<char>(63 + (n >> 12 & 63)), static_cast<char>(63 + (n >> 6 & 63)),
               static_cast<char>(63 + (n & 63))};
    int acc = 0, bits = 0;
    for (int j = 1; j < n; ++j)
        for (int i = 0; i < j; ++i) {
            acc = acc << 1 | (index_of(r[i], j) >= 0);
            if (++bits == 6) s += static_cast<char>(63 + acc), acc = bits = 0;
        }
    if (bits) s += static_cast<char>(63 + (acc << (6 - bits)));
    return s;
}

namespace {
/// The sides of the cycle c: `on` its vertices, `left` and `right` the
/// vertices reached from its left and right wedges (at c_i, left runs ccw
/// from c_{i+1} to c_{i-1}, right the other way) without crossing it; ""
/// or the problem (not a simple cycle of r, or its two sides meet).
/// Precondition: check_sphere(r) is "".
std::string cycle_sides(const Rotation& r, const std::vector<int>& c, VertexSet& on, VertexSet& left, VertexSet& right) {
    const int n = static_cast<int>(r.size()), k = static_cast<int>(c.size());
    if (k < 3) return "cycle of length " + S(k);
    VertexSet cycle;  // a local, and its first word in a register: see the seeds below
    uint64_t low = 0;
    for (int i = 0; i < k; ++i) {
        const int v = c[i];
        if (v < 0 || v >= n) return "cycle vertex " + S(v) + " out of range";
        const bool repeated = v < 64 ? low >> v & 1 : cycle.contains(v);
        if (repeated) return "cycle vertex " + S(v) + " repeated";
        if (v < 64) low |= uint64_t{1} << v;
        else cycle.insert(v);
    }
    on.w[0] = low, on.w[1] = cycle.w[1], on.w[2] = cycle.w[2], on.w[3] = cycle.w[3];  // word by word: see reach
    const uint8_t* at = r.positions();
    for (int i = 0; i < k; ++i)
        if (at[c[i] * n + c[i + 1 == k ? 0 : i + 1]] == kNone) return "cycle edge " + S(c[i]) + "-" + S(c[i + 1 == k ? 0 : i + 1]) + " missing";
    // One walk around each cycle vertex v, counter-clockwise from the
    // cycle's next vertex: the neighbours before the previous one are left
    // of the cycle, those after it right (chords, on the cycle, are taken
    // out after).
    VertexSet seeds[2];
    for (int i = 0; i < k; ++i) {
        const int v = c[i], next = c[i + 1 == k ? 0 : i + 1], prev = c[i == 0 ? k - 1 : i - 1];
        const Rotation::List l = r[v];
        const int d = static_cast<int>(l.size());
        int side = 0;
        // Up to 64 vertices the two seed words stay in registers (a set
        // word updated in memory, entry after entry, waits on itself).
        uint64_t in_left = 0, in_right = 0;
        for (int t = 1, j = at[v * n + next]; t < d; ++t) {
            j = j + 1 == d ? 0 : j + 1;
            const int w = l[j];
            if (w == prev) side = 1;
            else if (w >= 64) seeds[side].insert(w);
            else (side ? in_right : in_left) |= uint64_t{1} << w;
        }
        seeds[0].w[0] |= in_left, seeds[1].w[0] |= in_right;
    }
    VertexSet inside = VertexSet::first(n);
    for (int j = 0; j < 4; ++j) inside.w[j] &= ~on.w[j], seeds[0].w[j] &= ~on.w[j], seeds[1].w[j] &= ~on.w[j];
    reach(r.neighbours(), n, seeds[0], inside, left);
    reach(r.neighbours(), n, seeds[1], inside, right);
    for (int j = 0; j < 4; ++j)
        if (left.w[j] & right.w[j]) return "the cycle does not separate";
    return {};
}
}  // namespace

std::string split_sides(const Rotation& r, const std::vector<int>& c, int& left, int& right) {
    if (reference()) return plain::split_sides(r, c, left, right);
    VertexSet on, l, rt;
    std::string e = cycle_sides(r, c, on, l, rt);
    left = l.count(), right = rt.count();
    if (e.empty() && left + right + static_cast<int>(c.size()) != static_cast<int>(r.size())) e = "the cycle does not separate";
    return e;
}

std::string split(const Rotation& r, const std::vector<int>& c, Rotation& left, Rotation& right) {
    const int n = static_cast<int>(r.size()), k = static_cast<int>(c.size());
    std::vector<int> pos(n, -1), side(n, -1);  // side: 0 on the cycle, 1 left, 2 right
    if (reference()) {
        if (std::string e = plain::cycle_sides(r, c, side); !e.empty()) return e;
    } else {
        VertexSet on, sides[2];
        if (std::string e = cycle_sides(r, c, on, sides[0], sides[1]); !e.empty()) return e;
        for (int v = 0; v < n; ++v) side[v] = on.contains(v) ? 0 : sides[0].contains(v) ? 1 : sides[1].contains(v) ? 2 : -1;
    }
    for (int i = 0; i < k; ++i) pos[c[i]] = i;
    for (int s = 1; s <= 2; ++s) {
        Rotation& out = s == 1 ? left : right;
        std::vector<int> map(n, -1);
        int m = 0;
        for (int v = 0; v < n; ++v)
            if (side[v] == 0 || side[v] == s) map[v] = m++;
        const int apex = m;
        out.clear();  // keeps its storage when out is reused
        for (int v = 0; v < n; ++v) {  // in increasing v, so in increasing map[v]
            if (map[v] < 0) continue;
            out.add_vertex();
            if (side[v] == s) {
                for (int w : r[v]) out.push_back(map[w]);
                continue;
            }
            const int i = pos[v], nx = c[(i + 1) % k], pv = c[(i + k - 1) % k];
            const int from = s == 1 ? nx : pv, to = s == 1 ? pv : nx;
            const int d = static_cast<int>(r[v].size());
            for (int j = index_of(r[v], from);; j = (j + 1) % d) {
                out.push_back(map[r[v][j]]);
                if (r[v][j] == to) break;
            }
            out.push_back(apex);
        }
        out.add_vertex();
        for (int i = 0; i < k; ++i) out.push_back(map[c[s == 1 ? k - 1 - i : i]]);
    }
    return {};
}

std::string relabel(const Rotation& r, const std::vector<int>& map, Rotation& out) {
    const int n = static_cast<int>(r.size());
    if (static_cast<int>(map.size()) != n) return "vertex map has " + S(static_cast<long>(map.size())) + " entries for " + S(n) + " vertices";
    std::vector<int> from(n, -1);  // from[map[v]] = v
    for (int v = 0; v < n; ++v) {
        if (map[v] < 0 || map[v] >= n || from[map[v]] >= 0) return "vertex map is not a permutation (entry " + S(v) + ")";
        from[map[v]] = v;
    }
    out.clear();
    for (int u = 0; u < n; ++u) {
        out.add_vertex();
        for (int w : r[from[u]]) out.push_back(map[w]);
    }
    return {};
}

bool same_map_up_to_reversal(const Rotation& a, const Rotation& b) {
    if (a.size() != b.size()) return false;
    // dir = +1: a[v] is a cyclic rotation of b[v]; dir = -1: of b[v] reversed.
    auto matches = [&](int dir) {
        for (size_t v = 0; v < a.size(); ++v) {
            const auto x = a[v], y = b[v];
            const int d = static_cast<int>(x.size());
            if (static_cast<int>(y.size()) != d) return false;
            const int s = index_of(x, y[0]);
            if (s < 0) return false;
            for (int i = 1; i < d; ++i)
                if (x[((s + dir * i) % d + d) % d] != y[i]) return false;
        }
        return true;
    };
    return matches(1) || matches(-1);
}

namespace {
/// The keys of the roots at v (least_roots), for a vertex of degree d
/// <= 8: key(v, i, ccw) and key(v, i, cw) are rotations of two numbers,
/// the degrees of v's neighbours read from r[v][0] counter-clockwise and
/// clockwise, a byte each, the first the most significant. Built with d =
/// 0 (a degree above 8, where least_roots keys nothing), every key is 0.
struct RootKeys {
    uint64_t ccw = 0, cw = 0, mask = 0;
    int bits = 0;
    RootKeys(const Rotation& r, int v, int d) : bits(8 * d) {
        const Rotation::List l = r[v];
        uint8_t g[8];
        for (int t = 0; t < d; ++t) g[t] = static_cast<uint8_t>(r[l[t]].size());
        for (int t = 0; t < d; ++t) ccw = ccw << 8 | g[t], cw = cw << 8 | g[t == 0 ? 0 : d - t];
        mask = bits == 64 ? ~uint64_t{0} : (uint64_t{1} << bits) - 1;
    }
    static uint64_t rotate(uint64_t x, int s, int bits, uint64_t mask) { return s == 0 ? x : ((x << s) | (x >> (bits - s))) & mask; }
    /// The key from r[v][i]: counter-clockwise, the sequence from entry i
    /// on; clockwise, the reversed sequence from its entry (d - i) % d on.
    uint64_t at(int i, int dir) const {
        if (bits == 0) return 0;
        const int d = bits / 8;
        return dir > 0 ? rotate(ccw, 8 * i, bits, mask) : rotate(cw, 8 * ((d - i) % d), bits, mask);
    }
};

/// The roots of the canonical code in each orientation o (0: ccw, 1: cw):
/// the darts (v, i) such that v has the least degree d and the degrees of
/// v's d neighbours, read from r[v][i] in direction o, form the least
/// sequence; key[o] is that sequence as a number (one byte per degree, the
/// first the most significant), so that keys compare as the sequences do.
/// An isomorphism maps these roots onto the other map's, a reflection
/// swapping the orientations, so the keys and root sets are invariants.
/// d <= 5 in a sphere triangulation (Euler's formula: some degree is at
/// most 5) and degrees < n <= 255 fit a byte; for a larger d (no sphere)
/// the key is 0 and every dart at a vertex of degree d is a root.
void least_roots(const Rotation& r, uint64_t key[2], std::vector<std::pair<int, int>> roots[2]) {
    const int n = static_cast<int>(r.size());
    size_t dmin = r.empty() ? 0 : r[0].size();
    for (int v = 0; v < n; ++v) dmin = std::min(dmin, r[v].size());
    const int d = static_cast<int>(dmin), keyed = d <= 8 ? d : 0;
    for (int o = 0; o < 2; ++o) key[o] = ~uint64_t{0}, roots[o].clear();
    for (int v = 0; v < n; ++v) {
        if (static_cast<int>(r[v].size()) != d) continue;
        const RootKeys keys(r, v, keyed);
        for (int i = 0; i < d; ++i)
            for (int o = 0; o < 2; ++o) {
                const uint64_t k = keys.at(i, o ? -1 : +1);
                if (k < key[o]) key[o] = k, roots[o].clear();
                if (k == key[o]) roots[o].emplace_back(v, i);
            }
    }
}

/// The least BFS code over the roots of orientation o, into best, and how
/// many roots attain it (a code determines the map from its root, so these
/// roots are one orbit of the orientation-keeping automorphisms).
long least_code(const Rotation& r, const std::vector<std::pair<int, int>>& roots, int o, std::vector<uint8_t>& best) {
    thread_local std::vector<uint8_t> cur;
    long count = 0;
    best.clear();
    for (auto [v, i] : roots) {
        const int c = bfs_code(r, v, i, o ? -1 : 1, cur, best.empty() ? nullptr : &best);
        if (best.empty() || c < 0) best.swap(cur), count = 0;
        if (c <= 0) ++count;
    }
    return count;
}
}  // namespace

// The canonical code: the least key over both orientations, then the least
// BFS code over the roots with that key. Both are invariants, and a BFS
// code determines the map, so two triangulations have equal codes exactly
// when they are isomorphic (a reflection included). (Before the key, every
// dart at a vertex of least degree was a root: the key makes it fast, not
// right.)

void canonical_code(const Rotation& r, std::vector<uint8_t>& code) {
    if (reference()) return plain::canonical_code(r, code);
    uint64_t key[2];
    thread_local std::vector<std::pair<int, int>> roots[2];
    thread_local std::vector<uint8_t> cur;
    least_roots(r, key, roots);
    code.clear();
    for (int o = 0; o < 2; ++o) {
        if (key[o] != std::min(key[0], key[1])) continue;
        for (auto [v, i] : roots[o])  // one search over both orientations' roots, each code bounded by the least so far
            if (bfs_code(r, v, i, o ? -1 : 1, cur, code.empty() ? nullptr : &code) < 0) code.swap(cur);  // unbounded: -1
    }
}

void symmetry(const Rotation& r, long& aut, bool& chiral, std::vector<uint8_t>* code) {
    if (reference()) return plain::symmetry(r, aut, chiral, code);
    uint64_t key[2];
    thread_local std::vector<std::pair<int, int>> roots[2];
    thread_local std::vector<uint8_t> best[2];
    least_roots(r, key, roots);
    long count[2];
    for (int o = 0; o < 2; ++o) count[o] = least_code(r, roots[o], o, best[o]);
    // A reflection maps one orientation's roots onto the other's: the map
    // is achiral exactly when both orientations give the same key and code.
    chiral = key[0] != key[1] || best[0] != best[1];
    aut = chiral ? count[0] : count[0] + count[1];
    if (code) *code = key[0] != key[1] ? best[key[0] < key[1] ? 0 : 1] : std::min(best[0], best[1]);
}

namespace {
/// Compares bfs_code(r, v0, i0, dir) with r's own code (its lists in label
/// order, 1-based, each ended by 0), building the former only while the two
/// agree: -1 smaller, 0 equal, 1 larger. The own code's list of vertex q is
/// r[q] itself, so nothing is built for it. r is a sphere triangulation
/// (check_sphere).
int compare_with_own_code(const Rotation& r, int v0, int i0, int dir) {
    const int n = static_cast<int>(r.size());  // <= 255 (check_sphere)
    uint8_t num[256], order[256], start[256];
    std::memset(num, 0, static_cast<size_t>(n));
    const uint8_t* at = r.positions();
    int seen = 1;
    order[0] = static_cast<uint8_t>(v0), start[0] = static_cast<uint8_t>(i0), num[v0] = 1;
    for (int q = 0; q < seen; ++q) {
        const int v = order[q];
        const Rotation::List l = r[v], own = r[q];
        const int d = static_cast<int>(l.size()), od = static_cast<int>(own.size());
        for (int t = 0, j = start[q]; t < d; ++t, j = dir > 0 ? (j + 1 == d ? 0 : j + 1) : (j == 0 ? d - 1 : j - 1)) {
            const int w = l[j];
            if (!num[w]) order[seen] = static_cast<uint8_t>(w), start[seen] = at[w * n + v], num[w] = static_cast<uint8_t>(++seen);
            if (t == od) return 1;  // the own list ends (its 0) where this one goes on
            if (num[w] != own[t] + 1) return num[w] < own[t] + 1 ? -1 : 1;
        }
        if (d < od) return -1;  // this list ends first: its 0 is the smaller entry
    }
    return 0;  // both codes list every vertex: one map, seen from two roots
}

}  // namespace

std::string check_canonical_labelling(const Rotation& r) {
    const int n = static_cast<int>(r.size());
    // The own code is bfs_code(r, 0, 0, +1) exactly when a breadth-first
    // search from dart (0, 0) numbers every vertex by its own label and
    // enters each vertex's list at its first entry: the new vertices are
    // met in label order (a new one is the next label, `seen`), and the
    // list of q > 0 starts with the vertex that reached it.
    thread_local std::vector<int> by_s;
    by_s.assign(n, -1);
    int* by = by_s.data();  // by[w]: the vertex whose list reached w
    int seen = 1;
    for (int q = 0; q < n; ++q) {
        const Rotation::List l = r[q];
        if (q >= seen) return "vertex " + S(q) + " is not reached before its list (not labelled breadth-first)";
        if (q > 0 && l[0] != by[q])
            return "the list of vertex " + S(q) + " starts at " + S(l[0]) + ", not at " + S(by[q]) + ", which reached it (not labelled breadth-first)";
        for (int w : l) {
            if (w < seen) continue;
            if (w != seen) return "vertex " + S(q) + " reaches " + S(w) + " before " + S(seen) + " (not labelled breadth-first)";
            by[w] = q, ++seen;
        }
    }
    return check_least_root(r);
}

std::string check_least_root(const Rotation& r) {
    if (reference()) return plain::check_least_root(r);
    const int n = static_cast<int>(r.size());
    // The least key: vertex 0 has the least degree d, and its key from
    // dart 0 counter-clockwise is the least over every dart at a vertex of
    // degree d, in both directions. Roots of the same key compete on their
    // codes (canonical_code takes the least).
    // (A degree above 8 has no key: every root there competes, as in
    // least_roots; a sphere has a degree <= 5.)
    // The vertices of degree d as a set, built without a branch per vertex
    // (which vertices they are is data: a branch would mispredict), then
    // visited in order.
    const int d = static_cast<int>(r[0].size());
    VertexSet of_least;
    bool smaller = false;
    for (int base = 0; base < n; base += 64) {
        uint64_t word = 0;
        for (int v = base; v < std::min(n, base + 64); ++v) {
            const int dv = static_cast<int>(r[v].size());
            smaller |= dv < d;
            word |= static_cast<uint64_t>(dv == d) << (v - base);
        }
        of_least.w[base / 64] = word;
    }
    if (smaller)
        for (int v = 1; v < n; ++v)
            if (static_cast<int>(r[v].size()) < d) return "vertex " + S(v) + " has a smaller degree than the root, vertex 0";
    const int keyed = d <= 8 ? d : 0;
    const uint64_t least = RootKeys(r, 0, keyed).at(0, +1);
    for (int word = 0; word < 4; ++word)
        for (uint64_t bits = of_least.w[word]; bits; bits &= bits - 1) {
            const int v = 64 * word + __builtin_ctzll(bits);
            const RootKeys keys(r, v, keyed);
            for (int i = 0; i < d; ++i)
                for (int dir = 1; dir >= -1; dir -= 2) {
                    if (v == 0 && i == 0 && dir > 0) continue;  // the root itself
                    const uint64_t k = keys.at(i, dir);
                    if (k > least) continue;
                    if (k < least || compare_with_own_code(r, v, i, dir) < 0)
                        return "the root " + S(v) + "->" + S(r[v][i]) + (dir > 0 ? "" : " (mirrored)") +
                               " gives a smaller code than vertex 0's (not the canonical labelling)";
                }
        }
    return {};
}

uint64_t code_hash(const std::vector<uint8_t>& c) { return code_hash(c.data(), c.size()); }

uint64_t code_hash(const uint8_t* c, size_t size) {
    // 8 bytes at a time (the last word padded with zeros, the length mixed
    // in), each word multiplied in; then a final mix.
    uint64_t h = 1469598103934665603ull ^ size;
    size_t i = 0;
    for (; i + 8 <= size; i += 8) {
        uint64_t w;
        std::memcpy(&w, c + i, 8);
        h = (h ^ w) * 0x9e3779b97f4a7c15ull;
        h ^= h >> 29;
    }
    uint64_t w = 0;
    if (i < size) std::memcpy(&w, c + i, size - i);
    h = (h ^ w) * 0x9e3779b97f4a7c15ull;
    h ^= h >> 33;
    h *= 0xff51afd7ed558ccdull;
    h ^= h >> 33;
    return h;
}

}  // namespace verify
