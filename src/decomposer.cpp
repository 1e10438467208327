#include "decomposer.h"

#include <algorithm>
#include <cctype>
#include <deque>
#include <set>

#include "canonical.h"
#include "cycles.h"
#include "error.h"
#include "generator.h"
#include <mutex>

namespace hexnode {

bool is_leaf(const Triangulation& t) {
    auto c = classify(t).kind;
    return c == TypeClass::regular || c == TypeClass::curve;
}

bool is_shrinking(const Triangulation& t, const std::vector<int>& cycle) {
    auto [a, b] = cycle_sides(t, cycle);
    return a >= 2 && b >= 2;
}

const char* prop1_status_name(Prop1Result::Status s) {
    switch (s) {
        case Prop1Result::Status::not_applicable: return "not_applicable";
        case Prop1Result::Status::no_path: return "no_path";
        case Prop1Result::Status::found: return "found";
    }
    return "?";
}

Prop1Result proposition1(const Triangulation& t) {
    Prop1Result first;
    const int n = t.n();
    for (int u = 0; u < n; ++u) {
        const int d = t.degree(u);
        if (d < 6) continue;
        if (first.status == Prop1Result::Status::not_applicable) first.status = Prop1Result::Status::no_path;
        auto link = t.neighbours(u);
        for (int i = 0; i < d; ++i)
            for (int j = i + 3; j < d; ++j) {
                if (d - (j - i) < 3) continue;  // link distance min(j-i, d-(j-i)) >= 3
                const int a = link[i], b = link[j];
                // BFS from a to b avoiding u and the link except a, b.
                std::vector<int> blocked(n, 0), prev(n, -1);
                blocked[u] = 1;
                for (int w : link) blocked[w] = 1;
                blocked[a] = blocked[b] = 0;
                std::deque<int> q{a};
                prev[a] = a;
                while (!q.empty() && prev[b] < 0) {
                    int v = q.front();
                    q.pop_front();
                    for (int w : t.neighbours(v)) {
                        if (blocked[w] || prev[w] >= 0) continue;
                        if (v == a && w == b) continue;  // handled below as a direct edge
                        prev[w] = v;
                        q.push_back(w);
                    }
                }
                std::vector<int> path;
                if (t.adjacent(a, b)) {
                    path = {a, b};
                } else if (prev[b] >= 0) {
                    for (int v = b; v != a; v = prev[v]) path.push_back(v);
                    path.push_back(a);
                    std::reverse(path.begin(), path.end());
                } else {
                    continue;
                }
                Prop1Result r;
                r.status = Prop1Result::Status::found;
                r.u = u;
                r.a = a;
                r.b = b;
                r.cycle.push_back(u);
                r.cycle.insert(r.cycle.end(), path.begin(), path.end());
                r.shrinking = is_shrinking(t, r.cycle);
                if (r.shrinking) return r;
                if (first.status != Prop1Result::Status::found) first = r;
            }
    }
    return first;
}

std::vector<std::vector<int>> automorphisms(const Triangulation& t, bool oriented) {
    // Codes from every root; roots with the minimal code map onto each other.
    const int n = t.n();
    std::vector<std::pair<int, bool>> best_roots;
    std::vector<uint16_t> best;
    for (int m = 0; m < (oriented ? 1 : 2); ++m)
        for (int d = 0; d < t.num_darts(); ++d) {
            auto c = map_code(t, d, m == 1);
            if (best.empty() || c < best) {
                best = c;
                best_roots.clear();
            }
            if (c == best) best_roots.push_back({d, m == 1});
        }
    // BFS order from a root: the vertex numbering the code uses.
    auto order = [&](int root, bool mirror) {
        std::vector<int> num(n, -1), ord;
        std::vector<int> start{root};
        num[t.tail(root)] = 0;
        ord.push_back(t.tail(root));
        for (size_t i = 0; i < start.size(); ++i) {
            int d0 = start[i], d = d0;
            do {
                int w = t.head(d);
                if (num[w] < 0) {
                    num[w] = static_cast<int>(ord.size());
                    ord.push_back(w);
                    start.push_back(t.twin(d));
                }
                d = mirror ? t.prev_ccw(d) : t.next_ccw(d);
            } while (d != d0);
        }
        return ord;
    };
    auto base = order(best_roots[0].first, best_roots[0].second);
    std::vector<std::vector<int>> out;
    for (auto [d, m] : best_roots) {
        auto o = order(d, m);
        std::vector<int> p(n);
        for (int i = 0; i < n; ++i) p[base[i]] = o[i];
        out.push_back(p);
    }
    return out;
}

std::vector<int> normal_cycle(const std::vector<int>& c) {
    const int k = static_cast<int>(c.size());
    int s = static_cast<int>(std::min_element(c.begin(), c.end()) - c.begin());
    std::vector<int> fwd(k), bwd(k);
    for (int i = 0; i < k; ++i) {
        fwd[i] = c[(s + i) % k];
        bwd[i] = c[(s - i + k) % k];
    }
    return std::min(fwd, bwd);
}

std::vector<SplitInfo> all_splits(const Triangulation& t, int max_length) {
    auto aut = automorphisms(t);
    std::vector<SplitInfo> out;
    std::set<std::vector<int>> seen;
    for_each_simple_cycle(t, 3, max_length > 0 ? max_length : t.n(), [&](const std::vector<int>& c) {
        auto nc = normal_cycle(c);
        if (seen.count(nc)) return true;
        long orbit = 0;
        for (auto& p : aut) {
            std::vector<int> img(c.size());
            for (size_t i = 0; i < c.size(); ++i) img[i] = p[c[i]];
            auto ni = normal_cycle(img);
            if (seen.insert(ni).second) ++orbit;
        }
        if (is_vertex_link(t, c)) return true;
        auto r = split(t, c);
        SplitInfo s;
        s.cycle = nc;
        s.k = r.k;
        s.n1 = r.t1.n();
        s.n2 = r.t2.n();
        s.sig1 = signature_of(r.t1).str();
        s.sig2 = signature_of(r.t2).str();
        s.key1 = canonical_key(r.t1);
        s.key2 = canonical_key(r.t2);
        s.shrinking = s.n1 < t.n() && s.n2 < t.n();
        s.orbit = orbit;
        out.push_back(std::move(s));
        return true;
    });
    return out;
}

std::string Recipe::str() const {
    return parent.str() + " = " + left.str() + " +" + (k ? std::to_string(k) : std::string("n")) + " " + right.str();
}

Recipe parse_recipe(const std::string& text) {
    std::string s;
    for (char c : text)
        if (!std::isspace(static_cast<unsigned char>(c))) s += c;
    auto fail = [&](const std::string& what) { throw InputError("recipe \"" + text + "\": " + what); };
    auto eq = s.find('=');
    if (eq == std::string::npos) fail("expected PARENT=LEFT+kRIGHT, e.g. (0,3,6)=(0,4,4)+5(0,4,4)");
    auto close = s.find(')', eq);
    if (close == std::string::npos || close + 1 >= s.size() || s[close + 1] != '+')
        fail("expected '+k' after the left child's signature");
    size_t p = close + 2, q = p;
    while (q < s.size() && s[q] != '(') ++q;
    std::string kk = s.substr(p, q - p);
    Recipe r;
    r.parent = parse_signature(s.substr(0, eq));
    r.left = parse_signature(s.substr(eq + 1, close - eq));
    if (q >= s.size()) fail("missing the right child's signature");
    r.right = parse_signature(s.substr(q));
    if (kk == "n" || kk == "k" || kk == "?" || kk.empty()) {
        r.k = 0;
    } else {
        for (char c : kk)
            if (!std::isdigit(static_cast<unsigned char>(c))) fail("join valence \"" + kk + "\" is not a number (or n for any)");
        r.k = std::stoi(kk);
        if (r.k < 3 || r.k > 1000) fail("join valence " + kk + " outside 3..1000");
    }
    return r;
}

}  // namespace hexnode

namespace hexnode {

std::vector<Triangulation> types_with_signature(const Signature& sig, int threads) {
    if (!sig.euler_consistent())
        throw InputError("signature " + sig.str() + " has no triangulation: sum of (6 - d) * count must be 12");
    if (sig.n() > 16) throw InputError("signature " + sig.str() + " has n = " + std::to_string(sig.n()) + " > 16: too many types to generate");
    GeneratorOptions g;
    g.min_n = g.max_n = sig.n();
    g.max_degree = std::max(3, sig.max_degree());
    g.threads = std::max(1, threads);
    std::vector<std::pair<std::string, Triangulation>> keyed;
    std::mutex mu;
    generate(g, [&](const GeneratedMap& m) {
        auto t = m.to_triangulation();
        if (!(signature_of(t) == sig)) return;
        auto cf = canonical_form(t);
        std::lock_guard<std::mutex> lock(mu);
        keyed.push_back({cf.key, t.relabelled(cf.canon)});
    });
    std::sort(keyed.begin(), keyed.end(), [](auto& a, auto& b) { return a.first < b.first; });
    std::vector<Triangulation> out;
    for (auto& k : keyed) out.push_back(std::move(k.second));
    return out;
}

RecipeCheck check_recipe(const Recipe& r, int threads) {
    for (const Signature* s : {&r.parent, &r.left, &r.right})
        if (!s->euler_consistent())
            throw InputError("signature " + s->str() + " has no triangulation: sum of (6 - d) * count must be 12");
    RecipeCheck c;
    c.k = r.left.n() + r.right.n() - r.parent.n() - 2;
    if (r.k && r.k != c.k) {
        c.k_mismatch = true;
        return c;
    }
    if (c.k < 3) return c;
    auto parents = types_with_signature(r.parent, threads);
    c.types = static_cast<long>(parents.size());
    for (auto& t : parents) {
        c.cycles += for_each_simple_cycle(t, c.k, c.k, [&](const std::vector<int>& cyc) {
            auto sp = split(t, cyc);
            auto s1 = signature_of(sp.t1), s2 = signature_of(sp.t2);
            if ((s1 == r.left && s2 == r.right) || (s1 == r.right && s2 == r.left)) {
                c.exists = true;
                c.cycle = cyc;
                return false;
            }
            return true;
        });
        if (c.exists) {
            c.parent_key = canonical_key(t);
            break;
        }
    }
    return c;
}

}  // namespace hexnode
