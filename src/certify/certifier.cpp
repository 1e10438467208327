#include "certifier.h"

#include <algorithm>
#include <chrono>
#include <deque>
#include <exception>
#include <memory>
#include <string_view>
#include <mutex>
#include <queue>
#include <thread>
#include <atomic>
#include <unordered_map>
#include <unordered_set>

#include "canonical.h"
#include "cycles.h"
#include "proposition1.h"
#include "error.h"
#include "generator.h"
#include "planar_code.h"
#include "signature.h"
#include "split.h"
#include "tree_order.h"

namespace hexnode {

namespace {

constexpr long kInfinity = 1L << 60;

/// What a node holds while it may still be split or stored: its
/// triangulation in canonical labels and its chosen split. The first order
/// drops it once pass 1 has settled the node and the node is stored, so
/// that memory holds about 200 bytes per settled type (certify -N 15).
struct Body {
    Triangulation t;
    SplitRow split;
};

struct Node {
    std::string key;  // never moves: nodes_ is a deque, and index_ views it
    std::unique_ptr<Body> body;  // null until unpacked, once dropped, and for rows loaded on resume
    std::string packed;          // a class type's rotation until unpacked (Generated::rotation)
    int n = 0;
    int max_deg = 0;
    bool in_class = false;
    enum State { fresh, settled, pending, open } state = fresh;
    long cost = kInfinity;  // splits in the tree
    int depth = 0;
    Rule rule = Rule::none;
    Prop1Status prop1 = Prop1Status::not_applicable;
    bool explored = false;  // pass 2: all splits listed
    bool dirty = false;     // to be written
    // Exhaustive orders:
    int explored_u = 0;     // children bound of the exploration (0: not explored)
    double quality = 0;     // quality bound of the stored tree
    long optimum = -1;      // fewest splits at that quality within the universe

    const Triangulation& t() const { return body->t; }
};

/// A generated type, kept compactly until its turn: its key and its
/// rotation system in canonical labels, one byte per entry (n <= 16): for
/// each vertex its degree, then its neighbours counter-clockwise.
struct Generated {
    std::string key, rotation;
    bool leaf = false;  ///< a curve or the octahedron, accepted as a leaf
};

std::string pack_rotation(const Triangulation& t) {
    std::string out;
    out.reserve(t.n() + t.num_darts());
    for (int v = 0; v < t.n(); ++v) {
        out += static_cast<char>(t.degree(v));
        for (int w : t.neighbours(v)) out += static_cast<char>(w);
    }
    return out;
}

Triangulation unpack_rotation(const std::string& packed) {
    std::vector<int> first{0}, heads;
    for (size_t i = 0; i < packed.size();) {
        const int d = static_cast<unsigned char>(packed[i++]);
        for (int j = 0; j < d; ++j) heads.push_back(static_cast<unsigned char>(packed[i++]));
        first.push_back(static_cast<int>(heads.size()));
    }
    Triangulation t;
    t.assign_rotation(first, heads);
    return t;
}

/// A split in the exhaustive orders: 20 bytes, the cycle in a shared pool.
struct CompactEdge {
    int parent, c1, c2;
    uint32_t cycle;  // offset into cycle_pool_ (length k)
    int k;
};

/// What exploring one type finds: each distinct pair of children once (the
/// first cycle that gives it), by key.
struct Explored {
    struct Found {
        std::string key1, key2;
        std::vector<int> cycle;
    };
    std::vector<Found> found;
    Prop1Status prop1 = Prop1Status::not_applicable;
};

struct Edge {
    int parent, c1, c2;
    SplitRow row;
};

}  // namespace

void check_certify_options(const CertifyOptions& o) {
    kCertifyMaxN.check(o.max_n, " (certification enumerates every cycle)");
    kCertifySlack.check(o.slack);
    OptionRange<int>{"CertifyOptions::explore_slack", 0, o.slack}.check(o.explore_slack, " (0..slack)");
    if (o.max_leaf_valence != 0) kCertifyMaxLeafValence.check(o.max_leaf_valence, " (0: any)");
    if (o.max_valence != 0) kCertifyMaxValence.check(o.max_valence, " (0: any)");
}

namespace {

class Certifier {
public:
    Certifier(const CertifyOptions& o, const CertificateSink& save) : save_(save), o_(o) {}

    CertifyReport run(const std::vector<SettledType>& settled) {
        const auto t0 = std::chrono::steady_clock::now();
        check_certify_options(o_);
        if (o_.order == TreeOrder::first) load_settled(settled);  // the exhaustive orders start afresh
        CertifyReport rep;
        std::vector<int> exceptions;
        // The whole class is generated at once (so that each type is stored
        // as the generator gives it, whatever split meets it first), and
        // kept packed: a type is unpacked when its turn comes (order first)
        // or at once (the exhaustive orders, which explore every split).
        for (auto& level : generate_class()) {
            std::vector<int> ids;
            ids.reserve(level.size());
            for (Generated& x : level) ids.push_back(intern_generated(std::move(x), o_.order != TreeOrder::first));
            class_ids_.push_back(std::move(ids));
        }
        if (o_.order != TreeOrder::first) {
            run_exhaustive();
        } else
        // Pass 1, level by level; each level's exceptions are resolved by
        // pass 2 before the next level uses them.
        for (size_t level = 0; level < class_ids_.size(); ++level) {
            const auto tl = std::chrono::steady_clock::now();
            const std::vector<int>& ids = class_ids_[level];
            const int n = static_cast<int>(level) + 4;
            // Saved every commit_seconds within the level too: a kill costs
            // at most that much work. What pass 1 settled is final (its
            // children are smaller and settled); --resume loads it and goes on.
            // At most kFlushTypes types are held unpacked between saves
            // (with their splits), which bounds memory whatever the rate.
            constexpr size_t kFlushTypes = 16384;
            auto last = tl;
            size_t since = 0;
            for (size_t i = 0; i < ids.size(); ++i) {
                settle(ids[i]);
                if (++since == kFlushTypes ||
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - last).count() >= o_.commit_seconds) {
                    flush();
                    since = 0;
                    last = std::chrono::steady_clock::now();
                    if (o_.progress)
                        o_.progress("certify: n = " + std::to_string(n) + ": " + std::to_string(i + 1) + " of " +
                                    std::to_string(ids.size()) + " types");
                }
            }
            fixpoint();
            flush();
            level_seconds_.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - tl).count());
            if (o_.progress)
                o_.progress("certify: n = " + std::to_string(n) + " done (" + std::to_string(ids.size()) + " types)");
        }
        for (auto& ids : class_ids_) {
            CertifyRow r;
            r.n = ids.empty() ? 0 : nodes_[ids[0]].n;
            for (int id : ids) {
                const Node& x = nodes_[id];
                ++r.total;
                if (x.state != Node::settled) ++r.open;
                else if (x.rule == Rule::leaf) ++r.leaf;
                else if (x.rule == Rule::prop1) ++r.prop1;
                else if (x.rule == Rule::shrinking) ++r.shrinking;
                else ++r.fixpoint;
                if (x.prop1 == Prop1Status::no_path) ++r.prop1_no_path;
                if (x.prop1 == Prop1Status::found_not_shrinking) ++r.prop1_not_shrinking;
            }
            rep.rows.push_back(r);
        }
        for (size_t i = 0; i < rep.rows.size() && i < level_seconds_.size(); ++i) rep.rows[i].seconds = level_seconds_[i];
        if (o_.order != TreeOrder::first) rep.order_stats = order_stats();
        // Exceptions: class types no shrinking split settled (they needed the
        // fixpoint, or stay open).
        for (auto& ids : class_ids_)
            for (int id : ids)
                if (nodes_[id].state != Node::settled || nodes_[id].rule == Rule::fixpoint) exceptions.push_back(id);
        for (int id : exceptions) {
            const Node& x = nodes_[id];
            const std::string sig = x.body ? signature_of(x.t()).str() : loaded_signature_.at(x.key);
            rep.exceptions.push_back({x.key, sig, x.state == Node::settled ? x.rule : Rule::none, x.cost});
        }
        // Claims and counts.
        CertificateBatch claims;
        for (auto& ids : class_ids_)
            if (!ids.empty()) claims.claims.push_back({nodes_[ids[0]].n, static_cast<long>(ids.size()), o_.max_valence});
        save_(claims);
        for (auto& x : nodes_) {
            if (!x.in_class) ++rep.extra_types;
            if (x.state != Node::settled) ++rep.open;
            if (x.state == Node::settled && x.rule != Rule::leaf) ++rep.splits_stored;
        }
        rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        return rep;
    }

private:
    const CertificateSink& save_;
    const CertifyOptions& o_;
    std::deque<Node> nodes_;                           // by id
    std::unordered_map<std::string_view, int> index_;  // key (viewing the node's own) -> id
    std::unordered_map<std::string, std::string> loaded_signature_;  // resumed fixpoint types: key -> signature
    std::vector<std::vector<int>> class_ids_;
    std::vector<double> level_seconds_;
    std::vector<Edge> edges_;
    std::vector<int> explore_queue_;

    int universe_max() const { return o_.max_n + o_.slack; }

    bool leaf_allowed(const Triangulation& t) const {
        if (o_.max_leaf_valence == 0) return true;
        auto c = classify(t);
        return c.kind == TypeClass::regular || c.valences.at(0) <= o_.max_leaf_valence;
    }

    void load_settled(const std::vector<SettledType>& settled) {
        for (auto& row : settled) {
            Node& x = nodes_.emplace_back();
            x.key = row.key;
            x.n = row.n;
            x.max_deg = row.max_valence;
            x.state = Node::settled;
            x.cost = row.tree_size;
            x.depth = row.depth;
            x.rule = row.rule;
            x.prop1 = row.prop1;
            index_[x.key] = static_cast<int>(nodes_.size()) - 1;
            if (row.rule == Rule::fixpoint) loaded_signature_[row.key] = row.signature;
        }
    }

    /// The class's types, by n from 4 (one entry per n up to max_n):
    /// generated on all threads, each with its canonical form, and sorted
    /// by key within each n (an order independent of the threads). Cost: one
    /// enumeration and one canonical form per type; memory about 200 bytes
    /// per type at n = 15.
    std::vector<std::vector<Generated>> generate_class() const {
        std::vector<std::vector<Generated>> by_n(o_.max_n - 3);
        GeneratorOptions g;
        g.max_n = o_.max_n;
        g.max_degree = o_.max_valence;
        g.threads = std::max(1, o_.threads);
        std::mutex mu;
        generate(g, [&](const GeneratedMap& m) {
            const Triangulation t = m.to_triangulation();
            const CanonicalForm cf = canonical_form(t);
            Generated x{cf.key, pack_rotation(t.relabelled(cf.canon)), is_leaf(t) && leaf_allowed(t)};
            std::lock_guard<std::mutex> lock(mu);
            by_n[t.n() - 4].push_back(std::move(x));
        });
        for (auto& level : by_n)
            std::sort(level.begin(), level.end(), [](const Generated& a, const Generated& b) { return a.key < b.key; });
        return by_n;
    }

    /// The node of a generated class type, kept packed unless `unpack`; a
    /// leaf is settled at once. Cost O(n).
    int intern_generated(Generated&& g, bool unpack) {
        auto it = index_.find(g.key);
        if (it != index_.end()) {  // resumed
            nodes_[it->second].in_class = true;
            return it->second;
        }
        const int id = static_cast<int>(nodes_.size());
        Node& x = nodes_.emplace_back();
        x.key = std::move(g.key);
        x.packed = std::move(g.rotation);
        x.in_class = true;
        for (size_t i = 0; i < x.packed.size(); i += 1 + static_cast<unsigned char>(x.packed[i])) {
            ++x.n;
            x.max_deg = std::max(x.max_deg, static_cast<int>(static_cast<unsigned char>(x.packed[i])));
        }
        if (unpack) body(x);
        if (g.leaf) settle_leaf(x);
        index_[x.key] = id;
        return id;
    }

    /// x's body, unpacked from x.packed first if x has none (a class type
    /// whose turn has come). Precondition: x has a body or a packed rotation.
    Body& body(Node& x) {
        if (!x.body) {
            x.body = std::make_unique<Body>(Body{unpack_rotation(x.packed), {}});
            std::string().swap(x.packed);
        }
        return *x.body;
    }

    static void settle_leaf(Node& x) {
        x.state = Node::settled;
        x.cost = 0;
        x.depth = 0;
        x.rule = Rule::leaf;
        x.dirty = true;
    }

    /// The node of t's class (created if new). `canon_out` receives the
    /// relabelling of t onto the stored labels.
    int intern(const Triangulation& t, bool in_class, std::vector<int>* canon_out = nullptr) {
        auto cf = canonical_form(t);
        if (canon_out) *canon_out = cf.canon;
        auto it = index_.find(cf.key);
        if (it != index_.end()) {
            if (in_class) nodes_[it->second].in_class = true;
            return it->second;
        }
        return intern_keyed(std::move(cf.key), t.relabelled(cf.canon), in_class);
    }

    /// intern() for a triangulation in canonical labels whose key is known.
    /// A leaf is settled at once. A node that exists already keeps what it
    /// has (its body may have been dropped: it is settled then).
    int intern_keyed(std::string key, Triangulation&& t, bool in_class) {
        auto it = index_.find(key);
        if (it != index_.end()) {
            if (in_class) nodes_[it->second].in_class = true;
            return it->second;
        }
        const int id = static_cast<int>(nodes_.size());
        Node& x = nodes_.emplace_back();
        x.key = std::move(key);
        x.n = t.n();
        x.max_deg = t.max_degree();
        x.in_class = in_class;
        x.body = std::make_unique<Body>(Body{std::move(t), {}});
        if (is_leaf(x.t()) && leaf_allowed(x.t())) settle_leaf(x);
        index_[x.key] = id;
        return id;
    }

    /// Split node p along cycle (in p's labels): the edge with both children
    /// interned and the vertex maps.
    Edge make_edge(int p, const std::vector<int>& cycle) {
        auto r = split(nodes_[p].t(), cycle);
        Edge e;
        e.parent = p;
        e.row.parent = nodes_[p].key;
        e.row.cycle = cycle;
        e.row.k = r.k;
        e.c1 = intern(r.t1, false, &e.row.map1);
        e.c2 = intern(r.t2, false, &e.row.map2);
        e.row.child1 = nodes_[e.c1].key;
        e.row.child2 = nodes_[e.c2].key;
        return e;
    }

    void take(int p, Edge& e, Rule rule) {
        Node& x = nodes_[p];
        const Node &a = nodes_[e.c1], &b = nodes_[e.c2];
        x.state = Node::settled;
        x.cost = 1 + a.cost + b.cost;
        x.depth = 1 + std::max(a.depth, b.depth);
        x.rule = rule;
        x.body->split = e.row;
        x.body->split.tree_size = x.cost;
        x.body->split.depth = x.depth;
        x.dirty = true;
    }

    /// Pass 1 for one node: Proposition 1, then any shrinking split, with
    /// settled children. Leaves the node pending otherwise.
    void settle(int id) {
        if (nodes_[id].state != Node::fresh) return;
        nodes_[id].state = Node::pending;  // guards against re-entry
        nodes_[id].dirty = true;
        const Triangulation& t = body(nodes_[id]).t;  // nodes_ grows below, but a deque keeps it in place
        auto p1 = proposition1(t);
        nodes_[id].prop1 = p1.status;
        auto try_cycle = [&](const std::vector<int>& c, Rule rule) {
            Edge e = make_edge(id, c);
            if (nodes_[e.c1].n >= nodes_[id].n || nodes_[e.c2].n >= nodes_[id].n) return false;
            settle(e.c1);
            settle(e.c2);
            if (nodes_[e.c1].state == Node::settled && nodes_[e.c2].state == Node::settled) {
                take(id, e, rule);
                return true;
            }
            return false;
        };
        if (p1.status == Prop1Status::found && try_cycle(p1.cycle, Rule::prop1)) return;
        bool done = false;
        for_each_simple_cycle(t, 3, t.n(), [&](const std::vector<int>& c) {
            auto [l, r] = cycle_sides(t, c);
            if (l < 2 || r < 2) return true;
            done = try_cycle(c, Rule::shrinking);
            return !done;
        });
        if (!done) mark_pending(id);
    }

    void mark_pending(int id) {
        Node& x = nodes_[id];
        if (x.state == Node::settled && x.rule == Rule::leaf) return;
        x.state = Node::pending;
        x.dirty = true;
        if (!x.explored) explore_queue_.push_back(id);
    }

    /// Pass 2, in rounds: explore every pending node's splits (children met
    /// for the first time are left fresh), run Knuth's algorithm over the
    /// split graph, then settle the fresh children by the pass 1 rules (now
    /// that more is settled); those that fail are explored in the next round.
    void fixpoint() {
        std::vector<int> fresh;
        for (;;) {
            for (size_t q = 0; q < explore_queue_.size(); ++q) {
                const int id = explore_queue_[q];
                if (nodes_[id].explored) continue;
                nodes_[id].explored = true;
                const Triangulation& t = nodes_[id].t();
                for_each_simple_cycle(t, 3, t.n(), [&](const std::vector<int>& c) {
                    if (is_vertex_link(t, c)) return true;
                    // Child sizes before splitting: interior + k + 1.
                    auto [l, r] = cycle_sides(t, c);
                    const int k = static_cast<int>(c.size());
                    if (l + k + 1 > universe_max() || r + k + 1 > universe_max()) return true;
                    Edge e = make_edge(id, c);
                    if (e.c1 == id || e.c2 == id) return true;
                    for (int ch : {e.c1, e.c2})
                        if (nodes_[ch].state == Node::fresh) fresh.push_back(ch);
                    edges_.push_back(std::move(e));
                    return true;
                });
                if (o_.progress && q % 50 == 49)
                    o_.progress("certify: fixpoint explored " + std::to_string(q + 1) + " types, " +
                                std::to_string(edges_.size()) + " splits");
            }
            explore_queue_.clear();
            knuth();
            std::sort(fresh.begin(), fresh.end(), [&](int a, int b) { return nodes_[a].n < nodes_[b].n; });
            bool more = false;
            for (int id : fresh) {
                if (nodes_[id].state != Node::fresh) continue;
                settle(id);
                more = true;
            }
            fresh.clear();
            if (!more && explore_queue_.empty()) break;
        }
        for (auto& x : nodes_)
            if (x.state == Node::pending) {
                x.state = Node::open;
                x.dirty = true;
            }
    }

    /// Knuth's generalisation of Dijkstra's algorithm: the cheapest tree
    /// (1 + cost(T1) + cost(T2)) for every node that is not settled, over
    /// the explored edges; settled nodes keep their costs.
    void knuth() {
        std::vector<std::vector<int>> waiting(nodes_.size());
        std::vector<int> missing(edges_.size(), 0);
        using Item = std::tuple<long, int, int>;  // cost, depth, edge
        std::priority_queue<Item, std::vector<Item>, std::greater<Item>> pq;
        auto final_ = [&](int v) { return nodes_[v].state == Node::settled; };
        auto unknown = [&](int v) { return nodes_[v].state == Node::pending || nodes_[v].state == Node::open; };
        auto candidate = [&](int ei) {
            const Edge& e = edges_[ei];
            long c = 1 + nodes_[e.c1].cost + nodes_[e.c2].cost;
            int d = 1 + std::max(nodes_[e.c1].depth, nodes_[e.c2].depth);
            pq.emplace(c, d, ei);
        };
        for (size_t ei = 0; ei < edges_.size(); ++ei) {
            const Edge& e = edges_[ei];
            if (!unknown(e.parent)) continue;
            bool usable = true;
            for (int ch : {e.c1, e.c2}) usable = usable && (final_(ch) || unknown(ch));
            if (!usable) continue;  // a fresh child: next round
            for (int ch : {e.c1, e.c2})
                if (unknown(ch)) {
                    ++missing[ei];
                    waiting[ch].push_back(static_cast<int>(ei));
                }
            if (e.c1 == e.c2 && missing[ei] == 2) missing[ei] = 1, waiting[e.c1].pop_back();
            if (missing[ei] == 0) candidate(static_cast<int>(ei));
        }
        while (!pq.empty()) {
            auto [c, d, ei] = pq.top();
            pq.pop();
            Edge& e = edges_[ei];
            if (final_(e.parent)) continue;
            take(e.parent, e, Rule::fixpoint);
            for (int w : waiting[e.parent])
                if (--missing[w] == 0) candidate(w);
        }
    }

    CertifyReport::OrderStats order_stats() const {
        CertifyReport::OrderStats st;
        for (auto& ids : class_ids_)
            for (int id : ids) {
                const Node& x = nodes_[id];
                if (x.state != Node::settled || x.rule == Rule::leaf) continue;
                const long gap = x.cost - x.optimum;
                (gap == 0 ? st.exact : st.not_exact) += 1;
                ++st.splits[x.cost];
                ++st.gap[gap];
                char q[16];
                std::snprintf(q, sizeof q, "%.3f", x.quality);
                ++st.quality[q];
            }
        return st;
    }

    // ---- Exhaustive orders (best, splits) -------------------------------
    //
    // Every type met explores all its splits with children of at most
    // max_n vertices (the class's size); types that still have no tree are
    // explored again with children of at most max_n + slack, and so are the
    // types first met there. Then one Knuth run per quality threshold, from
    // the highest down (tree_order.h says why the order needs thresholds):
    // at threshold q, curves below q are not leaves, types settled at a
    // higher threshold keep their trees, and every other type that has a
    // tree with all leaves >= q gets the cheapest one by (splits, largest
    // valence, depth). A second, unconstrained Knuth run per threshold gives
    // the true optimum at that quality, so each stored tree is known to be
    // exact, or how far from it (a child's own best tree may cost more
    // splits than the parent's optimum needs from it).

    std::vector<CompactEdge> xedges_;
    std::vector<uint8_t> cycle_pool_;

    Explored explore_one(const Triangulation& t, int u, bool want_prop1) const {
        Explored out;
        if (is_leaf(t) && leaf_allowed(t)) return out;  // curves are leaves, never split
        if (want_prop1) out.prop1 = proposition1(t).status;
        std::unordered_set<std::string> seen;
        for_each_simple_cycle(t, 3, t.n(), [&](const std::vector<int>& c) {
            if (is_vertex_link(t, c)) return true;
            auto [l, r] = cycle_sides(t, c);
            const int k = static_cast<int>(c.size());
            if (l + k + 1 > u || r + k + 1 > u) return true;
            auto s = split(t, c);
            auto f1 = canonical_form(s.t1), f2 = canonical_form(s.t2);
            const std::string pair = f1.key < f2.key ? f1.key + ' ' + f2.key : f2.key + ' ' + f1.key;
            if (!seen.insert(pair).second) return true;
            out.found.push_back({f1.key, f2.key, c});
            return true;
        });
        return out;
    }

    /// Explores `ids` (each with children <= u) on all threads, in chunks
    /// whose edges are added in id order, so that the result does not depend
    /// on the thread count and only one chunk's findings are held at once.
    /// Returns the ids of types created on the way.
    std::vector<int> explore(const std::vector<int>& ids, int u) {
        std::vector<int> created;
        const size_t chunk = 64 * static_cast<size_t>(std::max(1, o_.threads));
        for (size_t lo = 0; lo < ids.size(); lo += chunk) {
            const size_t hi = std::min(ids.size(), lo + chunk);
            std::vector<Explored> res(hi - lo);
            std::vector<char> want(hi - lo);
            for (size_t i = lo; i < hi; ++i) want[i - lo] = nodes_[ids[i]].explored_u == 0 && !is_leaf(nodes_[ids[i]].t());
            std::atomic<size_t> next{lo};
            // A worker's exception (bad_alloc) stops the others and is
            // rethrown after the join, as generator and prover do.
            std::mutex failed;
            std::exception_ptr failure;
            auto work = [&] {
                try {
                    for (size_t i; (i = next++) < hi;) res[i - lo] = explore_one(nodes_[ids[i]].t(), u, want[i - lo]);
                } catch (...) {
                    std::lock_guard<std::mutex> lock(failed);
                    if (!failure) failure = std::current_exception();
                    next = hi;
                }
            };
            std::vector<std::thread> pool;
            for (int i = 1; i < std::max(1, o_.threads); ++i) pool.emplace_back(work);
            work();
            for (auto& th : pool) th.join();
            if (failure) std::rethrow_exception(failure);
            for (size_t i = lo; i < hi; ++i) {
                const int p = ids[i];
                if (want[i - lo]) nodes_[p].prop1 = res[i - lo].prop1;
                nodes_[p].explored_u = u;
                for (auto& f : res[i - lo].found) {
                    const int a = intern_child(p, f.key1, f.cycle, 1, created);
                    const int b = intern_child(p, f.key2, f.cycle, 2, created);
                    if (a == p || b == p) continue;
                    if (cycle_pool_.size() > 0xFFFFFFF0u) throw std::length_error("certify: more than 4 GB of cycles");
                    xedges_.push_back({p, a, b, static_cast<uint32_t>(cycle_pool_.size()), static_cast<int>(f.cycle.size())});
                    for (int v : f.cycle) cycle_pool_.push_back(static_cast<uint8_t>(v));
                }
            }
            if (o_.progress)
                o_.progress("certify: explored " + std::to_string(hi) + " of " + std::to_string(ids.size()) +
                            " types (every split with children <= " + std::to_string(u) + " vertices; " +
                            std::to_string(xedges_.size()) + " distinct splits, " + std::to_string(nodes_.size()) + " types)");
        }
        return created;
    }

    /// The node of child `side` (1 or 2) of p's split along cycle, whose key
    /// the exploration found; a new node gets its triangulation by splitting
    /// again (new types are few: each is met once).
    int intern_child(int p, const std::string& key, const std::vector<int>& cycle, int side, std::vector<int>& created) {
        auto it = index_.find(key);
        if (it != index_.end() && nodes_[it->second].body) return it->second;
        auto r = split(nodes_[p].t(), cycle);
        const Triangulation& c = side == 1 ? r.t1 : r.t2;
        const size_t before = nodes_.size();
        const int id = intern_canonical(key, c.relabelled(canonical_form(c).canon));
        if (nodes_.size() > before) created.push_back(id);
        return id;
    }

    /// intern() for a child already in canonical labels.
    int intern_canonical(const std::string& key, Triangulation&& t) {
        auto it = index_.find(key);
        if (it != index_.end()) {
            Node& x = nodes_[it->second];
            if (!x.body) x.body = std::make_unique<Body>(Body{std::move(t), {}});
            return it->second;
        }
        const int id = static_cast<int>(nodes_.size());
        Node& x = nodes_.emplace_back();
        x.key = key;
        x.n = t.n();
        x.max_deg = t.max_degree();
        x.body = std::make_unique<Body>(Body{std::move(t), {}});
        index_[x.key] = id;
        return id;
    }

    /// A leaf at quality threshold q.
    bool leaf_at(const Node& x, double q) const {
        return is_leaf(x.t()) && leaf_allowed(x.t()) && leaf_quality(x.t()) >= q - 1e-9;
    }

    struct Val {
        long s = kInfinity;
        int m = 0, d = 0, edge = -1;
        bool final = false;
    };

    /// Knuth's algorithm at threshold q over xedges_: val holds the fixed
    /// nodes (final) on entry and every node's cheapest tree on return.
    void knuth_stage(double q, std::vector<Val>& val) const {
        const size_t nn = nodes_.size(), ne = xedges_.size();
        const bool by_valence = o_.order == TreeOrder::best;
        for (size_t v = 0; v < nn; ++v)
            if (!val[v].final && leaf_at(nodes_[v], q)) val[v] = {0, by_valence ? nodes_[v].max_deg : 0, 0, -1, true};
        // Edges waiting on each child (CSR), and how many children each misses.
        std::vector<uint32_t> start(nn + 1, 0), missing(ne, 0);
        auto for_children = [&](const CompactEdge& e, auto&& f) {
            f(e.c1);
            if (e.c2 != e.c1) f(e.c2);
        };
        for (size_t i = 0; i < ne; ++i)
            if (!val[xedges_[i].parent].final)
                for_children(xedges_[i], [&](int c) { if (!val[c].final) ++start[c + 1]; });
        for (size_t v = 0; v < nn; ++v) start[v + 1] += start[v];
        std::vector<uint32_t> waiting(start[nn]), fill(start.begin(), start.end() - 1);
        using Item = std::tuple<long, int, int, int>;  // splits, largest valence, depth, edge
        std::priority_queue<Item, std::vector<Item>, std::greater<Item>> pq;
        auto push = [&](size_t i) {
            const CompactEdge& e = xedges_[i];
            const Val &a = val[e.c1], &b = val[e.c2];
            pq.emplace(1 + a.s + b.s, by_valence ? std::max({nodes_[e.parent].max_deg, a.m, b.m}) : 0, 1 + std::max(a.d, b.d),
                       static_cast<int>(i));
        };
        for (size_t i = 0; i < ne; ++i) {
            if (val[xedges_[i].parent].final) continue;
            for_children(xedges_[i], [&](int c) {
                if (!val[c].final) ++missing[i], waiting[fill[c]++] = static_cast<uint32_t>(i);
            });
            if (missing[i] == 0) push(i);
        }
        while (!pq.empty()) {
            auto [s, m, d, i] = pq.top();
            pq.pop();
            const int p = xedges_[i].parent;
            if (val[p].final) continue;
            val[p] = {s, m, d, i, true};
            for (uint32_t w = start[p]; w < start[p + 1]; ++w)
                if (--missing[waiting[w]] == 0) push(waiting[w]);
        }
    }

    /// The distinct leaf quality bounds of the graph, highest first (one
    /// threshold, 0, for the splits order).
    std::vector<double> thresholds() const {
        if (o_.order != TreeOrder::best) return {0.0};
        std::vector<double> q;
        for (auto& x : nodes_)
            if (x.body && is_leaf(x.t()) && leaf_allowed(x.t())) q.push_back(leaf_quality(x.t()));
        std::sort(q.begin(), q.end(), std::greater<double>());
        std::vector<double> out;
        for (double v : q)
            if (out.empty() || out.back() - v > 1e-9) out.push_back(v);
        return out;
    }

    /// The staged Knuth runs: each node's value (final = has a tree), and
    /// its optimum at the threshold where it got its tree.
    std::vector<Val> staged() {
        std::vector<Val> val(nodes_.size());
        const auto qs = thresholds();
        for (double q : qs) {
            std::vector<Val> v = val;  // the fixed nodes
            knuth_stage(q, v);
            std::vector<Val> opt;
            if (qs.size() > 1) {
                opt.resize(nodes_.size());
                knuth_stage(q, opt);  // unconstrained: the optimum at q
            }
            for (size_t i = 0; i < val.size(); ++i)
                if (!val[i].final && v[i].final) {
                    val[i] = v[i];
                    nodes_[i].optimum = opt.empty() ? v[i].s : opt[i].s;
                }
        }
        return val;
    }

    /// The quality bound of v's stored tree, from its leaves (memoised in
    /// Node::quality; 0 = not yet computed).
    double tree_quality(const std::vector<Val>& val, int v) {
        Node& x = nodes_[v];
        if (x.quality > 0) return x.quality;
        if (val[v].edge < 0) return x.quality = leaf_quality(x.t());
        const CompactEdge& e = xedges_[val[v].edge];
        return x.quality = std::min(tree_quality(val, e.c1), tree_quality(val, e.c2));
    }

    void run_exhaustive() {
        std::vector<int> todo;
        for (auto& ids : class_ids_) todo.insert(todo.end(), ids.begin(), ids.end());
        // Tier 1: children within the class's size; everything met is explored.
        while (!todo.empty()) todo = explore(todo, o_.max_n + o_.explore_slack);
        std::vector<Val> val = staged();
        // Tier 2: types without a tree, with children up to max_n + slack.
        for (;;) {
            std::vector<int> again;
            for (size_t v = 0; v < nodes_.size(); ++v)
                if (!val[v].final && nodes_[v].explored_u < universe_max()) again.push_back(static_cast<int>(v));
            if (again.empty()) break;
            while (!again.empty()) {
                std::vector<int> created = explore(again, universe_max());
                again = created;
            }
            val = staged();
        }
        for (size_t v = 0; v < nodes_.size(); ++v)
            if (val[v].final) tree_quality(val, static_cast<int>(v));
        for (size_t v = 0; v < nodes_.size(); ++v) {
            Node& x = nodes_[v];
            x.dirty = true;
            if (!val[v].final) {
                x.state = Node::open;
                continue;
            }
            x.state = Node::settled;
            x.cost = val[v].s;
            x.depth = val[v].d;
            if (val[v].edge < 0) {
                x.rule = Rule::leaf;
                continue;
            }
            const CompactEdge& e = xedges_[val[v].edge];
            std::vector<int> cycle(cycle_pool_.begin() + e.cycle, cycle_pool_.begin() + e.cycle + e.k);
            auto r = split(x.t(), cycle);
            SplitRow row;
            row.parent = x.key;
            row.cycle = cycle;
            row.k = r.k;
            row.map1 = canonical_form(r.t1).canon;
            row.map2 = canonical_form(r.t2).canon;
            row.child1 = nodes_[e.c1].key;
            row.child2 = nodes_[e.c2].key;
            row.tree_size = x.cost;
            row.depth = x.depth;
            x.body->split = std::move(row);
            x.rule = nodes_[e.c1].n < x.n && nodes_[e.c2].n < x.n ? Rule::shrinking : Rule::fixpoint;
        }
        flush();
    }
    /// Hands every new or changed node to the store, as one batch. In the
    /// first order, a node that pass 1 has settled (leaf, prop1, shrinking)
    /// is final once stored and drops its body; exceptions keep theirs for
    /// the report.
    void flush() {
        CertificateBatch batch;
        std::vector<Node*> written;
        for (auto& x : nodes_) {
            if (!x.dirty || (!x.body && x.packed.empty())) continue;
            body(x);
            Certificate c;
            TypeRow& r = c.type;
            r.key = x.key;
            r.n = x.n;
            r.signature = signature_of(x.t()).str();
            r.max_valence = x.max_deg;
            auto ms = map_symmetry(x.t());
            r.aut = ms.automorphisms;
            r.chiral = ms.chiral;
            r.cls = classify(x.t()).kind;
            append_planar_code(x.t(), r.planar_code);
            const bool settled = x.state == Node::settled;
            r.status = settled ? (x.rule == Rule::leaf ? TypeStatus::leaf : TypeStatus::certified) : TypeStatus::open;
            r.rule = settled ? x.rule : Rule::none;
            r.prop1 = x.prop1;
            r.tree_size = settled ? x.cost : -1;
            r.depth = settled ? x.depth : -1;
            if (settled && x.rule != Rule::leaf) c.split = x.body->split;
            if (settled && o_.order != TreeOrder::first) c.annotation = TreeAnnotation{x.quality, x.optimum};
            batch.certificates.push_back(std::move(c));
            x.dirty = false;
            written.push_back(&x);
        }
        save_(batch);
        if (o_.order == TreeOrder::first)
            for (Node* x : written)
                if (x->state == Node::settled && x->rule != Rule::fixpoint) x->body.reset();
    }
};

}  // namespace

CertifyReport certify(const CertifyOptions& o, const std::vector<SettledType>& settled, const CertificateSink& save) {
    Certifier c(o, save);
    return c.run(settled);
}

std::string class_bounds(const CertifyOptions& o) {
    return "n<=" + std::to_string(o.max_n) + (o.max_valence ? " valence<=" + std::to_string(o.max_valence) : "") +
           " slack=" + std::to_string(o.slack) + " order=" + name(o.order) +
           (o.order != TreeOrder::first && o.explore_slack ? " explore_slack=" + std::to_string(o.explore_slack) : "") +
           (o.max_leaf_valence ? " leaves<=" + std::to_string(o.max_leaf_valence) : "");
}

}  // namespace hexnode
