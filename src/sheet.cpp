#include "sheet.h"

#include "mesh_quality.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <array>
#include <deque>
#include <functional>
#include <map>
#include <numeric>

namespace hexnode {

namespace {

std::string edge_name(const HexTopology& t, int e) { return std::to_string(t.edges[e].a) + "-" + std::to_string(t.edges[e].b); }

/// The two edges at v of a face containing v.
std::array<int, 2> edges_at(const HexTopology& t, int f, int v) {
    const auto& q = t.faces[f].v;
    for (int i = 0; i < 4; ++i)
        if (q[i] == v) return {t.edge_between(v, q[(i + 3) % 4]), t.edge_between(v, q[(i + 1) % 4])};
    return {-1, -1};
}

/// The faces containing v, sorted.
std::vector<int> faces_at(const HexTopology& t, int v) {
    std::vector<int> out;
    for (int e : t.vertex_edges[v])
        for (int f : t.edges[e].faces) out.push_back(f);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

/// The growth of one sheet, with chronological backtracking over the ways of
/// closing it: each closure with more than one candidate path is a choice
/// point (the state before it, the ranked paths, the next one to try). On a
/// failure at vertex w the growth resumes at the latest choice point with an
/// untried path whose closure (or the growth after it) put a face near w,
/// that is with a vertex on a hex at w; choice points that did not come near
/// w are dropped, since taking another path there leaves w as it was.
class Grower {
public:
    Grower(const HexTopology& t, const ClosureScore& score, bool turn, int backtracks)
        : t_(t), score_(score), turn_(turn), budget_(backtracks), near_(t.boundary_vertex.size(), 0) {
        s_.in.assign(t.faces.size(), 0);
        s_.count.assign(t.edges.size(), 0);
        s_.blocked.assign(t.edges.size(), 0);
        s_.dirty.assign(t.boundary_vertex.size(), 0);
        s_.next_to_closed.assign(t.boundary_vertex.size(), 0);
    }

    GrownSheet run(const std::vector<int>& seed) {
        for (int f : seed)
            if (!add(f)) return result();
        bool ok = grow();
        if (!ok) {
            const GrownSheet first = s_.out;  // the failure reported when no other closure helps
            while (!ok && backtrack()) ok = grow();
            if (!ok) {
                s_.out = first;
                if (tried_) s_.out.failure += " (and after " + std::to_string(tried_) + " other closures)";
            }
        }
        s_.out.ok = ok;
        s_.out.backtracks = tried_;
        return result();
    }

private:
    /// Everything a choice point restores.
    struct State {
        std::vector<char> in;              // faces in the sheet
        std::vector<int> count;            // sheet faces per edge
        std::vector<char> blocked;         // regular edges where the straight continuation would hit the sheet
        std::vector<char> dirty;           // vertices to check
        std::vector<int> dirty_list;
        std::vector<char> next_to_closed;  // along a singular edge from a closed vertex
        std::deque<int> edges;             // edges whose count changed
        GrownSheet out;
    };
    struct Choice {
        State before;                            // the state before the closure
        int v = -1;                              // the vertex closed
        std::vector<int> rest;                   // the vertices still to check after v in that round
        std::vector<std::vector<int>> options;   // the closing paths (faces), best first
        size_t next = 1;                         // the next option to try
        size_t mark = 0;                         // sheet faces before the closure
    };

    const HexTopology& t_;
    const ClosureScore& score_;
    bool turn_;
    int budget_;       // backtracks left
    int tried_ = 0;    // backtracks taken
    State s_;
    std::vector<Choice> choices_;
    std::vector<int> pending_;  // this round's vertices to check, in order
    size_t at_ = 0;             // the one being checked
    std::vector<int> near_;     // stamps: vertices on the hexes at the failure vertex
    int stamp_ = 0;

    GrownSheet result() {
        GrownSheet r = s_.out;
        std::sort(r.faces.begin(), r.faces.end());
        std::sort(r.closed_at.begin(), r.closed_at.end());
        std::sort(r.turned_at.begin(), r.turned_at.end());
        return r;
    }

    bool fail(const std::string& why, int v) {
        s_.out.ok = false;
        s_.out.failure = why;
        s_.out.failure_vertex = v;
        return false;
    }

    /// fail() for the closures, which count faces: -1.
    int stuck(const std::string& why, int v) {
        fail(why, v);
        return -1;
    }

    /// One closure at a time, the straight growth propagated after each: a
    /// closure sees every face the closures before it added. Vertices along
    /// the singular edges of one just closed come first, so that a curve is
    /// closed vertex after vertex from one end, each closure continuing the
    /// one before (closed independently, neighbours on a curve chose
    /// different sides and the sheet crossed itself). False on a failure.
    bool grow() {
        for (;;) {
            if (!propagate()) return false;
            if (s_.dirty_list.empty()) return true;
            pending_.clear();
            for (int v : s_.dirty_list) {
                s_.dirty[v] = 0;
                pending_.push_back(v);
            }
            s_.dirty_list.clear();
            const auto& nc = s_.next_to_closed;
            std::sort(pending_.begin(), pending_.end(), [&](int a, int b) { return std::pair(!nc[a], a) < std::pair(!nc[b], b); });
            for (at_ = 0; at_ < pending_.size(); ++at_) {
                const int added = close_at(pending_[at_]);
                if (added < 0) return false;
                if (added == 0) continue;
                closed(pending_[at_], std::vector<int>(pending_.begin() + static_cast<long>(at_) + 1, pending_.end()));
                break;
            }
        }
    }

    /// After closing v: the round's remaining vertices are checked again, and
    /// v's neighbours along singular edges come first.
    void closed(int v, const std::vector<int>& rest) {
        for (int w : rest) mark_dirty(w);
        for (int e : t_.vertex_edges[v])
            if (!t_.regular(e)) s_.next_to_closed[t_.edges[e].a == v ? t_.edges[e].b : t_.edges[e].a] = 1;
    }

    /// Resume at the latest choice point near the failure with a path left
    /// to try (see the class comment). False when there is none or the
    /// budget is spent.
    bool backtrack() {
        for (;;) {
            const int w = s_.out.failure_vertex;
            if (w < 0 || budget_ <= 0) return false;
            ++stamp_;
            for (int h : t_.vertex_hexes[w])
                for (int f : t_.hex_faces[h])
                    for (int x : t_.faces[f].v) near_[x] = stamp_;
            const auto& faces = s_.out.faces;
            auto touches = [&](size_t i) {
                if (near_[choices_[i].v] == stamp_) return true;
                const size_t end = i + 1 < choices_.size() ? choices_[i + 1].mark : faces.size();
                for (size_t k = choices_[i].mark; k < end; ++k)
                    for (int x : t_.faces[faces[k]].v)
                        if (near_[x] == stamp_) return true;
                return false;
            };
            size_t i = choices_.size();
            while (i > 0 && (choices_[i - 1].next >= choices_[i - 1].options.size() || !touches(i - 1))) --i;
            if (i == 0) return false;
            choices_.resize(i);
            --budget_;
            ++tried_;
            Choice& c = choices_.back();
            s_ = c.before;
            const std::vector<int> path = c.options[c.next++];
            const int v = c.v;
            const std::vector<int> rest = c.rest;
            if (c.next >= c.options.size()) choices_.pop_back();  // its state is no longer needed
            if (apply(v, path)) {
                closed(v, rest);
                return true;
            }
        }
    }

    /// Close the sheet at v by a path's faces.
    bool apply(int v, const std::vector<int>& path) {
        s_.out.closed_at.push_back(v);
        for (int f : path)
            if (!add(f)) return false;
        return true;
    }

    bool add(int f) {
        if (s_.in[f]) return true;
        const auto& q = t_.faces[f].v;
        if (t_.faces[f].boundary()) return fail("the sheet would contain the boundary face at vertex " + std::to_string(q[0]), q[0]);
        s_.in[f] = 1;
        s_.out.faces.push_back(f);
        for (int i = 0; i < 4; ++i) {
            const int e = t_.edge_between(q[i], q[(i + 1) % 4]);
            ++s_.count[e];
            if (s_.count[e] > 2) return fail("edge " + edge_name(t_, e) + " has three sheet faces (the sheet is not manifold there)", q[i]);
            if (t_.edges[e].boundary && s_.count[e] > 1)
                return fail("boundary edge " + edge_name(t_, e) + " has two sheet faces (the sheet pinches the boundary)", q[i]);
            s_.edges.push_back(e);
            mark_dirty(q[i]);
        }
        return true;
    }

    /// Whether face f can join the sheet without an edge getting three
    /// sheet faces (or a boundary edge two).
    bool fits(int f) const {
        if (s_.in[f] || t_.faces[f].boundary()) return false;
        const auto& q = t_.faces[f].v;
        for (int i = 0; i < 4; ++i) {
            const int e = t_.edge_between(q[i], q[(i + 1) % 4]);
            if (s_.count[e] >= 2 || (t_.edges[e].boundary && s_.count[e] >= 1)) return false;
        }
        return true;
    }

    void mark_dirty(int v) {
        if (!s_.dirty[v]) {
            s_.dirty[v] = 1;
            s_.dirty_list.push_back(v);
        }
    }

    /// Across every regular edge with one sheet face, add the parallel face.
    /// Where that face would make the sheet cross itself, the edge is
    /// blocked instead: the sheet then turns there, closed at the edge's
    /// ends like at a singular edge.
    bool propagate() {
        while (!s_.edges.empty()) {
            const int e = s_.edges.front();
            s_.edges.pop_front();
            if (s_.count[e] != 1 || !t_.regular(e) || s_.blocked[e]) continue;
            int f = -1;
            for (int g : t_.edges[e].faces)
                if (s_.in[g]) f = g;
            const int g = t_.opposite_face(f, e);
            if (g < 0) return fail("no face opposite the sheet at regular edge " + edge_name(t_, e), t_.edges[e].a);
            if (!fits(g) && !turn_) return add(g);  // names the edge with three sheet faces
            if (!fits(g)) {
                s_.blocked[e] = 1;
                s_.out.turned_at.push_back(e);
                mark_dirty(t_.edges[e].a);
                mark_dirty(t_.edges[e].b);
                continue;
            }
            if (!add(g)) return false;
        }
        return true;
    }

    /// Check the sheet at v, closing it by a link path where it ends on
    /// singular edges. Returns the faces added, or -1 on failure.
    int close_at(int v) {
        const auto& ve = t_.vertex_edges[v];
        std::map<int, int> local;  // edge id -> link vertex
        for (size_t i = 0; i < ve.size(); ++i) local[ve[i]] = static_cast<int>(i);
        const auto fs = faces_at(t_, v);
        // Components of the sheet at v (union-find over link vertices).
        std::vector<int> parent(ve.size());
        std::iota(parent.begin(), parent.end(), 0);
        std::function<int(int)> find = [&](int x) { return parent[x] == x ? x : parent[x] = find(parent[x]); };
        for (int f : fs)
            if (s_.in[f]) {
                auto [a, b] = edges_at(t_, f, v);
                parent[find(local[a])] = find(local[b]);
            }
        std::vector<int> ends, interior_ends;
        int components = 0;
        for (size_t i = 0; i < ve.size(); ++i) {
            const int c = s_.count[ve[i]];
            if (c == 0) continue;
            if (find(static_cast<int>(i)) == static_cast<int>(i)) ++components;
            if (c == 1) {
                ends.push_back(ve[i]);
                if (!t_.edges[ve[i]].boundary) interior_ends.push_back(ve[i]);
            }
        }
        if (components == 0) return 0;
        const bool boundary = t_.boundary_vertex[v];
        const std::string at = "vertex " + std::to_string(v);
        if (components > 1) return stuck("the sheet meets " + at + " more than once", v);
        if (!boundary) {
            if (ends.empty()) return 0;  // one cycle: manifold here
            if (ends.size() != 2) return stuck("the sheet meets " + at + " more than once", v);
            // A path between two singular edges: close it (Put-v-In-S).
            return close_path(v, ve, local, fs, ends[0], {ends[1]});
        }
        if (interior_ends.empty()) {
            if (ends.size() != 2) return stuck("the sheet closes around boundary " + at + " instead of ending on the boundary", v);
            return 0;
        }
        // Extend the first interior end to a free boundary edge.
        std::vector<int> targets;
        for (int e : ve)
            if (t_.edges[e].boundary && s_.count[e] == 0) targets.push_back(e);
        for (int e : interior_ends)
            if (e != interior_ends[0]) targets.push_back(e);
        return close_path(v, ve, local, fs, interior_ends[0], targets);
    }

    /// Close the sheet at v by a path in v's link from edge `from` to one of
    /// `to`, through edges without sheet faces and along interior faces not
    /// in the sheet (closures() ranks them); with budget left and more than
    /// one path, the others are kept in a choice point. Returns the faces
    /// added, or -1 when there is no path.
    int close_path(int v, const std::vector<int>& ve, std::map<int, int>& local, const std::vector<int>& fs, int from,
                   const std::vector<int>& to) {
        auto options = closures(v, ve, local, fs, from, to);
        if (options.empty()) return stuck("no path in the link of vertex " + std::to_string(v) + " closes the sheet there", v);
        if (options.size() > 1 && budget_ > 0) {
            Choice c;
            c.before = s_;
            c.v = v;
            c.rest.assign(pending_.begin() + static_cast<long>(at_) + 1, pending_.end());
            c.mark = s_.out.faces.size();
            c.options = options;
            choices_.push_back(std::move(c));
        }
        if (!apply(v, options[0])) return -1;
        return static_cast<int>(options[0].size());
    }

    /// The paths closing the sheet at v, best first: the shortest (found by
    /// breadth-first search); with a scorer at an interior vertex, the
    /// scorer's best of the simple paths at most 3 longer (at most 64 tried;
    /// ties: the shorter, then the first found); then, with backtracks left,
    /// the other such paths in the same order. Empty when there is none.
    std::vector<std::vector<int>> closures(int v, const std::vector<int>& ve, std::map<int, int>& local, const std::vector<int>& fs, int from,
                                           const std::vector<int>& to) {
        const int n = static_cast<int>(ve.size());
        std::vector<std::vector<std::pair<int, int>>> adj(n);  // link vertex -> (link vertex, face)
        for (int f : fs) {
            if (!fits(f)) continue;
            auto [a, b] = edges_at(t_, f, v);
            adj[local[a]].push_back({local[b], f});
            adj[local[b]].push_back({local[a], f});
        }
        std::vector<char> goal(n, 0);
        for (int e : to) goal[local[e]] = 1;
        const int a = local[from];
        std::vector<int> prev(n, -2), via(n, -1);
        std::deque<int> q{a};
        prev[a] = -1;
        int hit = -1;
        while (!q.empty() && hit < 0) {
            const int x = q.front();
            q.pop_front();
            for (auto [y, f] : adj[x]) {
                if (prev[y] != -2) continue;
                if (!goal[y] && s_.count[ve[y]] != 0) continue;  // through free edges only
                prev[y] = x;
                via[y] = f;
                if (goal[y]) {
                    hit = y;
                    break;
                }
                q.push_back(y);
            }
        }
        if (hit < 0) return {};
        std::vector<int> shortest;  // faces of the closing path
        for (int y = hit; prev[y] >= 0; y = prev[y]) shortest.push_back(via[y]);
        const bool scored = score_ && !t_.boundary_vertex[v] && to.size() == 1;
        if (!scored && budget_ <= 0) return {shortest};
        // The simple paths at most 3 longer than the shortest (at most 64).
        struct Path {
            std::vector<int> vertices, faces;  // link vertices after a; the faces along them
            double score = 0;
        };
        std::vector<Path> paths;
        const size_t limit = shortest.size() + 3;
        std::vector<int> stack_v, stack_f;
        std::vector<char> on(n, 0);
        on[a] = 1;
        std::function<void(int)> dfs = [&](int x) {
            for (auto [y, f] : adj[x]) {
                if (paths.size() >= 64) return;
                if (on[y] || (!goal[y] && s_.count[ve[y]] != 0)) continue;
                stack_v.push_back(y);
                stack_f.push_back(f);
                if (goal[y]) {
                    paths.push_back({stack_v, stack_f, 0});
                } else if (stack_v.size() < limit) {
                    on[y] = 1;
                    dfs(y);
                    on[y] = 0;
                }
                stack_v.pop_back();
                stack_f.pop_back();
            }
        };
        dfs(a);
        const bool use_score = scored && score_paths(v, ve, fs, local, a, to[0], paths);
        std::stable_sort(paths.begin(), paths.end(), [&](const Path& x, const Path& y) {
            return std::pair(use_score ? x.score : 0.0, x.faces.size()) < std::pair(use_score ? y.score : 0.0, y.faces.size());
        });
        std::vector<std::vector<int>> out;
        if (!use_score) out.push_back(shortest);
        for (auto& p : paths) {
            if (budget_ <= 0 && !out.empty()) break;  // no backtracking: the first only
            if (!use_score && std::is_permutation(p.faces.begin(), p.faces.end(), shortest.begin(), shortest.end())) continue;
            out.push_back(std::move(p.faces));
        }
        if (out.empty()) out.push_back(shortest);
        return out;
    }

    /// Scores each path by the cycle it closes at v: the sheet's path from
    /// a to edge `to`, then back along the new path. False when the
    /// sheet's path at v cannot be followed (the scorer is then not used).
    template <class Path>
    bool score_paths(int v, const std::vector<int>& ve, const std::vector<int>& fs, std::map<int, int>& local, int a, int to,
                     std::vector<Path>& paths) {
        const int n = static_cast<int>(ve.size());
        const int b = local[to];
        auto other = [&](int x) { return t_.edges[ve[x]].a == v ? t_.edges[ve[x]].b : t_.edges[ve[x]].a; };
        std::vector<std::vector<int>> sheet_adj(n);
        for (int f : fs)
            if (s_.in[f]) {
                auto [x, y] = edges_at(t_, f, v);
                sheet_adj[local[x]].push_back(local[y]);
                sheet_adj[local[y]].push_back(local[x]);
            }
        std::vector<int> existing{a};
        for (int prev = -1, cur = a; cur != b;) {
            int next = -1;
            for (int y : sheet_adj[cur])
                if (y != prev) next = y;
            if (next < 0 || existing.size() > static_cast<size_t>(n)) return false;
            prev = cur;
            cur = next;
            existing.push_back(cur);
        }
        for (auto& p : paths) {
            std::vector<int> cycle;
            for (int x : existing) cycle.push_back(other(x));
            for (size_t k = p.vertices.size() - 1; k-- > 0;) cycle.push_back(other(p.vertices[k]));
            p.score = score_(v, cycle);
        }
        return true;
    }
};

/// Untangle: move each of `movable` (a pattern search over the six axis
/// directions, the step halved on failure) to raise the smallest scaled
/// Jacobian of its hexes, sweeping until every hex of `hexes` is valid or
/// nothing improves. `vertex_hexes[i]` lists the hexes at movable[i].
///
/// A trial position of x changes only the corners that x is at or joined
/// to (4 of each hex's 8); the others bound what x can reach. A trial is
/// rejected at the first moving corner no better than the best so far, and
/// a vertex whose fixed corners already bound it is left at once. The
/// accepted moves, hence the result, are those of evaluating every corner
/// of every trial (a minimum is exact in any order).
bool untangle(HexMesh& m, const std::vector<int>& movable, const std::vector<std::vector<int>>& vertex_hexes,
              const std::vector<int>& hexes, double scale) {
    std::vector<std::pair<int, int>> moving;  // (hex, corner) changed by the vertex being moved
    for (int sweep = 0; sweep < 40; ++sweep) {
        if (min_scaled_jacobian(m, hexes) > 0) return true;
        bool improved = false;
        for (size_t i = 0; i < movable.size(); ++i) {
            const int x = movable[i];
            auto& p = m.points[x];
            moving.clear();
            double fixed = 1;  // the smallest corner x does not change
            for (int h : vertex_hexes[i]) {
                const auto& hx = m.hexes[h];
                const int at = static_cast<int>(std::find(hx.begin(), hx.end(), x) - hx.begin());
                for (int c = 0; c < 8; ++c) {
                    const auto& fr = kCornerFrame[c];
                    if (c == at || fr[0] == at || fr[1] == at || fr[2] == at) moving.emplace_back(h, c);
                    else fixed = std::min(fixed, corner_scaled_jacobian(m, h, c));
                }
            }
            double best = fixed;
            for (auto [h, c] : moving) best = std::min(best, corner_scaled_jacobian(m, h, c));
            if (best > 0.2) continue;
            // Whether x's trial position beats best (then best is its minimum).
            auto better = [&] {
                const double bar = best + 1e-12;
                if (fixed <= bar) return false;
                double q = fixed;
                for (auto [h, c] : moving) {
                    q = std::min(q, corner_scaled_jacobian(m, h, c));
                    if (q <= bar) return false;
                }
                best = q;
                return true;
            };
            for (double step = 0.25 * scale; step > 1e-4 * scale && fixed > best + 1e-12; step /= 2) {
                bool moved = true;
                while (moved) {
                    moved = false;
                    for (int axis = 0; axis < 3; ++axis)
                        for (double sgn : {1.0, -1.0}) {
                            const double old = p[axis];
                            p[axis] += sgn * step;
                            if (better()) {
                                moved = improved = true;
                            } else {
                                p[axis] = old;
                            }
                        }
                }
            }
        }
        if (!improved) break;
    }
    return min_scaled_jacobian(m, hexes) > 0;
}

std::array<double, 3> centroid(const HexMesh& m, int h) {
    std::array<double, 3> c{0, 0, 0};
    for (int v : m.hexes[h])
        for (int j = 0; j < 3; ++j) c[j] += m.points[v][j] / 8;
    return c;
}

}  // namespace

GrownSheet grow_sheet(const HexTopology& t, const std::vector<int>& seed, const ClosureScore& score, bool turn, int backtracks) {
    Grower g(t, score, turn, backtracks);
    return g.run(seed);
}

Inflated inflate_sheet(const HexMesh& m, const HexTopology& t, const std::vector<int>& faces) {
    Inflated r;
    auto fail = [&](const std::string& why) {
        r.ok = false;
        r.failure = why;
        return r;
    };
    std::vector<char> in(t.faces.size(), 0);
    for (int f : faces) in[f] = 1;
    std::vector<int> count(t.edges.size(), 0);
    std::vector<std::array<int, 4>> fedges(t.faces.size());
    for (int f : faces)
        for (int i = 0; i < 4; ++i) {
            fedges[f][i] = t.edge_between(t.faces[f].v[i], t.faces[f].v[(i + 1) % 4]);
            ++count[fedges[f][i]];
        }
    // 1. Orient: plus[f] = the hex on the sheet's second side.
    std::vector<int> plus(t.faces.size(), -1);
    for (int f0 : faces) {
        if (plus[f0] >= 0) continue;
        plus[f0] = t.faces[f0].hexes[1];
        std::deque<int> q{f0};
        while (!q.empty()) {
            const int f = q.front();
            q.pop_front();
            for (int e : fedges[f]) {
                if (count[e] != 2) continue;
                int g = -1;
                for (int x : t.edges[e].faces)
                    if (in[x] && x != f) g = x;
                // Walk around e from f's second side until g.
                int hex = plus[f], came = f, gp = -1;
                for (int guard = 0; guard < 64 && gp < 0; ++guard) {
                    int next = -1;
                    for (int x : t.hex_faces[hex])
                        if (x != came && std::find(t.edges[e].faces.begin(), t.edges[e].faces.end(), x) != t.edges[e].faces.end()) next = x;
                    if (next < 0) return fail("the hexes around edge " + edge_name(t, e) + " do not close");
                    if (next == g) {
                        gp = hex;
                        break;
                    }
                    if (t.faces[next].boundary()) return fail("the sheet's sides at edge " + edge_name(t, e) + " are not separated");
                    hex = t.faces[next].hexes[0] == hex ? t.faces[next].hexes[1] : t.faces[next].hexes[0];
                    came = next;
                }
                if (gp < 0) return fail("the hexes around edge " + edge_name(t, e) + " do not close");
                if (plus[g] < 0) {
                    plus[g] = gp;
                    q.push_back(g);
                } else if (plus[g] != gp) {
                    return fail("the sheet is one-sided (not orientable) at edge " + edge_name(t, e));
                }
            }
        }
    }
    // 2. The two sides at every sheet vertex.
    std::vector<int> sheet_vertices;
    for (int f : faces)
        for (int v : t.faces[f].v) sheet_vertices.push_back(v);
    std::sort(sheet_vertices.begin(), sheet_vertices.end());
    sheet_vertices.erase(std::unique(sheet_vertices.begin(), sheet_vertices.end()), sheet_vertices.end());
    std::vector<std::map<int, int>> side(sheet_vertices.size());  // hex -> +1 / -1
    for (size_t i = 0; i < sheet_vertices.size(); ++i) {
        const int v = sheet_vertices[i];
        auto& s = side[i];
        std::deque<int> q;
        auto put = [&](int h, int sgn) {
            auto it = s.find(h);
            if (it == s.end()) {
                s[h] = sgn;
                q.push_back(h);
                return true;
            }
            return it->second == sgn;
        };
        for (int f : faces_at(t, v))
            if (in[f]) {
                const int p = plus[f], mn = t.faces[f].hexes[0] == p ? t.faces[f].hexes[1] : t.faces[f].hexes[0];
                if (!put(p, 1) || !put(mn, -1)) return fail("the sheet does not separate the hexes at vertex " + std::to_string(v));
            }
        while (!q.empty()) {
            const int h = q.front();
            q.pop_front();
            for (int f : t.hex_faces[h]) {
                if (in[f] || t.faces[f].boundary()) continue;
                const auto& fv = t.faces[f].v;
                if (std::find(fv.begin(), fv.end(), v) == fv.end()) continue;
                const int o = t.faces[f].hexes[0] == h ? t.faces[f].hexes[1] : t.faces[f].hexes[0];
                if (!put(o, s[h])) return fail("the sheet does not separate the hexes at vertex " + std::to_string(v));
            }
        }
        if (s.size() != t.vertex_hexes[v].size()) return fail("the hexes at vertex " + std::to_string(v) + " are not all reached from the sheet");
    }
    // 3. Copies, new hexes, and positions (tried with shrinking offsets).
    const int nv = static_cast<int>(m.points.size());
    std::map<int, int> copy;  // sheet vertex -> its second-side copy
    for (size_t i = 0; i < sheet_vertices.size(); ++i) copy[sheet_vertices[i]] = nv + static_cast<int>(i);
    HexMesh out = m;
    out.points.resize(nv + sheet_vertices.size());
    for (size_t i = 0; i < sheet_vertices.size(); ++i)
        for (auto [h, sgn] : side[i])
            if (sgn > 0)
                for (int& x : out.hexes[h])
                    if (x == sheet_vertices[i]) x = copy[x];
    for (int f : faces) {
        auto q = t.faces[f].v;  // outward for hexes[0]
        if (t.faces[f].hexes[0] == plus[f]) std::swap(q[1], q[3]);  // outward for the first-side hex
        out.hexes.push_back({q[0], q[1], q[2], q[3], copy[q[0]], copy[q[1]], copy[q[2]], copy[q[3]]});
    }
    std::vector<std::array<double, 3>> towards_minus(sheet_vertices.size()), towards_plus(sheet_vertices.size());
    std::vector<int> touched;
    for (size_t i = 0; i < sheet_vertices.size(); ++i) {
        std::array<double, 3> cm{0, 0, 0}, cp{0, 0, 0};
        int nm = 0, np = 0;
        for (auto [h, sgn] : side[i]) {
            auto c = centroid(m, h);
            for (int j = 0; j < 3; ++j) (sgn > 0 ? cp : cm)[j] += c[j];
            (sgn > 0 ? np : nm)++;
            touched.push_back(h);
        }
        for (int j = 0; j < 3; ++j) towards_minus[i][j] = cm[j] / nm, towards_plus[i][j] = cp[j] / np;
    }
    for (size_t h = m.hexes.size(); h < out.hexes.size(); ++h) touched.push_back(static_cast<int>(h));
    std::sort(touched.begin(), touched.end());
    touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
    // Place the copies a fraction of the way towards their side's hexes;
    // where that inverts a hex, untangle the sheet's vertices and copies.
    // The untangling may move every vertex of the touched hexes (the sheet's
    // vertices, their copies and their neighbours); each is judged by all
    // of its hexes.
    std::vector<int> movable;
    for (int h : touched)
        for (int x : out.hexes[h]) movable.push_back(x);
    std::sort(movable.begin(), movable.end());
    movable.erase(std::unique(movable.begin(), movable.end()), movable.end());
    std::vector<std::vector<int>> at(movable.size());
    for (size_t h = 0; h < out.hexes.size(); ++h)
        for (int x : out.hexes[h])
            if (auto it = std::lower_bound(movable.begin(), movable.end(), x); it != movable.end() && *it == x)
                at[it - movable.begin()].push_back(static_cast<int>(h));
    std::vector<int> judged;  // every hex at a movable vertex
    for (auto& a : at) judged.insert(judged.end(), a.begin(), a.end());
    std::sort(judged.begin(), judged.end());
    judged.erase(std::unique(judged.begin(), judged.end()), judged.end());
    double scale = 0;  // the mean edge length at the sheet, for the search's steps
    for (int f : faces)
        for (int k = 0; k < 4; ++k) {
            const auto& a = m.points[t.faces[f].v[k]];
            const auto& b = m.points[t.faces[f].v[(k + 1) % 4]];
            scale += std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
        }
    scale /= 4.0 * faces.size();
    const double s = 0.3;
    for (size_t i = 0; i < sheet_vertices.size(); ++i) {
        const auto& p = m.points[sheet_vertices[i]];
        for (int j = 0; j < 3; ++j) {
            out.points[sheet_vertices[i]][j] = p[j] + s * (towards_minus[i][j] - p[j]);
            out.points[nv + i][j] = p[j] + s * (towards_plus[i][j] - p[j]);
        }
    }
    if (min_scaled_jacobian(out, judged) > 0 || untangle(out, movable, at, judged, scale)) {
        r.ok = true;
        r.offset = s;
        r.mesh = std::move(out);
        for (auto [v, c] : copy) r.copies.push_back({v, c});
        return r;
    }
    int worst = -1;
    double q = 2;
    for (int h : judged)
        if (double x = min_scaled_jacobian(out, {h}); x < q) q = x, worst = h;
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.3f", q);
    return fail("the copies cannot be placed without inverting a hex (after untangling, hex " + std::to_string(worst) +
                (worst >= static_cast<int>(m.hexes.size()) ? " (new)" : "") + " has scaled Jacobian " + buf + ")");
}

}  // namespace hexnode
