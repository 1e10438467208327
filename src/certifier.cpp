#include "certifier.h"

#include <algorithm>
#include <chrono>
#include <mutex>
#include <queue>
#include <unordered_map>

#include "canonical.h"
#include "cycles.h"
#include "proposition1.h"
#include "error.h"
#include "generator.h"
#include "planar_code.h"
#include "signature.h"
#include "split.h"

namespace hexnode {

namespace {

constexpr long kInfinity = 1L << 60;

struct Node {
    std::string key;
    Triangulation t;  // canonical labels (empty for rows loaded on resume)
    int n = 0;
    int max_deg = 0;
    bool in_class = false;
    enum State { fresh, settled, pending, open } state = fresh;
    long cost = kInfinity;  // splits in the tree
    int depth = 0;
    Rule rule = Rule::none;
    Prop1Status prop1 = Prop1Status::not_applicable;
    SplitRow split;
    bool explored = false;  // pass 2: all splits listed
    bool dirty = false;     // to be written
};

struct Edge {
    int parent, c1, c2;
    SplitRow row;
};

class Certifier {
public:
    Certifier(const CertifyOptions& o, const CertificateSink& save) : save_(save), o_(o) {}

    CertifyReport run(const std::vector<Certificate>& settled) {
        const auto t0 = std::chrono::steady_clock::now();
        if (o_.max_n < 4 || o_.max_n > 16)
            throw InputError("--max-vertices " + std::to_string(o_.max_n) + " outside 4..16 (certification enumerates every cycle)");
        if (o_.slack < 0 || o_.slack > 6) throw InputError("--slack " + std::to_string(o_.slack) + " outside 0..6");
        if (o_.max_leaf_valence != 0 && (o_.max_leaf_valence < 3 || o_.max_leaf_valence > 63))
            throw InputError("--max-leaf-valence " + std::to_string(o_.max_leaf_valence) + " outside 3..63");
        if (o_.max_valence != 0 && (o_.max_valence < 3 || o_.max_valence > 63))
            throw InputError("--max-valence " + std::to_string(o_.max_valence) + " outside 3..63");
        load_settled(settled);

        // The class, grouped by n.
        GeneratorOptions g;
        g.max_n = o_.max_n;
        g.max_degree = o_.max_valence;
        g.threads = std::max(1, o_.threads);
        std::vector<std::vector<Triangulation>> by_n(o_.max_n + 1);
        std::mutex mu;
        generate(g, [&](const GeneratedMap& m) {
            auto t = m.to_triangulation();
            std::lock_guard<std::mutex> lock(mu);
            by_n[t.n()].push_back(std::move(t));
        });
        CertifyReport rep;
        std::vector<int> exceptions;
        for (int n = 4; n <= o_.max_n; ++n) {
            // Sort by key for an order independent of threads.
            std::vector<int> ids;
            for (auto& t : by_n[n]) ids.push_back(intern(t, true));
            std::sort(ids.begin(), ids.end(), [&](int a, int b) { return nodes_[a].key < nodes_[b].key; });
            class_ids_.push_back(ids);
        }
        // Pass 1, level by level; each level's exceptions are resolved by
        // pass 2 before the next level uses them.
        for (size_t level = 0; level < class_ids_.size(); ++level) {
            const auto tl = std::chrono::steady_clock::now();
            for (int id : class_ids_[level]) o_.minimal ? settle_minimal(id) : settle(id);
            fixpoint();
            flush();
            level_seconds_.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - tl).count());
            if (o_.progress)
                o_.progress("certify: n = " + std::to_string(level + 4) + " done (" +
                            std::to_string(class_ids_[level].size()) + " types)");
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
        // Exceptions: class types no shrinking split settled (they needed the
        // fixpoint, or stay open).
        for (auto& ids : class_ids_)
            for (int id : ids)
                if (nodes_[id].state != Node::settled || nodes_[id].rule == Rule::fixpoint) exceptions.push_back(id);
        for (int id : exceptions) {
            const Node& x = nodes_[id];
            rep.exceptions.push_back({x.key, signature_of(x.t).str(), x.state == Node::settled ? x.rule : Rule::none, x.cost});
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
    std::vector<Node> nodes_;
    std::unordered_map<std::string, int> index_;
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

    void load_settled(const std::vector<Certificate>& settled) {
        for (auto& c : settled) {
            const TypeRow& row = c.type;
            if (row.status == TypeStatus::open || (row.status == TypeStatus::certified && !c.split)) continue;
            Node x;
            x.key = row.key;
            x.n = row.n;
            x.max_deg = row.max_valence;
            x.state = Node::settled;
            x.cost = row.tree_size;
            x.depth = row.depth;
            x.rule = row.rule;
            x.prop1 = row.prop1;
            index_[x.key] = static_cast<int>(nodes_.size());
            nodes_.push_back(std::move(x));
        }
    }

    /// The node of t's class (created if new). `canon_out` receives the
    /// relabelling of t onto the stored labels.
    int intern(const Triangulation& t, bool in_class, std::vector<int>* canon_out = nullptr) {
        auto cf = canonical_form(t);
        if (canon_out) *canon_out = cf.canon;
        auto it = index_.find(cf.key);
        if (it != index_.end()) {
            Node& x = nodes_[it->second];
            if (in_class) x.in_class = true;
            if (x.t.n() == 0) x.t = t.relabelled(cf.canon);  // loaded on resume
            return it->second;
        }
        Node x;
        x.key = cf.key;
        x.t = t.relabelled(cf.canon);
        x.n = t.n();
        x.max_deg = t.max_degree();
        x.in_class = in_class;
        if (is_leaf(x.t) && leaf_allowed(x.t)) {
            x.state = Node::settled;
            x.cost = 0;
            x.depth = 0;
            x.rule = Rule::leaf;
            x.dirty = true;
        }
        const int id = static_cast<int>(nodes_.size());
        index_[x.key] = id;
        nodes_.push_back(std::move(x));
        return id;
    }

    /// Split node p along cycle (in p's labels): the edge with both children
    /// interned and the vertex maps.
    Edge make_edge(int p, const std::vector<int>& cycle) {
        auto r = split(nodes_[p].t, cycle);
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
        x.split = e.row;
        x.split.tree_size = x.cost;
        x.split.depth = x.depth;
        x.dirty = true;
    }

    /// Pass 1 for one node: Proposition 1, then any shrinking split, with
    /// settled children. Leaves the node pending otherwise.
    void settle(int id) {
        if (nodes_[id].state != Node::fresh) return;
        nodes_[id].state = Node::pending;  // guards against re-entry
        nodes_[id].dirty = true;
        const Triangulation t = nodes_[id].t;  // a copy: nodes_ grows below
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
                const Triangulation t = nodes_[id].t;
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
                o_.minimal ? settle_minimal(id) : settle(id);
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

    /// --minimal: a node met in pass 2 is explored like an exception.
    void settle_minimal(int id) {
        Node& x = nodes_[id];
        if (x.state != Node::fresh) return;
        x.prop1 = proposition1(x.t).status;
        mark_pending(id);
    }

    /// Hands every new or changed node to the store, as one batch.
    void flush() {
        CertificateBatch batch;
        for (auto& x : nodes_) {
            if (!x.dirty || x.t.n() == 0) continue;
            Certificate c;
            TypeRow& r = c.type;
            r.key = x.key;
            r.n = x.n;
            r.signature = signature_of(x.t).str();
            r.max_valence = x.max_deg;
            auto ms = map_symmetry(x.t);
            r.aut = ms.automorphisms;
            r.chiral = ms.chiral;
            r.cls = classify(x.t).kind;
            append_planar_code(x.t, r.planar_code);
            const bool settled = x.state == Node::settled;
            r.status = settled ? (x.rule == Rule::leaf ? TypeStatus::leaf : TypeStatus::certified) : TypeStatus::open;
            r.rule = settled ? x.rule : Rule::none;
            r.prop1 = x.prop1;
            r.tree_size = settled ? x.cost : -1;
            r.depth = settled ? x.depth : -1;
            if (settled && x.rule != Rule::leaf) c.split = x.split;
            batch.certificates.push_back(std::move(c));
            x.dirty = false;
        }
        save_(batch);
    }
};

}  // namespace

CertifyReport certify(const CertifyOptions& o, const std::vector<Certificate>& settled, const CertificateSink& save) {
    Certifier c(o, save);
    return c.run(settled);
}

std::string class_bounds(const CertifyOptions& o) {
    return "n<=" + std::to_string(o.max_n) + (o.max_valence ? " valence<=" + std::to_string(o.max_valence) : "") +
           " slack=" + std::to_string(o.slack) + (o.minimal ? " minimal" : "") +
           (o.max_leaf_valence ? " leaves<=" + std::to_string(o.max_leaf_valence) : "");
}

}  // namespace hexnode
