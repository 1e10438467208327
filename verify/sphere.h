// sphere.h - the verifier's own sphere triangulations (trusted base).
//
// Written independently of src/: a rotation system as counter-clockwise
// neighbour lists, the planar_code reader, the validity checks, the split
// along a cycle (the numbering convention of results/SCHEMA.md), graph6, and
// a canonical code for embedded maps. Nothing here searches: every function
// runs in time polynomial in n, without backtracking.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace verify {

/// A set of vertices 0..255 (the verifier's bound on n), four 64-bit
/// words: vertex v is bit v % 64 of word v / 64. The floods below (which
/// vertices a set reaches) work on these a word at a time.
struct VertexSet {
    uint64_t w[4] = {0, 0, 0, 0};
    void insert(int v) { w[v >> 6] |= uint64_t{1} << (v & 63); }
    bool contains(int v) const { return w[v >> 6] >> (v & 63) & 1; }
    bool empty() const { return (w[0] | w[1] | w[2] | w[3]) == 0; }
    int count() const {
        return (w[1] | w[2] | w[3]) == 0 ? count_word(w[0]) : count_word(w[0]) + count_word(w[1]) + count_word(w[2]) + count_word(w[3]);
    }
    /// Bits set in x, summed in place (the classic SWAR count):
    /// __builtin_popcountll is a library call without -mpopcnt, which
    /// Debian's baseline lacks.
    static int count_word(uint64_t x) {
        x -= x >> 1 & 0x5555555555555555ull;
        x = (x & 0x3333333333333333ull) + (x >> 2 & 0x3333333333333333ull);
        x = (x + (x >> 4)) & 0x0f0f0f0f0f0f0f0full;
        return static_cast<int>(x * 0x0101010101010101ull >> 56);
    }
    /// The vertices 0..n-1 (n <= 256).
    static VertexSet first(int n);
};

/// A rotation system as flat arrays: the neighbours of vertex v,
/// counter-clockwise, are nb[first[v]] .. nb[first[v + 1] - 1], and rot[v]
/// views them (a read-only list: size(), [i], begin(), end(), data()).
///
///     first = 0       d0      d0+d1   ...     darts
///     nb    = |-- v = 0 --|-- v = 1 --| ... |-- v = n-1 --|
///
/// It is built vertex by vertex: add_vertex() opens the next vertex's list
/// and push_back(w) appends w to it, or add_vertex(d) gives a list of d
/// entries to fill. clear() keeps the storage, so a Rotation reused from
/// record to record allocates nothing.
class Rotation {
public:
    struct List {
        const int *b, *e;
        size_t size() const { return static_cast<size_t>(e - b); }
        const int& operator[](size_t i) const { return b[i]; }
        const int* begin() const { return b; }
        const int* end() const { return e; }
        const int* data() const { return b; }
    };
    size_t size() const { return first_.size() - 1; }
    bool empty() const { return size() == 0; }
    List operator[](size_t v) const { return {nb_.data() + first_[v], nb_.data() + first_[v + 1]}; }
    /// Number of darts (the sum of the degrees).
    long darts() const { return static_cast<long>(nb_.size()); }
    void clear() { first_.assign(1, 0), nb_.clear(), positioned_ = false; }
    void add_vertex() { first_.push_back(first_.back()), positioned_ = false; }
    /// Appends a vertex of degree d; returns its list, d entries to be written.
    int* add_vertex(size_t d) {
        first_.push_back(first_.back() + static_cast<int>(d)), nb_.resize(nb_.size() + d), positioned_ = false;
        return nb_.data() + nb_.size() - d;
    }
    /// Appends w to the last vertex's list. Precondition: add_vertex() was called.
    void push_back(int w) { nb_.push_back(w), ++first_.back(), positioned_ = false; }

    /// The positions table, for O(1) lookups: at[v * n + w] = the index of
    /// w in rot[v], or kNoPosition (n^2 bytes). Built on the first call
    /// after a change and kept, so a Rotation must not be shared between
    /// threads before its first call. Precondition: every degree is below
    /// kNoPosition (check_sphere checks that before its call); a neighbour
    /// out of range is left out. Cost O(n^2) to build, then O(1).
    static constexpr uint8_t kNoPosition = 255;
    const uint8_t* positions() const;
    /// The predecessors table: before[v * n + w] = the neighbour listed
    /// just before w in rot[v] (cyclically), or kNoPosition where w is not
    /// listed; meaningful where lists_simple() (a w listed twice may have
    /// either entry's). Built and kept with positions(), n^2 bytes. The
    /// face rule of check_sphere reads it: one byte per dart.
    const uint8_t* predecessors() const;
    /// The darts as flat arrays, for loops over all darts at once (a loop
    /// per vertex mispredicts its end at every vertex): dart a, 0 <= a <
    /// darts(), is the entry nb[a] of the list of tails[a], and after[a] is
    /// the entry after it in that list, cyclically. Built and kept with
    /// positions(), a byte each (kNoPosition for an entry out of range).
    ///
    ///     nb     = | w0 w1 w2 | x0 x1 x2 x3 | ...
    ///     tails  = | 0  0  0  | 1  1  1  1  | ...
    ///     after  = | w1 w2 w0 | x1 x2 x3 x0 | ...
    const uint8_t* dart_tails() const;
    const uint8_t* dart_after() const;
    /// The neighbour sets: neighbours()[v] holds every w listed in rot[v]
    /// (in range). Built and kept with positions(), at n * 32 bytes.
    const VertexSet* neighbours() const;
    /// Whether every list names distinct vertices in range other than its
    /// own vertex (no loop, no double edge). Built and kept with positions().
    bool lists_simple() const;

private:
    std::vector<int> first_{0}, nb_;
    mutable std::vector<uint8_t> at_, before_, tails_, after_;
    mutable std::vector<VertexSet> adj_;
    mutable bool positioned_ = false, simple_ = false;
    /// For the decoders: n + 1 list starts, at least `darts` entries in nb
    /// and the dart arrays (kept from record to record), and the position
    /// and predecessor tables cleared. The neighbour sets are sized, not
    /// cleared: each decoder writes them its own way.
    void prepare(int n, size_t darts);
    friend std::string decode_planar_code(std::string_view bytes, Rotation& out);
    friend std::string decode_breadth_first(std::string_view bytes, Rotation& out);
};

/// Decode binary planar_code (1-based, clockwise lists, no header), with
/// out's positions and neighbour sets (in the same pass). Returns an empty
/// string on success, else what is wrong. Cost O(n^2 + darts).
std::string decode_planar_code(std::string_view bytes, Rotation& out);

/// Decode a theorem-stream record's code (src/certify/certificate_stream.h): n
/// (4..254), then, for each vertex in turn, its counter-clockwise list
/// from the dart by which a breadth-first search from dart (0, 0) reached
/// it, without that dart's entry (vertex 0: its whole list), each entry 0
/// for a vertex not met before (it takes the next label) or seen - w for
/// an earlier vertex w (seen: the vertices labelled so far), each list
/// ended by 255. With out's positions and neighbour sets, as
/// decode_planar_code. A rotation decoded so is connected and labelled
/// breadth-first from dart (0, 0) counter-clockwise: its own code (its
/// lists, 1-based, each ended by 0) is that root's bfs code. Returns an
/// empty string on success, else what is wrong. Cost O(n^2 + darts).
std::string decode_breadth_first(std::string_view bytes, Rotation& out);

/// "" if rot is a sphere triangulation with minimum degree 3 (simple,
/// connected, all faces triangles, Euler characteristic 2, links are
/// cycles), else the first problem found. With `connected` (rot came
/// from decode_breadth_first, which reaches every vertex), connectivity
/// is not looked for again.
std::string check_sphere(const Rotation& rot, bool connected = false);

/// Counts by degree from 3, at least three entries: "(0,2,8,1)".
std::string signature(const Rotation& rot);
/// regular | curve | node | anomaly (as in results/SCHEMA.md).
std::string type_class(const Rotation& rot);
int max_degree(const Rotation& rot);

/// graph6 of the graph of rot, vertices as labelled.
std::string graph6(const Rotation& rot);

/// "" and the two children if `cycle` is a simple cycle of rot, else the
/// problem. Child numbering: kept vertices in increasing order, then the
/// apex; child 1 lies left of the directed cycle. Precondition:
/// check_sphere(rot) is "".
std::string split(const Rotation& rot, const std::vector<int>& cycle, Rotation& left, Rotation& right);

/// "" and the number of vertices strictly left and right of the directed
/// cycle if `cycle` is a simple cycle of rot that separates it (as split(),
/// without building the children, which have left + k + 1 and right + k + 1
/// vertices), else the problem. Precondition: check_sphere(rot) is "".
/// Cost O(n + E).
std::string split_sides(const Rotation& rot, const std::vector<int>& cycle, int& left, int& right);

/// Relabel by map (map[v] = new label); "" or the problem (not a permutation).
std::string relabel(const Rotation& rot, const std::vector<int>& map, Rotation& out);

/// Same labelled map, or the same with every rotation reversed.
bool same_map_up_to_reversal(const Rotation& a, const Rotation& b);

/// The least breadth-first code over both orientations, from the roots at
/// vertices of least degree whose neighbours' degrees, read from the root
/// dart on, form the least sequence over both orientations (sphere.cpp,
/// least_roots): equal for two triangulations exactly when they are
/// isomorphic as unoriented maps. Precondition: check_sphere(rot) is "".
/// Cost O(n + E) per root tried. Writes into `code` (reusing its storage).
void canonical_code(const Rotation& rot, std::vector<uint8_t>& code);
/// Number of (dart, orientation) roots attaining the least codes: |Aut|
/// with reflections; and whether the map is chiral. With `code`, also the
/// canonical code (as canonical_code, from the same pass).
void symmetry(const Rotation& rot, long& aut, bool& chiral, std::vector<uint8_t>* code = nullptr);

/// "" if rot is labelled by its own canonical code, else the problem: if
/// canonical_code(rot) is rot's own code, rot's counter-clockwise lists in
/// label order, 1-based, each ended by 0. Then vertex 0 is the root, each
/// vertex's list starts at the dart by which the breadth-first search
/// reached it, the vertices are numbered in the order reached, and no
/// other root (of least key, in either orientation) gives a smaller code.
/// The theorem stream's records are labelled so (certificate_stream.h),
/// which makes checking a record's canonical code cheap: its own code is
/// read off, and every other root's code is built only while it agrees
/// with it (a few entries each). Precondition: check_sphere(rot) is "".
/// Cost O(n + E), plus a bounded code per other root of least key.
std::string check_canonical_labelling(const Rotation& rot);
/// The second half of check_canonical_labelling, for a rotation labelled
/// breadth-first from dart (0, 0) counter-clockwise (decode_breadth_first
/// gives one): "" if no other root of least key gives a smaller code than
/// that root's, else the problem. Precondition: check_sphere(rot) is "".
std::string check_least_root(const Rotation& rot);

/// A 64-bit hash of a canonical code (FNV-1a, then a final mix). Equal
/// types have equal hashes; the duplicate checks report equal hashes as a
/// duplicate, so a collision can only raise a false alarm.
uint64_t code_hash(const std::vector<uint8_t>& code);
/// The same hash of any bytes (code_hash(c) is code_hash(c.data(), c.size())).
uint64_t code_hash(const uint8_t* bytes, size_t size);

}  // namespace verify
