#include "minimal_tree.h"

#include <functional>

#include <algorithm>
#include <unordered_map>

#include "canonical.h"
#include "cycles.h"
#include "proposition1.h"
#include "error.h"
#include "signature.h"
#include "split.h"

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

namespace {

class Search {
public:
    Search(int max_vertices) : max_v_(max_vertices) {}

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
        int lb = 0;      // cost > lb - 1 proven
        int best_split = -1;
    };

    int intern(const Triangulation& t) {
        auto cf = canonical_form(t);
        auto it = index_.find(cf.key);
        if (it != index_.end()) return it->second;
        Info x;
        x.key = cf.key;
        x.t = t.relabelled(cf.canon);
        x.leaf = is_leaf(x.t);
        if (x.leaf) x.exact = 0;
        else x.lb = 1;
        index_[x.key] = static_cast<int>(info_.size());
        info_.push_back(std::move(x));
        return static_cast<int>(info_.size()) - 1;
    }

    void list(int id) {
        if (info_[id].listed) return;
        info_[id].listed = true;
        const Triangulation t = info_[id].t;
        std::vector<Split> out;
        for_each_simple_cycle(t, 3, t.n(), [&](const std::vector<int>& c) {
            if (is_vertex_link(t, c)) return true;
            auto [l, r] = cycle_sides(t, c);
            const int k = static_cast<int>(c.size());
            if (l + k + 1 > max_v_ || r + k + 1 > max_v_) return true;
            auto s = split(t, c);
            int a = intern(s.t1), b = intern(s.t2);
            if (a == id || b == id) return true;
            out.push_back({a, b, k, c});
            ++splits_examined;
            return true;
        });
        // Cheapest-looking first: leaves, then small children.
        std::stable_sort(out.begin(), out.end(), [&](const Split& x, const Split& y) {
            return info_[x.c1].lb + info_[x.c2].lb < info_[y.c1].lb + info_[y.c2].lb;
        });
        info_[id].splits = std::move(out);
        ++types_explored;
    }

    /// cost(id) if <= budget, else -1 (recording cost > budget).
    int solve(int id, int budget) {
        if (info_[id].exact >= 0) return info_[id].exact <= budget ? info_[id].exact : -1;
        if (info_[id].lb > budget) return -1;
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
        if (x.leaf) return me;
        const Split& s = x.splits[x.best_split];
        out.nodes[me].k = s.k;
        out.nodes[me].cycle = s.cycle;
        int l = build(s.c1, out);
        int r = build(s.c2, out);
        out.nodes[me].left = l;
        out.nodes[me].right = r;
        return me;
    }

    long types_explored = 0, splits_examined = 0;

private:
    int max_v_;
    std::vector<Info> info_;
    std::unordered_map<std::string, int> index_;
};

}  // namespace

MinimalTree minimal_tree(const Triangulation& t, int max_vertices, int max_splits) {
    if (max_vertices < t.n() || max_vertices > 20)
        throw InputError("minimal tree: universe bound " + std::to_string(max_vertices) + " outside n.." + "20");
    if (max_splits < 0 || max_splits > 64) throw InputError("minimal tree: split budget " + std::to_string(max_splits) + " outside 0..64");
    Search s(max_vertices);
    int root = s.intern(t);
    MinimalTree out;
    for (int b = 0; b <= max_splits; ++b) {
        int c = s.solve(root, b);
        if (c >= 0) {
            out.found = true;
            out.cost = c;
            s.build(root, out);
            break;
        }
    }
    out.types_explored = s.types_explored;
    out.splits_examined = s.splits_examined;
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
