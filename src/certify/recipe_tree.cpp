#include "recipe_tree.h"

#include <algorithm>
#include <functional>

#include "canonical.h"
#include "certificate_db.h"
#include "signature.h"
#include "error.h"
#include "minimal_tree.h"
#include "signature.h"
#include "split.h"
#include "tree_order.h"

namespace hexnode {

namespace {

std::string leaf_text(const Triangulation& t) {
    auto c = classify(t);
    if (c.kind == TypeClass::regular) return "regular";
    return "curve, valence " + std::to_string(c.valences.at(0));
}

/// Appends the database tree below `key`; returns its index, or -1 when the
/// type is not certified there. `path` holds the keys from the root down to
/// key's parent: a key met again on it is a cycle in the split graph, which
/// no sound database has (every split's tree is finite).
int from_db(CertificateDb& db, const std::string& key, RecipeTree& out, std::vector<std::string>& path) {
    const int depth = static_cast<int>(path.size());
    if (auto at = std::find(path.begin(), path.end(), key); at != path.end()) {
        std::string c;
        for (auto i = at; i != path.end(); ++i) c += *i + " -> ";
        throw InputError("database " + db.path() + ": the split graph has a cycle: " + c + key +
                         " (a type split, through its children, into itself); the database is unsound: regenerate it with hexnode certify");
    }
    auto row = db.type(key);
    if (!row) {
        if (depth == 0) return -1;
        throw InputError("database " + db.path() + ": type " + key + " is referenced but missing");
    }
    RecipeTree::Node n;
    n.t = CertificateDb::decode(*row);
    n.key = key;
    n.signature = row->signature;
    n.row = row;
    const int me = static_cast<int>(out.nodes.size());
    if (row->status == TypeStatus::leaf) {
        n.leaf = leaf_text(n.t);
        out.nodes.push_back(std::move(n));
        return me;
    }
    auto s = db.split_of(key);
    if (!s) {
        if (depth == 0) return -1;
        throw InputError("database " + db.path() + ": type " + key + " is used as a child but has no certificate");
    }
    n.k = s->k;
    n.cycle = s->cycle;
    out.nodes.push_back(std::move(n));
    path.push_back(key);
    const int l = from_db(db, s->child1, out, path);
    const int r = from_db(db, s->child2, out, path);
    path.pop_back();
    out.nodes[me].left = l;
    out.nodes[me].right = r;
    return me;
}

}  // namespace

int RecipeTree::splits() const {
    return static_cast<int>(std::count_if(nodes.begin(), nodes.end(), [](const Node& n) { return !n.is_leaf(); }));
}

double RecipeTree::quality_bound() const {
    if (nodes.empty()) return 0;
    double q = 1;
    for (auto& x : nodes)
        if (x.is_leaf()) q = std::min(q, leaf_quality(x.t));
    return q;
}

std::vector<int> RecipeTree::leaf_valences() const {
    std::vector<int> v;
    for (auto& x : nodes)
        if (x.is_leaf()) {
            auto c = classify(x.t);
            if (c.kind == TypeClass::curve) v.push_back(c.valences.at(0));
        }
    std::sort(v.begin(), v.end());
    return v;
}

int RecipeTree::depth() const {
    if (nodes.empty()) return 0;
    std::function<int(int)> h = [&](int i) { return nodes[i].is_leaf() ? 0 : 1 + std::max(h(nodes[i].left), h(nodes[i].right)); };
    return h(0);
}

std::vector<std::string> RecipeTree::lines() const {
    std::vector<std::string> out;
    std::function<void(int, int)> walk = [&](int i, int indent) {
        const Node& n = nodes[i];
        const std::string pad(2 * indent, ' ');
        if (n.is_leaf()) {
            out.push_back(pad + n.signature + " " + n.leaf);
            return;
        }
        out.push_back(pad + n.signature + " = " + nodes[n.left].signature + " +" + std::to_string(n.k) + " " + nodes[n.right].signature);
        walk(n.left, indent + 1);
        walk(n.right, indent + 1);
    };
    if (!nodes.empty()) walk(0, 0);
    return out;
}

void RecipeTree::validate() const {
    const int N = static_cast<int>(nodes.size());
    for (int i = 0; i < N; ++i) {
        const Node& n = nodes[i];
        const std::string where = "recipe tree node " + std::to_string(i) + " (" + n.signature + ")";
        try {
            n.t.validate();
        } catch (const ValidationError& e) {
            throw InputError(where + ": " + e.what());
        }
        if (canonical_key(n.t) != n.key) throw InputError(where + ": its triangulation does not have key " + n.key);
        if (signature_of(n.t).str() != n.signature) throw InputError(where + ": wrong signature");
        if (n.is_leaf()) {
            if (n.right >= 0 || !n.cycle.empty() || n.k != 0) throw InputError(where + ": a leaf with a split");
            if (!is_leaf(n.t)) throw InputError(where + ": marked a leaf but is a node");
            continue;
        }
        if (n.left <= i || n.right <= i || n.left >= N || n.right >= N)
            throw InputError(where + ": child index out of preorder range");
        auto s = split(n.t, n.cycle);
        if (s.k != n.k) throw InputError(where + ": k differs from the cycle length");
        if (canonical_key(s.t1) != nodes[n.left].key || canonical_key(s.t2) != nodes[n.right].key)
            throw InputError(where + ": the cycle does not split it into its children");
    }
}

RecipeTree database_tree(CertificateDb& db, const std::string& key) {
    RecipeTree out;
    std::vector<std::string> path;
    if (from_db(db, key, out, path) == 0) out.source = "database " + db.path();
    else out.nodes.clear();
    return out;
}

RecipeTree recipe_tree(CertificateDb* db, const Triangulation& t) {
    const auto cf = canonical_form(t);
    if (db) {
        auto from = database_tree(*db, cf.key);
        if (from.found()) return from;
    }
    RecipeTree out;
    auto m = quick_tree(t);
    if (!m.found) return out;
    out.source = "on the fly";
    // Expand quick_tree's nodes (which may share children) into a preorder
    // tree, attaching triangulations by splitting each parent.
    std::function<int(int, const Triangulation&)> copy = [&](int i, const Triangulation& ti) {
        const auto& x = m.nodes[i];
        const int me = static_cast<int>(out.nodes.size());
        RecipeTree::Node n;
        n.t = ti;
        n.key = x.key;
        n.signature = x.signature;
        if (x.left < 0) {
            n.leaf = leaf_text(ti);
            out.nodes.push_back(std::move(n));
            return me;
        }
        n.k = x.k;
        n.cycle = x.cycle;
        out.nodes.push_back(std::move(n));
        // The cycle is one of the canonical graph's; our canonical map may be
        // the mirror of the one the search used, which swaps the sides.
        auto s = split(ti, x.cycle);
        auto c1 = canonical_form(s.t1), c2 = canonical_form(s.t2);
        if (c1.key != m.nodes[x.left].key) {
            std::swap(s.t1, s.t2);
            std::swap(c1, c2);
            std::reverse(out.nodes[me].cycle.begin(), out.nodes[me].cycle.end());
        }
        const int l = copy(x.left, s.t1.relabelled(c1.canon));
        const int r = copy(x.right, s.t2.relabelled(c2.canon));
        out.nodes[me].left = l;
        out.nodes[me].right = r;
        return me;
    };
    copy(0, t.relabelled(cf.canon));
    return out;
}

}  // namespace hexnode
