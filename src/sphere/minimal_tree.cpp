#include "minimal_tree.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <set>
#include <unordered_map>

#include <sys/resource.h>
#include <unistd.h>

#include "canonical.h"
#include "cycles.h"
#include "proposition1.h"
#include "error.h"
#include "signature.h"
#include "split.h"
#include "tree_order.h"

namespace hexnode {

std::vector<std::string> MinimalTree::recipe_lines() const {
    std::vector<std::string> lines;
    std::function<void(int, int)> walk = [&](int i, int depth) {
        const Node& x = nodes[i];
        if (x.left < 0) return;
        lines.push_back(std::string(2 * depth, ' ') + x.signature + " = " + nodes[x.left].signature + " +" + std::to_string(x.k) +
                        " " + nodes[x.right].signature);
        walk(x.left, depth + 1);
        walk(x.right, depth + 1);
    };
    if (found) walk(0, 0);
    return lines;
}

// Why split_lower_bound is admissible. Let D(T) count the vertices of T
// whose degree is not 4 (the defects). Splitting T along a cycle C:
//   - a vertex off C keeps its degree and goes to exactly one child;
//   - a vertex on C of degree d becomes d1 + d2 = d + 4 in the children,
//     so if d != 4 the two cannot both be 4: at least one defect remains;
//   - the two new vertices (degree k) add defects when k != 4.
// Hence D(T1) + D(T2) >= D(T), and by induction the leaves of any tree of T
// hold at least D(T) defects in all. A tree with s splits has s + 1
// leaves, each a curve (2 defects) or the octahedron (0), so
// D(T) <= 2 (s + 1), i.e. s >= ceil(D/2) - 1, and s >= 1 for a node.
// Thresholds: a degree-3 vertex on C becomes 3 + 4 (both at least 3), so
// degree-3 vertices never disappear and every tree of a type that has one
// has a leaf with a degree-3 vertex, a valence-3 curve (quality 0.866).
// And since defects never disappear, only D = 0 (the octahedron) reaches
// quality 1.
int split_lower_bound(const Triangulation& t, double min_quality) {
    int defects = 0;
    bool has3 = false;
    for (int v = 0; v < t.n(); ++v) {
        defects += t.degree(v) != 4;
        has3 = has3 || t.degree(v) == 3;
    }
    const double eps = 1e-9;
    if (is_leaf(t) && leaf_quality(t) >= min_quality - eps) return 0;
    if (min_quality > leaf_quality(5) + eps && defects > 0) return -1;
    if (min_quality > leaf_quality(3) + eps && has3) return -1;
    return std::max(1, (defects + 1) / 2 - 1);
}

namespace {

constexpr int kNever = 1 << 28;  // lower bound of a type with no tree

long rss_kb(bool peak) {
    if (peak) {
        rusage u{};
        getrusage(RUSAGE_SELF, &u);
        return u.ru_maxrss;
    }
    long pages = 0, resident = 0;
    if (FILE* f = std::fopen("/proc/self/statm", "r")) {
        if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2) resident = 0;
        std::fclose(f);
    }
    return resident * (sysconf(_SC_PAGESIZE) / 1024);
}

struct LimitReached {
    std::string what;
};

class Search {
public:
    Search(const MinimalOptions& o) : o_(o), t0_(std::chrono::steady_clock::now()) {}

    struct Split {
        int c1, c2, k;
        std::vector<int> cycle;
    };
    struct Info {
        std::string key;
        Triangulation t;
        bool leaf = false;
        bool listed = false;
        std::vector<Split> splits;
        int exact = -1;  // known minimal cost
        int lb = 0;      // cost >= lb proven
        int best_split = -1;
    };

    int intern(const Triangulation& t) {
        auto cf = canonical_form(t);
        auto it = index_.find(cf.key);
        if (it != index_.end()) return it->second;
        Info x;
        x.key = cf.key;
        x.t = t.relabelled(cf.canon);
        const int h = split_lower_bound(x.t, o_.min_quality);
        x.leaf = h == 0;
        if (x.leaf) x.exact = 0;
        x.lb = h < 0 ? kNever : h;
        index_[x.key] = static_cast<int>(info_.size());
        info_.push_back(std::move(x));
        return static_cast<int>(info_.size()) - 1;
    }

    void list(int id) {
        if (info_[id].listed) return;
        info_[id].listed = true;
        const Triangulation t = info_[id].t;
        std::vector<Split> out;
        std::set<std::pair<int, int>> seen;  // one split per pair of children
        for_each_simple_cycle(t, 3, t.n(), [&](const std::vector<int>& c) {
            if (is_vertex_link(t, c)) return true;
            auto [l, r] = cycle_sides(t, c);
            const int k = static_cast<int>(c.size());
            if (l + k + 1 > o_.max_vertices || r + k + 1 > o_.max_vertices) return true;
            auto s = split(t, c);
            ++splits_examined;
            int a = intern(s.t1), b = intern(s.t2);
            if (a == id || b == id) return true;
            if (!seen.insert({std::min(a, b), std::max(a, b)}).second) return true;
            if (info_[a].lb >= kNever || info_[b].lb >= kNever) return true;
            out.push_back({a, b, k, c});
            return true;
        });
        // Cheapest-looking first: leaves, then small children.
        std::stable_sort(out.begin(), out.end(), [&](const Split& x, const Split& y) {
            return info_[x.c1].lb + info_[x.c2].lb < info_[y.c1].lb + info_[y.c2].lb;
        });
        info_[id].splits = std::move(out);
        ++types_explored;
    }

    void check_limits() {
        if (++expansions % 64 != 0) return;
        const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
        if (o_.time_limit > 0 && sec > o_.time_limit)
            throw LimitReached{"time limit of " + std::to_string(static_cast<long>(o_.time_limit)) + " s"};
        if (o_.max_memory_mb > 0 && rss_kb(false) / 1024 > o_.max_memory_mb)
            throw LimitReached{"memory limit of " + std::to_string(o_.max_memory_mb) + " MB"};
        if (o_.progress && sec >= next_report_) {
            next_report_ = sec + 1;
            o_.progress("minimal: budget " + std::to_string(budget) + ", " + std::to_string(types_explored) + " types listed, " +
                        std::to_string(expansions) + " expansions, " + std::to_string(rss_kb(false) / 1024) + " MB");
        }
    }

    /// cost(id) if <= budget, else -1 (recording cost > budget).
    int solve(int id, int budget) {
        if (info_[id].exact >= 0) return info_[id].exact <= budget ? info_[id].exact : -1;
        if (info_[id].lb > budget) return -1;
        check_limits();
        list(id);
        int best = -1, best_i = -1;
        const size_t ns = info_[id].splits.size();
        for (size_t i = 0; i < ns; ++i) {
            const Split s = info_[id].splits[i];
            const int room = (best >= 0 ? best - 1 : budget) - 1;  // for both children
            if (room < 0) break;
            if (info_[s.c1].lb + info_[s.c2].lb > room) continue;
            int x1 = solve(s.c1, room - info_[s.c2].lb);
            if (x1 < 0) continue;
            int x2 = solve(s.c2, room - x1);
            if (x2 < 0) continue;
            if (best < 0 || 1 + x1 + x2 < best) best = 1 + x1 + x2, best_i = static_cast<int>(i);
        }
        if (best >= 0) {
            info_[id].exact = best;
            info_[id].best_split = best_i;
            return best;
        }
        info_[id].lb = std::max(info_[id].lb, budget + 1);
        return -1;
    }

    int build(int id, MinimalTree& out) {
        const Info& x = info_[id];
        MinimalTree::Node n;
        n.key = x.key;
        n.signature = signature_of(x.t).str();
        n.cost = x.exact;
        const int me = static_cast<int>(out.nodes.size());
        out.nodes.push_back(n);
        if (x.leaf) {
            out.quality = std::min(out.quality, leaf_quality(x.t));
            return me;
        }
        const Split& s = x.splits[x.best_split];
        out.nodes[me].k = s.k;
        out.nodes[me].cycle = s.cycle;
        int l = build(s.c1, out);
        int r = build(s.c2, out);
        out.nodes[me].left = l;
        out.nodes[me].right = r;
        return me;
    }

    int lb(int id) const { return info_[id].lb; }

    long types_explored = 0, splits_examined = 0, expansions = 0;
    int budget = 0;

private:
    const MinimalOptions& o_;
    std::chrono::steady_clock::time_point t0_;
    double next_report_ = 1;
    std::vector<Info> info_;
    std::unordered_map<std::string, int> index_;
};

}  // namespace

MinimalTree minimal_tree(const Triangulation& t, const MinimalOptions& o) {
    if (o.max_vertices < 5 || o.max_vertices > 20)
        throw InputError("minimal tree: universe bound " + std::to_string(o.max_vertices) +
                         " outside 5..20 (children of at most that many vertices)");
    if (o.max_splits < 0 || o.max_splits > 64)
        throw InputError("minimal tree: split budget " + std::to_string(o.max_splits) + " outside 0..64");
    if (o.time_limit < 0 || o.max_memory_mb < 0) throw InputError("minimal tree: negative time or memory limit");
    Search s(o);
    MinimalTree out;
    try {
        int root = s.intern(t);
        out.lower_bound = std::min(s.lb(root), o.max_splits + 1);
        for (int b = out.lower_bound; b <= o.max_splits; ++b) {
            s.budget = b;
            int c = s.solve(root, b);
            if (c >= 0) {
                out.found = true;
                out.cost = c;
                out.lower_bound = c;
                out.quality = 1;
                s.build(root, out);
                break;
            }
            out.lower_bound = b + 1;  // budget b refuted
        }
    } catch (const LimitReached& l) {
        out.limit = l.what;
    }
    out.types_explored = s.types_explored;
    out.splits_examined = s.splits_examined;
    out.expansions = s.expansions;
    out.peak_rss_kb = rss_kb(true);
    return out;
}

MinimalTree minimal_tree(const Triangulation& t, int max_vertices, int max_splits) {
    MinimalOptions o;
    o.max_vertices = max_vertices;
    o.max_splits = max_splits;
    return minimal_tree(t, o);
}

std::vector<ParetoPoint> pareto_trees(const Triangulation& t, const MinimalOptions& o) {
    // Thresholds: every leaf quality a curve of the universe can have, highest first.
    std::vector<double> qs{leaf_quality(5)};
    for (int k = 6; k + 2 <= o.max_vertices; ++k) qs.push_back(leaf_quality(k));
    std::vector<ParetoPoint> out;
    for (double q : qs) {
        if (q < o.min_quality - 1e-9) break;
        MinimalOptions oq = o;
        oq.min_quality = q;
        if (!out.empty()) oq.max_splits = std::min(o.max_splits, out.back().tree.cost - 1);
        if (oq.max_splits < 0) break;
        MinimalTree m = minimal_tree(t, oq);
        if (!m.limit.empty()) {
            if (!out.empty()) out.back().tree.limit = m.limit;
            break;
        }
        if (!m.found) continue;
        if (!out.empty() && m.quality > out.back().quality - 1e-9) continue;  // same point
        out.push_back({m.quality, std::move(m)});
    }
    return out;
}

}  // namespace hexnode

#include "cycles.h"

namespace hexnode {

namespace {
/// Appends the tree of t to out; returns its root index or -1.
int quick(const Triangulation& input, MinimalTree& out) {
    const auto cf = canonical_form(input);
    const Triangulation t = input.relabelled(cf.canon);  // cycles are stored in canonical labels
    if (t.n() <= 9 || is_leaf(t)) {
        auto m = minimal_tree(t, t.n() + 2, 12);
        if (!m.found) return -1;
        const int base = static_cast<int>(out.nodes.size());
        for (auto x : m.nodes) {
            if (x.left >= 0) x.left += base, x.right += base;
            out.nodes.push_back(x);
        }
        return base;
    }
    std::vector<int> cycle;
    auto p = proposition1(t);
    if (p.status == Prop1Status::found) cycle = p.cycle;
    if (cycle.empty())
        for_each_simple_cycle(t, 3, t.n(), [&](const std::vector<int>& c) {
            auto [l, r] = cycle_sides(t, c);
            if (l >= 2 && r >= 2) cycle = c;
            return cycle.empty();
        });
    if (cycle.empty()) return -1;
    auto s = split(t, cycle);
    MinimalTree::Node n;
    n.key = cf.key;
    n.signature = signature_of(t).str();
    n.k = s.k;
    n.cycle = cycle;
    const int me = static_cast<int>(out.nodes.size());
    out.nodes.push_back(n);
    int l = quick(s.t1, out);
    if (l < 0) return -1;
    int r = quick(s.t2, out);
    if (r < 0) return -1;
    out.nodes[me].left = l;
    out.nodes[me].right = r;
    out.nodes[me].cost = 1 + out.nodes[l].cost + out.nodes[r].cost;
    return me;
}
}  // namespace

MinimalTree quick_tree(const Triangulation& t) {
    MinimalTree out;
    int root = quick(t, out);
    if (root < 0) {
        out.nodes.clear();
        return out;
    }
    out.found = true;
    out.cost = out.nodes[root].cost;
    return out;
}

}  // namespace hexnode
