#include "sheet.h"

#include "boundary_features.h"
#include "error.h"
#include "mesh_quality.h"
#include "singular_graph.h"
#include "untangler.h"
#include "vertex_search.h"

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

/// The closure paths a sheet is scored over at a vertex: simple paths in
/// the vertex's link at most kDetour steps longer than the shortest, at
/// most kMaxPaths of them.
constexpr size_t kDetour = 3;
constexpr size_t kMaxPaths = 64;

std::string edge_name(const HexTopology& t, int e) { return std::to_string(t.edges[e].a) + "-" + std::to_string(t.edges[e].b); }

/// The two edges at v of a face containing v.
std::array<int, 2> edges_at(const HexTopology& t, int f, int v) {
    const auto& q = t.faces[f].v;
    for (int i = 0; i < 4; ++i)
        if (q[i] == v) return {t.faces[f].e[(i + 3) % 4], t.faces[f].e[i]};
    return {-1, -1};
}

/// The regions of the hexes at v that the sheet's faces (`in`, by face id)
/// cut them into: connected through the faces at v that are neither in the
/// sheet nor on the boundary. Fills `reg` with hex -> region, the regions
/// numbered in the order of t.vertex_hexes[v]; returns their count. Cost
/// O(hexes at v x log).
int regions_at(const HexTopology& t, const std::vector<char>& in, int v, std::map<int, int>& reg) {
    reg.clear();
    int regions = 0;
    for (int h0 : t.vertex_hexes[v]) {
        if (!reg.emplace(h0, regions).second) continue;
        std::vector<int> q{h0};
        while (!q.empty()) {
            const int h = q.back();
            q.pop_back();
            for (int f : t.hex_faces[h]) {
                if (in[f] || t.faces[f].boundary()) continue;
                const auto& fv = t.faces[f].v;
                if (std::find(fv.begin(), fv.end(), v) == fv.end()) continue;
                const int o = t.faces[f].hexes[0] == h ? t.faces[f].hexes[1] : t.faces[f].hexes[0];
                if (reg.emplace(o, regions).second) q.push_back(o);
            }
        }
        ++regions;
    }
    return regions;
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
    Grower(const HexTopology& t, const ClosureScore& score, SheetGrowth growth, int backtracks)
        : t_(t),
          score_(score),
          turn_(growth == SheetGrowth::turn),
          cross_(growth == SheetGrowth::cross),
          budget_(backtracks),
          near_(t.boundary_vertex.size(), 0) {
        s_.in.assign(t.faces.size(), 0);
        s_.count.assign(t.edges.size(), 0);
        s_.blocked.assign(t.edges.size(), 0);
        s_.dirty.assign(t.boundary_vertex.size(), 0);
        s_.next_to_closed.assign(t.boundary_vertex.size(), 0);
    }

    GrownSheet run(const std::vector<int>& seed) {
        for (int f : seed)
            if (!add(f)) return result();
        bool ok = grow() && separates();
        if (!ok) {
            const GrownSheet first = s_.out;  // the failure reported when no other closure helps
            while (!ok && backtrack()) ok = grow() && separates();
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
    /// For a sheet that crosses itself, what inflation needs of the regions
    /// it cuts the hexes at each of its vertices into (sheet.h): the four
    /// sectors around a crossing edge are four regions; a region that does
    /// not meet the boundary has 0 or 2 corners (sectors of crossing edges),
    /// or 3 at a triple point (else its copy's hexes leave a hole that no
    /// new hex fills); and at a boundary vertex each region meets the
    /// boundary in one arc at most (else its copy would pinch the
    /// boundary). Checked when the growth is done: a
    /// later layer may still cut a region. False, naming the vertex, when
    /// not. Cost O(hexes at the sheet's vertices).
    bool separates() {
        if (!cross_) return true;
        std::vector<int> vs;
        for (int f : s_.out.faces)
            for (int v : t_.faces[f].v) vs.push_back(v);
        std::sort(vs.begin(), vs.end());
        vs.erase(std::unique(vs.begin(), vs.end()), vs.end());
        std::map<int, int> reg;  // hex at v -> region
        for (int v : vs) {
            const int regions = regions_at(t_, s_.in, v, reg);
            int cuts = 0, crossings = 0;     // boundary edges at v on the sheet; crossing edges at v
            std::vector<int> corners(regions, 0);
            for (int e : t_.vertex_edges[v]) {
                if (t_.edges[e].boundary) cuts += s_.count[e] == 1;
                if (s_.count[e] != 4) continue;
                ++crossings;
                std::vector<int> around;
                for (int f : t_.edges[e].faces)
                    for (int h : t_.faces[f].hexes) around.push_back(reg[h]);
                std::sort(around.begin(), around.end());
                around.erase(std::unique(around.begin(), around.end()), around.end());
                if (around.size() != 4) return fail("the sheet touches itself at edge " + edge_name(t_, e) + " without crossing there", v);
                for (int x : around) ++corners[x];
            }
            std::vector<char> touching(regions, 0);  // regions with a boundary face at v
            for (int h : t_.vertex_hexes[v])
                for (int f : t_.hex_faces[h]) {
                    const auto& fv = t_.faces[f].v;
                    if (t_.faces[f].boundary() && std::find(fv.begin(), fv.end(), v) != fv.end()) touching[reg[h]] = 1;
                }
            for (int x = 0; x < regions; ++x)
                if (!touching[x] && corners[x] != 0 && corners[x] != 2 && !(corners[x] == 3 && crossings == 6))
                    return fail("the sheet's layers cross at vertex " + std::to_string(v) + " in a way no hex fills (a region with " +
                                    std::to_string(corners[x]) + " corners)",
                                v);
            if (!t_.boundary_vertex[v]) continue;
            const long arcs = std::count(touching.begin(), touching.end(), 1);
            if (arcs != std::max(cuts, 1))
                return fail("the sheet meets boundary vertex " + std::to_string(v) + " more than once without crossing there", v);
        }
        return true;
    }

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
    bool turn_;   // turn where the straight continuation would cross the sheet
    bool cross_;  // cross there instead (SheetGrowth::cross)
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
        r.crossed_at.clear();
        for (int f : r.faces)
            for (int i = 0; i < 4; ++i)
                if (const int e = t_.faces[f].e[i]; s_.count[e] == 4) r.crossed_at.push_back(e);
        std::sort(r.crossed_at.begin(), r.crossed_at.end());
        r.crossed_at.erase(std::unique(r.crossed_at.begin(), r.crossed_at.end()), r.crossed_at.end());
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
            // In order of (not next to a closed vertex, index): sorted as one
            // integer key each (the rounds sort often; a pair comparison was
            // a seventh of a dead end's time).
            pending_.clear();
            const auto& nc = s_.next_to_closed;
            constexpr unsigned kFar = 1u << 31;
            for (int v : s_.dirty_list) {
                s_.dirty[v] = 0;
                pending_.push_back(static_cast<int>(static_cast<unsigned>(v) | (nc[v] ? 0u : kFar)));
            }
            s_.dirty_list.clear();
            std::sort(pending_.begin(), pending_.end(), [](int a, int b) { return static_cast<unsigned>(a) < static_cast<unsigned>(b); });
            for (int& v : pending_) v = static_cast<int>(static_cast<unsigned>(v) & ~kFar);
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
            const int e = t_.faces[f].e[i];
            ++s_.count[e];
            if (!cross_ && s_.count[e] > 2) return fail("edge " + edge_name(t_, e) + " has three sheet faces (the sheet is not manifold there)", q[i]);
            if (s_.count[e] > 4) return fail("edge " + edge_name(t_, e) + " has five sheet faces (more than two layers cross there)", q[i]);
            if (t_.edges[e].boundary && s_.count[e] > 1)
                return fail("boundary edge " + edge_name(t_, e) + " has two sheet faces (the sheet pinches the boundary)", q[i]);
            s_.edges.push_back(e);
            mark_dirty(q[i]);
        }
        return true;
    }

    /// Whether face f can join the sheet without an edge getting three
    /// sheet faces (five when crossing), or a boundary edge two.
    bool fits(int f) const {
        if (s_.in[f] || t_.faces[f].boundary()) return false;
        for (int i = 0; i < 4; ++i) {
            const int e = t_.faces[f].e[i];
            if (s_.count[e] >= (cross_ ? 4 : 2) || (t_.edges[e].boundary && s_.count[e] >= 1)) return false;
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
    /// ends like at a singular edge. When crossing, the face is added, and
    /// a regular edge with three sheet faces gets the fourth.
    bool propagate() {
        while (!s_.edges.empty()) {
            const int e = s_.edges.front();
            s_.edges.pop_front();
            if (cross_) {
                const int c = s_.count[e];
                if ((c != 1 && c != 3) || !t_.regular(e)) continue;
                int g = -1;
                for (int x : t_.edges[e].faces)
                    if (s_.in[x] == (c == 1)) g = x;  // c == 1: the sheet's face; c == 3: the free one
                if (c == 1) g = t_.opposite_face(g, e);
                if (g < 0) return fail("no face opposite the sheet at regular edge " + edge_name(t_, e), t_.edges[e].a);
                if (!add(g)) return false;
                continue;
            }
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
        const auto& fs = t_.vertex_faces[v];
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
        if (cross_) {
            // Any number of layers: pair up the ends, an interior end with
            // another end or (at a boundary vertex) a free boundary edge.
            std::vector<int> odd;
            for (int e : ve)
                if (s_.count[e] % 2 == 1 && !t_.edges[e].boundary) odd.push_back(e);
            if (odd.empty()) return 0;
            std::vector<int> targets(odd.begin() + 1, odd.end());
            for (int e : ve)
                if (boundary && t_.edges[e].boundary && s_.count[e] == 0) targets.push_back(e);
            return close_path(v, ve, local, fs, odd[0], targets);
        }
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
    /// scorer's best of the simple paths at most kDetour longer (at most kMaxPaths tried;
    /// ties: the shorter, then the first found); then, with backtracks left,
    /// the other such paths in the same order. Empty when there is none.
    std::vector<std::vector<int>> closures(int v, const std::vector<int>& ve, std::map<int, int>& local, const std::vector<int>& fs, int from,
                                           const std::vector<int>& to) {
        const int n = static_cast<int>(ve.size());
        std::vector<char> goal(n, 0);
        for (int e : to) goal[local[e]] = 1;
        // A step of a closing path: along a free face to a free link vertex
        // or a goal; when crossing, on straight across regular edges that
        // one straight layer of the sheet already passes (through the two
        // free faces there), to the next free vertex or goal.
        struct Step {
            int y;
            std::vector<int> faces, through;  // in order from the step's start; the crossed link vertices
        };
        std::vector<std::vector<Step>> adj(n);
        auto other_end = [&](int f, int x) {
            auto [p, r] = edges_at(t_, f, v);
            return local[p] == x ? local[r] : local[p];
        };
        for (int f : fs) {
            if (!fits(f)) continue;
            auto [p, r] = edges_at(t_, f, v);
            for (int x : {local[p], local[r]}) {
                Step st{other_end(f, x), {f}, {}};
                while (cross_ && !goal[st.y] && s_.count[ve[st.y]] == 2 && t_.regular(ve[st.y]) && st.through.size() < static_cast<size_t>(n)) {
                    const int g = t_.opposite_face(st.faces.back(), ve[st.y]);
                    if (g < 0 || !fits(g)) break;
                    st.through.push_back(st.y);
                    st.faces.push_back(g);
                    st.y = other_end(g, st.y);
                }
                if (goal[st.y] || s_.count[ve[st.y]] == 0) adj[x].push_back(std::move(st));  // through free edges only
            }
        }
        const int a = local[from];
        std::vector<int> prev(n, -2);
        std::vector<const Step*> via(n, nullptr);
        std::deque<int> q{a};
        prev[a] = -1;
        int hit = -1;
        while (!q.empty() && hit < 0) {
            const int x = q.front();
            q.pop_front();
            for (const Step& st : adj[x]) {
                const int y = st.y;
                if (prev[y] != -2) continue;
                prev[y] = x;
                via[y] = &st;
                if (goal[y]) {
                    hit = y;
                    break;
                }
                q.push_back(y);
            }
        }
        if (hit < 0) return {};
        std::vector<int> shortest;  // faces of the closing path, from its end
        for (int y = hit; prev[y] >= 0; y = prev[y]) shortest.insert(shortest.end(), via[y]->faces.rbegin(), via[y]->faces.rend());
        const bool scored = score_ && !t_.boundary_vertex[v] && to.size() == 1;
        if (!scored && budget_ <= 0) return {shortest};
        // The simple paths at most kDetour longer than the shortest (at most kMaxPaths).
        struct Path {
            std::vector<int> vertices, faces;  // link vertices after a; the faces along them
            double score = 0;
        };
        std::vector<Path> paths;
        const size_t limit = shortest.size() + kDetour;
        std::vector<int> stack_v, stack_f;
        std::vector<char> on(n, 0);
        on[a] = 1;
        std::function<void(int)> dfs = [&](int x) {
            for (const Step& st : adj[x]) {
                if (paths.size() >= kMaxPaths) return;
                const int y = st.y;
                if (on[y]) continue;
                stack_v.insert(stack_v.end(), st.through.begin(), st.through.end());
                stack_v.push_back(y);
                stack_f.insert(stack_f.end(), st.faces.begin(), st.faces.end());
                if (goal[y]) {
                    paths.push_back({stack_v, stack_f, 0});
                } else if (stack_v.size() < limit) {
                    on[y] = 1;
                    dfs(y);
                    on[y] = 0;
                }
                stack_v.resize(stack_v.size() - st.faces.size());
                stack_f.resize(stack_f.size() - st.faces.size());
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
        for (const auto& x : sheet_adj)
            if (x.size() > 2) return false;  // the sheet crosses itself at v: no single cycle to score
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

std::array<double, 3> centroid(const HexMesh& m, int h) {
    std::array<double, 3> c{0, 0, 0};
    for (int v : m.hexes[h])
        for (int j = 0; j < 3; ++j) c[j] += m.points[v][j] / 8;
    return c;
}

}  // namespace

GrownSheet grow_sheet(const HexTopology& t, const std::vector<int>& seed, const ClosureScore& score, SheetGrowth growth, int backtracks) {
    Grower g(t, score, growth, backtracks);
    return g.run(seed);
}

namespace {

/// One inflation (inflate_sheet): its state, and its phases as methods, in
/// the order inflate_sheet runs them. A phase that can fail returns why
/// (empty when it does not).
class Inflation {
public:
    Inflation(const HexMesh& m, const HexTopology& t, const std::vector<int>& faces, const BoundaryFeatures* features)
        : m_(m), t_(t), faces_(faces), features_(features), nv_(static_cast<int>(m.points.size())) {
        in_.assign(t.faces.size(), 0);
        for (int f : faces) in_[f] = 1;
        count_.assign(t.edges.size(), 0);
        fedges_.resize(t.faces.size());
        for (int f : faces)
            for (int i = 0; i < 4; ++i) {
                fedges_[f][i] = t.faces[f].e[i];
                ++count_[fedges_[f][i]];
            }
        for (int f : faces)
            for (int e : fedges_[f])
                if (count_[e] == 4) crossing_edges_.push_back(e);
        std::sort(crossing_edges_.begin(), crossing_edges_.end());
        crossing_edges_.erase(std::unique(crossing_edges_.begin(), crossing_edges_.end()), crossing_edges_.end());
    }

    /// 1. Orient: plus[f] = the hex on the sheet's second side. Across an
    /// edge with two sheet faces the side continues into the other face;
    /// across a crossing edge into the opposite face (the same layer).
    std::string orient() {
        plus_.assign(t_.faces.size(), -1);
        for (int f0 : faces_) {
            if (plus_[f0] >= 0) continue;
            plus_[f0] = t_.faces[f0].hexes[1];
            std::deque<int> q{f0};
            while (!q.empty()) {
                const int f = q.front();
                q.pop_front();
                for (int e : fedges_[f]) {
                    if (count_[e] != 2 && count_[e] != 4) continue;
                    // Around e from f's second side to the layer's next face.
                    int g = -1, gp = -1, met = 0;
                    for (auto [hex, next] : t_.walk_around(e, f, plus_[f])) {
                        if (next < 0) break;
                        if (in_[next] && ++met == count_[e] / 2) {
                            g = next, gp = hex;
                            break;
                        }
                        if (t_.faces[next].boundary()) return "the sheet's sides at edge " + edge_name(t_, e) + " are not separated";
                    }
                    if (g < 0 || g == f) return "the hexes around edge " + edge_name(t_, e) + " do not close";
                    if (plus_[g] < 0) {
                        plus_[g] = gp;
                        q.push_back(g);
                    } else if (plus_[g] != gp) {
                        if (crossing_edges_.empty()) return "the sheet is one-sided (not orientable) at edge " + edge_name(t_, e);
                        oriented_ = false;
                    }
                }
            }
        }
        return {};
    }

    /// 2. The regions at every sheet vertex: its hexes, connected through
    /// faces at the vertex that are not in the sheet; each region's copy.
    std::string cut_regions() {
        for (int f : faces_)
            for (int v : t_.faces[f].v) sheet_vertices_.push_back(v);
        std::sort(sheet_vertices_.begin(), sheet_vertices_.end());
        sheet_vertices_.erase(std::unique(sheet_vertices_.begin(), sheet_vertices_.end()), sheet_vertices_.end());
        ns_ = static_cast<int>(sheet_vertices_.size());
        region_.resize(ns_);
        copy_id_.resize(ns_);
        for (int i = 0; i < ns_; ++i) {
            const int v = sheet_vertices_[i];
            std::map<int, int> reg;  // hex -> region
            const int regions = regions_at(t_, in_, v, reg);
            region_[i].assign(reg.begin(), reg.end());
            // The first sheet face's first side keeps v, its second side gets
            // the copy nv + i, further regions the copies after all those.
            int keep = -1, second = -1;
            std::vector<char> met(regions, 0);
            for (int f : t_.vertex_faces[v]) {
                if (!in_[f]) continue;
                const int a = reg[first_side(f)], b = reg[second_side(f)];
                if (a == b) return "the sheet does not separate the hexes at vertex " + std::to_string(v);
                if (keep < 0) keep = a, second = b;
                if (regions == 2 && a != keep) return "the sheet does not separate the hexes at vertex " + std::to_string(v);
                met[a] = met[b] = 1;
            }
            if (std::count(met.begin(), met.end(), 0)) return "the hexes at vertex " + std::to_string(v) + " are not all reached from the sheet";
            copy_id_[i].assign(regions, -1);
            copy_id_[i][keep] = v;
            copy_id_[i][second] = nv_ + i;
            for (int& c : copy_id_[i])
                if (c < 0) c = nv_ + ns_ + extra_++;
        }
        return {};
    }

    /// 3. The copies in the old hexes, and a new hex on every sheet face.
    void build_sheet_hexes() {
        out_ = m_;
        out_.points.resize(nv_ + ns_ + extra_);
        for (int i = 0; i < ns_; ++i)
            for (auto [h, reg] : region_[i])
                for (int& x : out_.hexes[h])
                    if (x == sheet_vertices_[i]) x = copy_id_[i][reg];
        for (int f : faces_) {
            const int a = first_side(f), b = second_side(f);
            auto q = t_.faces[f].v;                                  // outward for hexes[0]
            if (t_.faces[f].hexes[0] != a) std::swap(q[1], q[3]);    // outward for the first side's hex
            out_.hexes.push_back({copy_of(q[0], a), copy_of(q[1], a), copy_of(q[2], a), copy_of(q[3], a), copy_of(q[0], b), copy_of(q[1], b),
                                  copy_of(q[2], b), copy_of(q[3], b)});
        }
        sheet_hexes_end_ = out_.hexes.size();
    }

    /// 3b. Along each crossing edge: a hex on the copies of its ends in its
    /// four sectors.
    std::string build_crossing_hexes() {
        for (int e : crossing_edges_) {
            const auto& at = t_.edges[e].faces;
            const int f0 = *std::find_if(at.begin(), at.end(), [&](int f) { return in_[f] != 0; });
            std::vector<int> sector{t_.faces[f0].hexes[0]};  // a hex of each sector, in order around e
            for (auto [hex, next] : t_.walk_around(e, f0, t_.faces[f0].hexes[0]))
                if (next >= 0 && next != f0 && in_[next]) sector.push_back(t_.other_hex(next, hex));
            if (sector.size() != 4) return "the hexes around crossing edge " + edge_name(t_, e) + " do not close";
            std::array<int, 4> u, w;
            for (int k = 0; k < 4; ++k) u[k] = copy_of(t_.edges[e].a, sector[k]), w[k] = copy_of(t_.edges[e].b, sector[k]);
            for (const auto& x : {u, w}) {
                auto y = x;
                std::sort(y.begin(), y.end());
                if (std::adjacent_find(y.begin(), y.end()) != y.end()) return "the sheet touches itself at edge " + edge_name(t_, e) + " without crossing there";
            }
            out_.hexes.push_back({u[0], u[1], u[2], u[3], w[0], w[1], w[2], w[3]});
            square_at_[t_.edges[e].a].push_back(u);
            square_at_[t_.edges[e].b].push_back(w);
            ++crossing_hexes;
        }
        return {};
    }

    /// 3c. At each triple point (three layers, six crossing edges): the cube
    /// of its eight copies, bottom the square around one crossing edge, each
    /// corner's top the one neighbour it has outside that square.
    std::string build_triple_hexes() {
        for (auto& [v, squares] : square_at_) {
            if (squares.size() != 6) continue;
            std::map<int, std::vector<int>> next_to;
            for (const auto& sq : squares)
                for (int k = 0; k < 4; ++k) {
                    next_to[sq[k]].push_back(sq[(k + 1) % 4]);
                    next_to[sq[(k + 1) % 4]].push_back(sq[k]);
                }
            const auto& bottom = squares[0];
            std::array<int, 8> cube{bottom[0], bottom[1], bottom[2], bottom[3], -1, -1, -1, -1};
            for (int k = 0; k < 4; ++k)
                for (int x : next_to[bottom[k]])
                    if (std::find(bottom.begin(), bottom.end(), x) == bottom.end()) {
                        if (cube[4 + k] >= 0 && cube[4 + k] != x) cube[4 + k] = -2;
                        else if (cube[4 + k] == -1) cube[4 + k] = x;
                    }
            auto sorted = cube;
            std::sort(sorted.begin(), sorted.end());
            if (next_to.size() != 8 || sorted[0] < 0 || std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
                return "the sheet meets vertex " + std::to_string(v) + " three times without its three layers crossing there";
            out_.hexes.push_back(cube);
            ++triple_hexes;
        }
        return {};
    }

    /// 3d. Orient each hex along a crossing edge or at a triple point like
    /// its neighbours: a face shared by two hexes is listed oppositely in
    /// them.
    std::string orient_crossing_hexes() {
        if (out_.hexes.size() == sheet_hexes_end_) return {};
        std::map<std::array<int, 4>, std::array<int, 4>> outward;  // a new hex's face (sorted) -> as it lists it
        auto faces_of = [&](size_t h) {
            std::array<std::array<int, 4>, 6> fs;
            for (int lf = 0; lf < 6; ++lf)
                for (int k = 0; k < 4; ++k) fs[lf][k] = out_.hexes[h][kHexFace[lf][k]];
            return fs;
        };
        auto key = [](std::array<int, 4> q) {
            std::sort(q.begin(), q.end());
            return q;
        };
        for (size_t h = m_.hexes.size(); h < sheet_hexes_end_; ++h)
            for (const auto& q : faces_of(h)) outward[key(q)] = q;
        for (size_t h = sheet_hexes_end_; h < out_.hexes.size(); ++h) {
            int verdict = 0;  // +1 as it is, -1 mirrored
            for (const auto& q : faces_of(h)) {
                auto it = outward.find(key(q));
                if (it == outward.end()) continue;
                const auto& o = it->second;
                const int at = static_cast<int>(std::find(o.begin(), o.end(), q[0]) - o.begin());
                verdict = o[(at + 1) % 4] == q[1] ? -1 : 1;  // listed the same way: mirrored
                break;
            }
            if (verdict == 0) return "a hex along the sheet's crossings has no neighbour to orient it by";
            auto& x = out_.hexes[h];
            if (verdict < 0) x = {x[4], x[5], x[6], x[7], x[0], x[1], x[2], x[3]};
            for (const auto& q : faces_of(h)) outward[key(q)] = q;
        }
        return {};
    }

    /// 4. A sheet that crosses itself: check what the construction gives
    /// (a plain sheet's pillowing is valid by construction).
    std::string check_crossings() const {
        if (crossing_edges_.empty() && extra_ == 0) return {};
        for (size_t h = m_.hexes.size(); h < out_.hexes.size(); ++h) {
            auto x = out_.hexes[h];
            std::sort(x.begin(), x.end());
            if (std::adjacent_find(x.begin(), x.end()) != x.end()) return "a new hex repeats a corner (new hex " + std::to_string(h) + ")";
        }
        HexTopology ot;
        try {
            ot = hex_topology(out_);
        } catch (const InputError& e) {
            return std::string("the inflated hexes do not form a mesh: ") + e.what();
        }
        std::vector<int> check;  // the vertices of the new hexes
        for (size_t h = m_.hexes.size(); h < out_.hexes.size(); ++h) check.insert(check.end(), out_.hexes[h].begin(), out_.hexes[h].end());
        std::sort(check.begin(), check.end());
        check.erase(std::unique(check.begin(), check.end()), check.end());
        const SingularGraph g = singular_graph(out_);
        for (int x : check) {
            if (!ot.boundary_vertex[x]) {
                try {
                    vertex_link(out_, g, x);
                } catch (const InputError& e) {
                    return std::string("the inflated hexes do not close around a vertex: ") + e.what();
                }
                continue;
            }
            if (std::string why = boundary_disk(ot, x); !why.empty()) return why;
        }
        return {};
    }

    /// 5. Keeping the shape: the new hexes' boundary faces take their
    /// neighbours' patches, and each boundary vertex gets the constraint it
    /// is held to (boundary_features.h).
    void constrain_boundary() {
        if (!features_) return;
        if (m_.face_patch.size() != m_.hexes.size()) throw InputError("inflate_sheet: the mesh's boundary faces carry no patch labels");
        const HexTopology ot = hex_topology(out_);
        inherit_face_patches(out_, ot, nv_, static_cast<int>(m_.hexes.size()));
        // Creases and corners are recognised where each copy came from.
        std::vector<vec3::V3> from = out_.points;
        for (int i = 0; i < ns_; ++i)
            for (int x : copy_id_[i]) from[x] = m_.points[sheet_vertices_[i]];
        std::vector<std::vector<int>> patches_at;
        constraint_ = features_->constraints(out_, ot, &from, &patches_at);
        // Where the sheet meets the boundary along a crease, only the first
        // side's vertex stays on it (as a curve's strip takes the first
        // side's patch): the other copies keep to the surface.
        for (int f : faces_)
            for (int k = 0; k < 4; ++k) {
                const int e = fedges_[f][k];
                if (!t_.edges[e].boundary) continue;
                const auto& a = m_.points[t_.edges[e].a];
                const auto& b = m_.points[t_.edges[e].b];
                const vec3::V3 mid{(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2};
                for (int end : {t_.edges[e].a, t_.edges[e].b})
                    for (int x : copy_id_[sheet_index(end)]) {
                        auto& c = constraint_[x];
                        if (x != end && c.kind == VertexConstraint::Kind::curve && c.a == c.b && features_->on_crease(c.a, mid))
                            c.kind = VertexConstraint::Kind::surface, c.b = -1;
                    }
            }
        patches_at_ = std::move(patches_at);
    }

    /// 6. Positions: each copy moves 0.3 of the way towards the centroid of
    /// its region's hexes (keeping the shape, a boundary copy instead along
    /// its region's boundary, 6a, then onto its constraint); where
    /// that inverts a hex, the vertices of the touched hexes (the sheet's
    /// vertices, their copies and their neighbours; corners stay) are
    /// untangled, each judged by all of its hexes: the vertex search, then,
    /// with `minimise`, the elliptic untangler. Where that fails, up to
    /// `rings` - 1 further rings of interior vertices (those of the hexes
    /// judged so far) may move too. Returns whether every judged hex is valid.
    bool place(bool minimise, int rings) {
        std::vector<int> touched;
        std::vector<std::vector<vec3::V3>> towards(ns_);  // per sheet vertex and region: the centroid of its hexes
        for (int i = 0; i < ns_; ++i) {
            const int regions = static_cast<int>(copy_id_[i].size());
            std::vector<vec3::V3> c(regions, {0, 0, 0});
            std::vector<int> k(regions, 0);
            for (auto [h, reg] : region_[i]) {
                c[reg] = vec3::add(c[reg], centroid(m_, h));
                ++k[reg];
                touched.push_back(h);
            }
            for (int reg = 0; reg < regions; ++reg)
                for (double& x : c[reg]) x /= k[reg];
            towards[i] = std::move(c);
        }
        for (size_t h = m_.hexes.size(); h < out_.hexes.size(); ++h) touched.push_back(static_cast<int>(h));
        std::sort(touched.begin(), touched.end());
        touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
        std::vector<int> movable;
        for (int h : touched)
            for (int x : out_.hexes[h])
                if (!pinned(x)) movable.push_back(x);
        std::vector<std::vector<int>> at;  // at[i]: the hexes at movable[i]
        std::vector<int> judged;           // every hex at a movable vertex
        auto index_movable = [&] {
            std::sort(movable.begin(), movable.end());
            movable.erase(std::unique(movable.begin(), movable.end()), movable.end());
            at.assign(movable.size(), {});
            for (size_t h = 0; h < out_.hexes.size(); ++h)
                for (int x : out_.hexes[h])
                    if (auto it = std::lower_bound(movable.begin(), movable.end(), x); it != movable.end() && *it == x)
                        at[it - movable.begin()].push_back(static_cast<int>(h));
            judged.clear();
            for (auto& a : at) judged.insert(judged.end(), a.begin(), a.end());
            std::sort(judged.begin(), judged.end());
            judged.erase(std::unique(judged.begin(), judged.end()), judged.end());
        };
        index_movable();
        double scale = 0;  // the mean edge length at the sheet, for the search's steps
        for (int f : faces_)
            for (int k = 0; k < 4; ++k)
                scale += std::sqrt(vec3::dot(vec3::sub(m_.points[t_.faces[f].v[k]], m_.points[t_.faces[f].v[(k + 1) % 4]]),
                                             vec3::sub(m_.points[t_.faces[f].v[k]], m_.points[t_.faces[f].v[(k + 1) % 4]])));
        scale /= 4.0 * faces_.size();
        for (int i = 0; i < ns_; ++i) {
            const auto& p = m_.points[sheet_vertices_[i]];
            for (size_t reg = 0; reg < copy_id_[i].size(); ++reg)
                out_.points[copy_id_[i][reg]] = vec3::add(p, vec3::scale(vec3::sub(towards[i][reg], p), kOffset));
        }
        VertexSearchOptions search;
        UntangleOptions untangling;
        if (features_) {
            // Two copies cannot both keep a corner: the first side's vertex
            // keeps it, the others leave along a curve (or onto a patch).
            for (int i = 0; i < ns_; ++i)
                for (int x : copy_id_[i])
                    if (x != sheet_vertices_[i] && pinned(x)) {
                        bool shared = false;
                        for (int y : copy_id_[i]) shared = shared || (y != x && pinned(y) && constraint_[y].at == constraint_[x].at);
                        if (shared) {
                            constraint_[x] = features_->off_corner(patches_at_[x], out_.points[x]);
                            movable.push_back(x);
                        }
                    }
            index_movable();
            slide_boundary_copies();
            for (int i = 0; i < ns_; ++i)
                for (int x : copy_id_[i])
                    if (constrained(x)) out_.points[x] = features_->project(constraint_[x], out_.points[x]);
            search.constrain = [&](int x, const vec3::V3& p) { return features_->project(constraint_[x], p); };
            untangling.constrain = search.constrain;
            untangling.constrained = [&](int x) { return constrained(x); };
        }
        auto minimised = [&] { return untangle(out_, movable, judged, untangling).ok; };
        bool placed = min_scaled_jacobian(out_, judged) > 0 || search_vertices(out_, movable, at, judged, scale, search) || (minimise && minimised());
        for (int ring = 1; !placed && ring < rings; ++ring) {
            const size_t before = movable.size();
            for (int h : judged)
                for (int x : out_.hexes[h])
                    if ((x >= nv_ || !t_.boundary_vertex[x]) && !pinned(x)) movable.push_back(x);
            index_movable();
            if (movable.size() == before) break;  // nothing more may move
            placed = search_vertices(out_, movable, at, judged, scale, search) || (minimise && minimised());
            rings_used = ring + 1;
        }
        if (!placed) {
            int worst = -1;
            double q = 2;
            for (int h : judged)
                if (double x = min_scaled_jacobian(out_, {h}); x < q) q = x, worst = h;
            char buf[64];
            std::snprintf(buf, sizeof buf, "%.3f", q);
            placement_failure = "the copies cannot be placed without inverting a hex (after untangling, hex " + std::to_string(worst) +
                                (worst >= static_cast<int>(m_.hexes.size()) ? " (new)" : "") + " has scaled Jacobian " + buf + ")";
        }
        return placed;
    }

    /// 6a. Keeping the shape. The region's centroid, projected onto a curve
    /// or a patch, can land on the other side of the sheet or back on the
    /// sheet vertex itself (where a curve crossing the sheet bends, or
    /// ends): two corners of a new hex then coincide and no search
    /// unflattens it (bone, knob: "scaled Jacobian -0.000"). There a
    /// boundary copy slides along the boundary of its own region instead:
    /// kOffset of the way towards the mean of its boundary neighbours off
    /// the sheet (on a curve, of those along the same curve), projected.
    /// A copy on a curve with no edge of it in its region (the curve runs
    /// along the sheet, or ends at it) leaves the curve for its patch while
    /// another copy keeps the curve (the first side's vertex, where none
    /// has an edge of it).
    void slide_boundary_copies() {
        std::vector<std::vector<int>> around(out_.points.size());  // boundary neighbours of the copies
        std::vector<std::vector<int>> patches(out_.points.size());  // the patches of their boundary faces
        std::vector<char> is_copy(out_.points.size(), 0);
        for (int i = 0; i < ns_; ++i)
            for (int x : copy_id_[i]) is_copy[x] = 1;
        for (size_t h = 0; h < out_.hexes.size(); ++h)
            for (int f = 0; f < 6; ++f) {
                if (out_.face_patch[h][f] < 0) continue;
                for (int k = 0; k < 4; ++k) {
                    const int x = out_.hexes[h][kHexFace[f][k]];
                    if (!is_copy[x]) continue;
                    patches[x].push_back(out_.face_patch[h][f]);
                    for (int y : {out_.hexes[h][kHexFace[f][(k + 1) % 4]], out_.hexes[h][kHexFace[f][(k + 3) % 4]]})
                        if (!is_copy[y]) around[x].push_back(y);
                }
            }
        // Whether the boundary edge from sheet vertex v (at p) to y runs along
        // x's curve: a crease a|a through the edge's midpoint, or a curve
        // a|b to a vertex on both patches.
        auto along_curve = [&](int x, const vec3::V3& p, int y) {
            const auto& c = constraint_[x];
            if (c.a == c.b) return features_->on_crease(c.a, vec3::scale(vec3::add(p, out_.points[y]), 0.5));
            const auto& at = patches_at_[y];
            return std::binary_search(at.begin(), at.end(), c.a) && std::binary_search(at.begin(), at.end(), c.b);
        };
        for (int i = 0; i < ns_; ++i) {
            const auto& p = m_.points[sheet_vertices_[i]];
            std::vector<int> off_curve;  // copies on a curve without an edge of it in their region
            bool curve_kept = false;
            std::vector<std::pair<int, std::vector<int>>> targets;  // copy, the neighbours it slides towards
            for (int x : copy_id_[i]) {
                if (!constrained(x) || pinned(x) || around[x].empty()) continue;
                auto& near = around[x];
                std::sort(near.begin(), near.end());
                near.erase(std::unique(near.begin(), near.end()), near.end());
                std::vector<int> along;
                if (constraint_[x].kind == VertexConstraint::Kind::curve) {
                    for (int y : near)
                        if (along_curve(x, p, y)) along.push_back(y);
                    if (along.empty()) {
                        off_curve.push_back(x);
                    } else {
                        curve_kept = true;
                    }
                }
                targets.emplace_back(x, along.empty() ? near : along);
            }
            // Where no copy has an edge of the curve (it runs along the sheet,
            // or ends at v), the first side's vertex keeps it.
            if (!curve_kept) off_curve.erase(std::remove(off_curve.begin(), off_curve.end(), sheet_vertices_[i]), off_curve.end());
            for (int x : off_curve) {
                auto& at = patches[x];
                std::sort(at.begin(), at.end());
                at.erase(std::unique(at.begin(), at.end()), at.end());
                if (at.size() == 1) constraint_[x] = {VertexConstraint::Kind::surface, at[0], -1, {0, 0, 0}};
            }
            // The slide replaces the centroid's move only where that one is
            // short or goes the other way: elsewhere the boundary keeps closer
            // to the input's vertices (a slide cuts more of its kinks).
            for (auto& [x, to] : targets) {
                vec3::V3 c{0, 0, 0};
                for (int y : to) c = vec3::add(c, out_.points[y]);
                c = vec3::scale(c, 1.0 / to.size());
                const vec3::V3 slide = vec3::sub(features_->project(constraint_[x], vec3::add(p, vec3::scale(vec3::sub(c, p), kOffset))), p);
                const vec3::V3 moved = vec3::sub(features_->project(constraint_[x], out_.points[x]), p);
                if (vec3::dot(moved, slide) < kShortMove * vec3::dot(slide, slide)) out_.points[x] = vec3::add(p, slide);
            }
        }
    }

    /// For each sheet vertex v, its copies (Inflated::copies).
    std::vector<std::pair<int, int>> copies() const {
        std::vector<std::pair<int, int>> c;
        for (int i = 0; i < ns_; ++i) {
            const int v = sheet_vertices_[i];
            c.push_back({v, nv_ + i});
            for (int x : copy_id_[i])
                if (x != v && x != nv_ + i) c.push_back({v, x});
        }
        return c;
    }

    HexMesh& mesh() { return out_; }

    static constexpr double kOffset = 0.3;  // how far a copy moves towards its region's centroid
    static constexpr double kShortMove = 0.25;  // 6a: a boundary copy slides where its move along the slide is shorter than this part of it
    int crossing_hexes = 0, triple_hexes = 0, rings_used = 1;
    std::string placement_failure;

private:
    int first_side(int f) const {
        return oriented_ ? (t_.faces[f].hexes[0] == plus_[f] ? t_.faces[f].hexes[1] : t_.faces[f].hexes[0]) : t_.faces[f].hexes[0];
    }
    int second_side(int f) const { return t_.other_hex(f, first_side(f)); }
    int sheet_index(int v) const {
        return static_cast<int>(std::lower_bound(sheet_vertices_.begin(), sheet_vertices_.end(), v) - sheet_vertices_.begin());
    }
    int region_of(int i, int h) const { return std::lower_bound(region_[i].begin(), region_[i].end(), std::pair(h, -1))->second; }
    int copy_of(int v, int h) const {
        const int i = sheet_index(v);
        return copy_id_[i][region_of(i, h)];
    }
    bool constrained(int x) const { return features_ && constraint_[x].kind != VertexConstraint::Kind::free; }
    bool pinned(int x) const { return features_ && constraint_[x].kind == VertexConstraint::Kind::corner; }

    /// The boundary faces at boundary vertex x of ot form one disk: each
    /// boundary edge at x is on two of them, and they are connected through
    /// those edges. Returns why not, or empty.
    static std::string boundary_disk(const HexTopology& ot, int x) {
        std::vector<std::array<int, 2>> joins;  // the two boundary faces of each boundary edge at x
        std::vector<int> bf;
        for (int e : ot.vertex_edges[x]) {
            if (!ot.edges[e].boundary) continue;
            std::vector<int> two;
            for (int f : ot.edges[e].faces)
                if (ot.faces[f].boundary()) two.push_back(f);
            if (two.size() != 2) return "the inflated boundary is not a surface at edge " + edge_name(ot, e);
            joins.push_back({two[0], two[1]});
            bf.insert(bf.end(), two.begin(), two.end());
        }
        std::sort(bf.begin(), bf.end());
        bf.erase(std::unique(bf.begin(), bf.end()), bf.end());
        std::vector<int> reached{bf[0]};
        for (size_t k = 0; k < reached.size(); ++k)
            for (auto [a, b] : joins)
                if (const int o = a == reached[k] ? b : b == reached[k] ? a : -1; o >= 0 && std::find(reached.begin(), reached.end(), o) == reached.end())
                    reached.push_back(o);
        if (reached.size() != bf.size()) return "the inflated boundary pinches at vertex " + std::to_string(x) + " (its boundary faces do not form one disk)";
        return {};
    }

    const HexMesh& m_;
    const HexTopology& t_;
    const std::vector<int>& faces_;
    const BoundaryFeatures* features_;
    const int nv_;
    std::vector<char> in_;                       // by face: in the sheet
    std::vector<int> count_;                     // by edge: the sheet's faces at it
    std::vector<std::array<int, 4>> fedges_;     // by sheet face: its edges
    std::vector<int> crossing_edges_;            // four sheet faces: the sheet crosses itself there
    std::vector<int> plus_;                      // by sheet face: the hex on its second side
    bool oriented_ = true;                       // false: a one-sided sheet that crosses itself (sides from the faces' own order)
    std::vector<int> sheet_vertices_;            // sorted
    int ns_ = 0;
    std::vector<std::vector<std::pair<int, int>>> region_;  // per sheet vertex: (hex, region), by hex
    std::vector<std::vector<int>> copy_id_;                 // per sheet vertex and region: the vertex standing for it
    int extra_ = 0;                              // copies beyond the second side's
    HexMesh out_;
    size_t sheet_hexes_end_ = 0;
    std::map<int, std::vector<std::array<int, 4>>> square_at_;  // sheet vertex -> the squares of its copies around its crossing edges
    std::vector<VertexConstraint> constraint_;   // with features: each vertex's
    std::vector<std::vector<int>> patches_at_;   // with features: each vertex's patches
};

}  // namespace

Inflated inflate_sheet(const HexMesh& m, const HexTopology& t, const std::vector<int>& faces, bool minimise, int rings,
                       const BoundaryFeatures* features, const PlacementGate& place_if) {
    if (rings < 1 || rings > 16) throw InputError("inflate_sheet: rings = " + std::to_string(rings) + " (1..16)");
    Inflated r;
    Inflation inf(m, t, faces, features);
    std::string why = inf.orient();
    if (why.empty()) why = inf.cut_regions();
    if (why.empty()) {
        inf.build_sheet_hexes();
        why = inf.build_crossing_hexes();
    }
    if (why.empty()) why = inf.build_triple_hexes();
    if (why.empty()) why = inf.orient_crossing_hexes();
    if (why.empty()) why = inf.check_crossings();
    r.crossing_hexes = inf.crossing_hexes;
    r.triple_hexes = inf.triple_hexes;
    if (!why.empty()) {
        r.failure = why;
        return r;
    }
    r.copies = inf.copies();
    // Until they are placed, the copies stand where their vertices do.
    for (auto [v, c] : r.copies) inf.mesh().points[c] = m.points[v];
    if (place_if && !place_if(inf.mesh(), r.copies)) {
        r.gated = true;
        r.failure = "not placed (its connectivity was not wanted)";
        r.mesh = std::move(inf.mesh());
        return r;
    }
    inf.constrain_boundary();
    r.ok = inf.place(minimise, rings);
    r.unplaced = !r.ok;  // the connectivity is valid: a caller may place it otherwise
    r.failure = inf.placement_failure;
    r.offset = Inflation::kOffset;
    r.rings = inf.rings_used;
    r.copies = inf.copies();
    r.mesh = std::move(inf.mesh());
    return r;
}

}  // namespace hexnode
