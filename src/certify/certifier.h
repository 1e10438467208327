// certifier.h - find a decomposition of every node type of a class and store
// it as certificates.
//
// Pass 1, types in increasing n: a leaf (curve, regular) needs nothing; else
// Proposition 1's construction is tried, then any shrinking split; a split is
// taken when both children (smaller, hence settled first) are decomposable.
// Types that pass 1 cannot settle are the exceptions. Pass 2, a least
// fixpoint over a bounded universe: every split of every exception whose
// children have at most N + slack vertices is explored (children that are
// not yet settled are settled the same way or explored in turn), and
// Knuth's generalisation of Dijkstra's algorithm assigns each exception the
// cheapest tree (fewest splits) over that split graph. What is still
// unsettled after pass 2 is reported open.
//
// Memory, order first: the class is generated once and kept packed (key and
// rotation, about 200 bytes per type at n = 15); a type is unpacked when its
// turn comes, and once pass 1 has settled and stored it, it keeps only what
// its parents need (key, cost, depth: about 200 bytes). At most 16,384
// types are held unpacked between saves. certify -N 15 peaks at about 1.1 GB.
//
// That is the `first` order. The exhaustive orders (tree_order.h: `best`,
// the default, and `splits`) explore every split of every type instead,
// children within n <= N + explore_slack (default 0: the class's size;
// types with no tree there are explored again with children up to
// N + slack, and so are the types met there), and keep for each type the
// best tree in the order: Knuth's algorithm once per quality threshold,
// highest first, types settled at a higher threshold keeping their trees.
// Each stored tree is compared with the true optimum at its quality (a
// second, unconstrained Knuth run): the report counts the exact ones and the
// gaps of the others. Curves stay leaves (max_leaf_valence aside).
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "certificate.h"
#include "option_range.h"
#include "tree_order.h"
#include "triangulation.h"

namespace hexnode {

/// The accepted ranges of CertifyOptions' numbers: certification throws
/// InputError naming the field outside them (option_range.h). The valence
/// bounds also take 0 (none); explore_slack lies in 0..slack.
inline constexpr OptionRange<int> kCertifyMaxN{"CertifyOptions::max_n", 4, 16};  // every cycle of every type is enumerated
inline constexpr OptionRange<int> kCertifySlack{"CertifyOptions::slack", 0, 6};
inline constexpr OptionRange<int> kCertifyMaxValence{"CertifyOptions::max_valence", 3, 63};
inline constexpr OptionRange<int> kCertifyMaxLeafValence{"CertifyOptions::max_leaf_valence", 3, 63};

struct CertifyOptions {
    int max_n = 10;        ///< the class: all types with n <= max_n ...
    int max_valence = 0;   ///< ... and maximum degree <= max_valence (0 = any)
    int slack = 2;         ///< pass 2 universe: children with <= max_n + slack vertices
    /// The exhaustive orders' first universe: children with <= max_n +
    /// explore_slack vertices (0 <= explore_slack <= slack); slack is the
    /// fallback for the types that have no tree there.
    int explore_slack = 0;
    TreeOrder order = TreeOrder::best;  ///< which tree each type keeps (tree_order.h)
    /// Curves of higher valence are not accepted as leaves (0 = any): with 5,
    /// every tree ends in valence-3 and valence-5 curves (and octahedra), as
    /// the paper prefers. Such curves are then decomposed like nodes.
    int max_leaf_valence = 0;
    int threads = 1;       ///< for the enumeration
    /// Order first: within a level, the settled types are also saved after
    /// every this many seconds of work (a level ends with a save anyway).
    double commit_seconds = 5;
    /// Called now and then with a one-line status (may be null).
    std::function<void(const std::string&)> progress;
};

struct CertifyRow {
    int n = 0;
    long total = 0, leaf = 0, prop1 = 0, shrinking = 0, fixpoint = 0, open = 0;
    long prop1_no_path = 0, prop1_not_shrinking = 0;  ///< degree >= 6, construction failed
    double seconds = 0;
};

struct CertifyReport {
    std::vector<CertifyRow> rows;  ///< the class, per n
    long extra_types = 0;          ///< children outside the class that were stored
    long splits_stored = 0;
    struct Exception {
        std::string key, signature;
        Rule rule = Rule::none;  ///< fixpoint, or none when it stays open
        long tree_size = 0;
    };
    std::vector<Exception> exceptions;  ///< class types pass 1 did not settle
    double seconds = 0;
    long open = 0;
    /// The exhaustive orders: the class's nodes with a stored tree.
    struct OrderStats {
        long exact = 0;      ///< stored tree = the optimum at its quality bound (within the universe)
        long not_exact = 0;  ///< a child's own best tree costs more than this parent needed
        std::map<long, long> splits;          ///< nodes per stored tree size
        std::map<long, long> gap;             ///< nodes per (stored - optimum) splits
        std::map<std::string, long> quality;  ///< nodes per quality bound ("0.951")
    };
    OrderStats order_stats;
};

/// Throws InputError naming the first bound of `o` outside its range
/// (max_n 4..16, slack 0..6, explore_slack 0..slack, valences 0 or 3..63);
/// certify() calls it first, and commands call it before they create any
/// file, so that a refused run leaves nothing behind. Cost O(1).
void check_certify_options(const CertifyOptions& o);

/// Receives the search's results: batches of the types settled or met on
/// the way, with their splits (order first: one per commit_seconds and one
/// per completed n; the exhaustive orders: one at the end), then one with
/// the completeness claims. A store writes each batch atomically.
using CertificateSink = std::function<void(const CertificateBatch&)>;

/// Certify the class. `settled` holds the types an earlier run settled
/// (leaves, and certified types with their splits stored; empty for a fresh
/// run; CertificateDb::settled_types): they are kept as they are and not
/// handed to `save` again; the order first only. Throws
/// InputError for bad bounds (the message names them); what `save` throws
/// is passed on. Cost: the enumeration, one Proposition 1 construction and
/// a cycle search per type, and in pass 2 every split of each exception.
CertifyReport certify(const CertifyOptions& o, const std::vector<SettledType>& settled, const CertificateSink& save);

/// The text of a class's bounds, as stored in meta and runs:
/// "n<=12 slack=2 order=best", "n<=9 valence<=6 slack=2 order=splits leaves<=5".
std::string class_bounds(const CertifyOptions& o);

}  // namespace hexnode
