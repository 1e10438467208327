// generator.h - isomorph-free generation of sphere triangulations with
// minimum degree 3 (every node type), by McKay's canonical construction path.
//
// Method
// ------
// Every triangulation with n >= 5 vertices and minimum degree 3 reduces to
// one with n - 1 vertices by deleting a vertex x of degree 3, 4 or 5 and
// re-triangulating its link (Batagelj's theorem; the counts test confirms
// it against OEIS A000109):
//
//   R3  x of degree 3, neighbours a b c           -> face (a, b, c)
//   R4  x of degree 4, neighbours p0 p1 p2 p3     -> diagonal p_j p_{j+2}
//   R5  x of degree 5, neighbours p0 .. p4        -> fan p_j p_{j+2}, p_j p_{j+3}
//
// valid when the new edges are not edges already and no neighbour drops
// below degree 3. The generator runs the inverse operations E3 (insert a
// vertex into a face), E4 (replace an edge by a degree-4 vertex) and E5
// (replace two consecutive edges at a vertex of degree >= 4 by a degree-5
// vertex), starting from the tetrahedron. A child is kept only when the
// reduction that undoes its expansion is the canonical reduction of the
// child: the smallest degree k that has a valid reduction, then the largest
// neighbour-degree invariant, then the smallest breadth-first map code (see
// canonical.h's map_code) over the darts the reduction determines. The
// expansions of a parent are taken up to the parent's automorphism group
// (computed from the same codes), so every class is produced exactly once,
// with memory that does not grow with the output (depth-first, in place).
//
// Output order is deterministic: the generation tree is cut at a split level
// L (the smallest n with at least 2048 classes per part, or N; with m > 1
// parts at most the largest L with m A000109(L) <= A000109(N) / 16, since
// every part replays the tree above L: split_level in generator.cpp). First come the
// classes with n < L in depth-first order, then the subtrees of the level-L
// nodes one after another, each in depth-first order. Parts (--part i/m) take
// every m-th level-L subtree; threads process subtrees in parallel and their
// outputs are written in subtree order, so the output is byte-identical for
// any number of threads.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "option_range.h"
#include "signature.h"
#include "triangulation.h"

namespace hexnode {

/// The largest vertex count the generator supports (adjacency bitmasks are
/// 64 bits wide).
constexpr int kGeneratorMaxN = 64;

/// A read-only view of the triangulation currently generated: ccw rotation
/// lists in fixed-size arrays. Valid only during the callback.
struct GeneratedMap {
    int n = 0;
    uint8_t deg[kGeneratorMaxN];
    uint8_t adj[kGeneratorMaxN][kGeneratorMaxN];
    uint64_t nbr[kGeneratorMaxN];  // adjacency bitmasks

    int max_degree() const;
    Triangulation to_triangulation() const;
    /// The same into `out`, reusing its storage (no allocation once warm).
    void to_triangulation(Triangulation& out) const;
    /// The other way: t's rotation (same labels, same list order) into this
    /// map. Throws std::logic_error when t has more than kGeneratorMaxN
    /// vertices. Cost O(n + darts).
    void assign(const Triangulation& t);
    /// Append binary planar_code (clockwise lists, no header).
    void append_planar_code(std::string& out) const;
    /// Its length in bytes (1 + n + darts = 7n - 11, the map being a
    /// sphere triangulation), and the code written at out (exactly that
    /// many bytes, nothing past them; returns the end). Cost O(n).
    size_t planar_code_size() const;
    char* write_planar_code(char* out) const;
};

/// The accepted ranges of GeneratorOptions' numbers: check_options() throws
/// InputError naming the field outside them (option_range.h); min_n lies in
/// 4..max_n, max_degree is 0 (no bound) or in kGeneratorMaxDegree, part in
/// 0..parts - 1.
inline constexpr OptionRange<int> kGeneratorN{"GeneratorOptions::max_n", 4, kGeneratorMaxN};
inline constexpr OptionRange<int> kGeneratorMaxDegree{"GeneratorOptions::max_degree", 3, kGeneratorMaxN - 1};
inline constexpr OptionRange<int> kGeneratorParts{"GeneratorOptions::parts", 1, 1000000};
inline constexpr OptionRange<int> kThreads{"threads", 1, 256};  ///< worker threads, wherever a library takes them

struct GeneratorOptions {
    int min_n = 4;           ///< M: smallest n reported (4 <= M <= N)
    int max_n = 4;           ///< N: largest n generated (4 <= N <= kGeneratorMaxN)
    int max_degree = 0;      ///< D: report only maximum degree <= D (0 = no bound)
    bool oriented = false;   ///< keep mirror images apart (plantri -o)
    int part = 0;            ///< i of --part i/m (0-based here)
    int parts = 1;           ///< m of --part i/m
    int threads = 1;         ///< worker threads (>= 1)
};

/// Throws InputError naming the bad field and its accepted range.
void check_options(const GeneratorOptions& o);

/// Counts per vertex count and maximum degree.
struct GeneratorCounts {
    /// by_n[n] = number of classes with n vertices (index 0..max_n).
    std::vector<uint64_t> by_n;
    /// by_n_degree[n][d] = classes with n vertices and maximum degree d.
    std::vector<std::vector<uint64_t>> by_n_degree;
    uint64_t total() const;
};

/// Called for each class reported. With threads > 1 the callback runs on
/// worker threads, concurrently: it must be thread-safe. For ordered output
/// use generate_serialised().
using GeneratorSink = std::function<void(const GeneratedMap&)>;

/// The largest n a type with every degree <= max_degree can have (0: no
/// bound): 4, 6 and 12 for 3, 4 and 5 (Euler: the sum of 6 - deg is 12),
/// else kGeneratorMaxN. generate() stops there. Cost O(1).
int euler_max_n(int max_degree);

/// Generate all classes with min_n <= n <= max_n (and max degree <= D) in
/// part `part` of `parts`. Returns the counts. `progress` (may be null) is
/// called about once a second with the number reported so far. Cost: about
/// linear in the number of classes up to max_n; memory O(max_n^2) per thread.
/// Exceptions thrown by `sink` are rethrown here. With a bound D, a map
/// whose degrees exceed D by more than the vertices still to come is not
/// extended (degree_excess in generator.cpp), nor is any beyond
/// euler_max_n(D).
GeneratorCounts generate(const GeneratorOptions& o, const GeneratorSink& sink = nullptr,
                         const std::function<void(uint64_t)>& progress = nullptr);

/// Generate and pass serialised records (made by `serialise`, called on the
/// worker threads; null for counting only) to `write` on the calling thread, in the single-threaded
/// order. `progress` (may be null) is called on the calling thread about
/// once a second with the number of classes reported so far (approximate).
GeneratorCounts generate_serialised(const GeneratorOptions& o,
                                    const std::function<void(const GeneratedMap&, std::string&)>& serialise,
                                    const std::function<void(const std::string&)>& write,
                                    const std::function<void(uint64_t)>& progress = nullptr);

/// The split level L (see the output order above): the subtrees at n = L
/// are numbered in DFS order and dealt out to parts (k % m) and, within a
/// part, to threads. Every part
/// replays the whole tree above L, so m parts cost m times the generation
/// of n <= L on top of the run. L is the smallest n with at least 2048
/// classes per part (balance), but with m > 1 parts no deeper than the
/// largest L with m * A000109(L) <= A000109(N) / 16 (yet with at least m
/// classes at L, one subtree per part, where N allows), which keeps the replay
/// near 1/16 of the run (the class count grows about 7-fold per vertex;
/// a deeper cap would leave parts with too few subtrees to balance: at
/// N = 17 and m = 1000, L = 12 gives 7.6 subtrees per part, L = 11 1.2).
/// Without that cap, 64 parts of N = 14 split at L = 14 and each part
/// replayed nearly the whole run. L depends on N and m only, never on the
/// number of threads, so that parts and output order are the same for any
/// thread count. Cost O(N).
int split_level(const GeneratorOptions& o);

/// OEIS A000109: triangulations with n vertices, min degree 3, up to
/// reflection, for n = 4..23 (0 outside). Used to choose split levels and
/// in messages; the tests compare generated counts against it.
uint64_t a000109(int n);

/// Every type with signature `sig` (n = sum of counts <= 16), generated,
/// each in its canonical labelling, sorted by key. Throws InputError for a
/// signature with no triangulation (Euler) or n > 16. Cost: the generation
/// of every type with n vertices and maximum degree <= sig's.
std::vector<Triangulation> types_with_signature(const Signature& sig, int threads = 1);

}  // namespace hexnode
