#include "decomposition.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iterator>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <stdexcept>
#include <tuple>
#include <unordered_map>

#include "base_complex.h"
#include "boundary_features.h"
#include "boundary_surface.h"
#include "canonical.h"
#include "certificate_db.h"
#include "cycles.h"
#include "error.h"
#include "hex_topology.h"
#include "mesh_optimizer.h"
#include "mesh_quality.h"
#include "minimal_tree.h"
#include "recipe_tree.h"
#include "shape_comparison.h"
#include "shape_optimizer.h"
#include "sheet.h"
#include "signature.h"
#include "singular_graph.h"
#include "split.h"
#include "untangler.h"

namespace hexnode {

namespace {

constexpr long kUnknownCost = 1000;  // a type no decomposition was found for
/// A closure variant's random tie-break: costs are whole splits, so noise
/// below 1 reorders only closures of equal cost.
constexpr double kTieBreakNoise = 0.9;
/// other_candidates: the simple cycles listed before ranking (the
/// icosahedron's run to many thousands), and how many of the shortest
/// shrinking ones per candidate asked for are split and costed.
constexpr size_t kMaxCyclesListed = 20000;
constexpr size_t kCostedPerCandidate = 4;
/// The passes over the candidates of a step: 0 every candidate, 1 those
/// whose sheet did not grow, again with backtracking, 2 with crossing sheets.
constexpr int kPasses = 3;

/// Splits a type's decomposition needs, by key: the database's stored tree,
/// else quick_tree's; 0 for leaves.
class Costs {
public:
    explicit Costs(CertificateDb* db) : db_(db) {}
    long of(const Triangulation& t, const std::string& key) {
        auto it = cache_.find(key);
        if (it != cache_.end()) return it->second;
        long c = -1;
        if (db_)
            if (auto row = db_->type(key); row && row->status != TypeStatus::open) c = row->tree_size;
        if (c < 0) {
            if (is_leaf(t)) {
                c = 0;
            } else {
                auto q = quick_tree(t);
                c = q.found ? q.cost : kUnknownCost;
            }
        }
        return cache_[key] = c;
    }

private:
    CertificateDb* db_;
    std::map<std::string, long> cache_;
};

struct Node {
    int v = -1;
    Triangulation t;          // T(v), link labels
    std::vector<int> ends;    // link vertex -> the mesh vertex at the other end of its edge
    std::string key, signature;
    long cost = 0;
};

struct Scan {
    std::vector<Node> nodes;
    long potential = 0;
    /// The potential's second component: the nodes' (splits, link size)
    /// pairs, largest first, compared as multisets (Dershowitz-Manna; for a
    /// total order that is the lexicographic order of the sorted sequences).
    std::vector<std::pair<long, int>> multiset;
    /// Lower than b: the sum of splits, then the multiset. Well-founded (a
    /// lexicographic product of well-founded orders), so the loop ends.
    bool lower_than(const Scan& b) const {
        if (potential != b.potential) return potential < b.potential;
        return std::lexicographical_compare(multiset.begin(), multiset.end(), b.multiset.begin(), b.multiset.end());
    }
    std::string invalid;  // the first interior vertex whose link is not a sphere
};

/// Nodes, their types and costs; with check, every interior vertex's link
/// must be a sphere (else `invalid` says where).
/// The first interior vertex whose link is not a sphere, as the link's
/// error says, or empty.
std::string invalid_vertex(const HexMesh& m, const SingularGraph& g) {
    for (int v = 0; v < static_cast<int>(m.points.size()); ++v) {
        if (g.boundary_vertex[v] || g.vertex_hexes[v].empty()) continue;
        try {
            vertex_link(m, g, v);
        } catch (const InputError& e) {
            return e.what();
        }
    }
    return {};
}

Scan scan(const HexMesh& m, Costs& costs, bool check) {
    Scan s;
    auto g = singular_graph(m);
    if (check && !(s.invalid = invalid_vertex(m, g)).empty()) return s;
    for (int v : g.nodes) {
        Node n;
        n.v = v;
        n.t = vertex_link(m, g, v, &n.ends);
        n.key = canonical_key(n.t);
        n.signature = signature_of(n.t).str();
        n.cost = costs.of(n.t, n.key);
        s.potential += n.cost;
        s.multiset.emplace_back(n.cost, n.t.n());
        s.nodes.push_back(std::move(n));
    }
    std::sort(s.multiset.rbegin(), s.multiset.rend());
    return s;
}

/// The scan of `after`, an inflation of the mesh scanned as `before` whose
/// topology is `t`, found from the links of the vertices the inflation
/// changed: the sheet's vertices and their copies (`copies`, as
/// Inflated::copies). Every other vertex keeps its hexes, renamed at most
/// (the hexes around an edge from a vertex off the sheet lie in one region
/// of its sheet end, so they take the same copy), and so its link. Gives
/// `invalid`, `potential` and `multiset` (one entry per node), not
/// `nodes`. Cost: the hexes at the sheet, not the mesh.
Scan rescan_changed(const HexMesh& after, const HexTopology& t, const std::vector<std::pair<int, int>>& copies, const Scan& before,
                    Costs& costs) {
    std::vector<int> changed, sheet;
    for (auto [v, c] : copies) changed.push_back(v), changed.push_back(c), sheet.push_back(v);
    std::sort(changed.begin(), changed.end());
    changed.erase(std::unique(changed.begin(), changed.end()), changed.end());
    std::sort(sheet.begin(), sheet.end());
    sheet.erase(std::unique(sheet.begin(), sheet.end()), sheet.end());
    auto index = [&](int x) {
        auto it = std::lower_bound(changed.begin(), changed.end(), x);
        return it != changed.end() && *it == x ? static_cast<int>(it - changed.begin()) : -1;
    };
    // The hexes at each changed vertex: among the old hexes at the sheet's
    // vertices and the new hexes.
    std::vector<int> hexes;
    for (int v : sheet) hexes.insert(hexes.end(), t.vertex_hexes[v].begin(), t.vertex_hexes[v].end());
    for (size_t h = t.hex_faces.size(); h < after.hexes.size(); ++h) hexes.push_back(static_cast<int>(h));
    std::sort(hexes.begin(), hexes.end());
    hexes.erase(std::unique(hexes.begin(), hexes.end()), hexes.end());
    std::vector<std::vector<int>> at(changed.size());
    for (int h : hexes)
        for (int x : after.hexes[h])
            if (int i = index(x); i >= 0) at[i].push_back(h);
    Scan s;
    s.potential = before.potential;
    std::vector<std::pair<long, int>> removed, added;
    for (const Node& n : before.nodes)
        if (std::binary_search(sheet.begin(), sheet.end(), n.v)) s.potential -= n.cost, removed.emplace_back(n.cost, n.t.n());
    for (size_t i = 0; i < changed.size(); ++i) {
        // Interior: every face at the vertex is in two of its hexes.
        std::map<std::array<int, 4>, int> faces;
        for (int h : at[i])
            for (const auto& f : kHexFace) {
                std::array<int, 4> q{after.hexes[h][f[0]], after.hexes[h][f[1]], after.hexes[h][f[2]], after.hexes[h][f[3]]};
                if (std::find(q.begin(), q.end(), changed[i]) == q.end()) continue;
                std::sort(q.begin(), q.end());
                ++faces[q];
            }
        bool interior = !at[i].empty();
        for (auto& [q, k] : faces) interior = interior && k == 2;
        if (!interior) continue;
        Triangulation link;
        try {
            link = vertex_link(after, at[i], changed[i]);
        } catch (const InputError& e) {
            s.invalid = e.what();
            return s;
        }
        if (classify(link).kind != TypeClass::node) continue;
        const long cost = costs.of(link, canonical_key(link));
        s.potential += cost;
        added.emplace_back(cost, link.n());
    }
    // The multiset: before's, less the removed nodes', with the added ones.
    std::sort(removed.rbegin(), removed.rend());
    std::sort(added.rbegin(), added.rend());
    std::vector<std::pair<long, int>> kept;
    std::set_difference(before.multiset.begin(), before.multiset.end(), removed.begin(), removed.end(), std::back_inserter(kept),
                        std::greater<>());
    std::merge(kept.begin(), kept.end(), added.begin(), added.end(), std::back_inserter(s.multiset), std::greater<>());
    return s;
}

/// What vertex v of m is: a signature for a node, "curve(k)", "regular",
/// or "boundary".
std::string vertex_type(const HexMesh& m, const SingularGraph& g, int v) {
    if (g.boundary_vertex[v]) return "boundary";
    auto c = classify(vertex_link(m, g, v));
    if (c.kind == TypeClass::node) return signature_of(vertex_link(m, g, v)).str();
    return c.str();
}

struct Candidate {
    std::vector<int> cycle;  // in T(v)'s labels
    std::string split, source;
};

/// The recipe's first split of the node's type.
std::vector<Candidate> recipe_candidate(const Node& n, CertificateDb* db) {
    auto tree = recipe_tree(db, n.t);
    if (!tree.found() || tree.nodes[0].is_leaf()) return {};
    const auto cf = canonical_form(n.t);
    std::vector<int> inv(n.t.n());
    for (int x = 0; x < n.t.n(); ++x) inv[cf.canon[x]] = x;
    Candidate c;
    for (int x : tree.nodes[0].cycle) c.cycle.push_back(inv[x]);
    c.split = tree.lines().front();
    c.source = tree.source.rfind("database", 0) == 0 ? "recipe (database)" : "recipe (on the fly)";
    return {c};
}

/// Every other simple cycle of the node's link (vertex links excluded), the
/// cheapest children first (then shrinking ones, then shorter cycles), at
/// most `limit`. Costs are exact only for the kCostedPerCandidate x limit most promising
/// cycles by a cheap order (shrinking first, then shorter: smaller
/// children, as |T1| + |T2| = n + k + 2): a child beyond the database costs
/// a search, and the icosahedron has thousands of cycles (ranking all of
/// them took minutes).
std::vector<Candidate> other_candidates(const Node& n, Costs& costs, const std::vector<int>& skip, int limit) {
    struct Cycle {
        int shrinking;  // 0 when both children are smaller
        int k;
        std::vector<int> cycle;
    };
    std::vector<Cycle> all;
    const auto skip_normal = skip.empty() ? std::vector<int>{} : normal_cycle(skip);
    for_each_simple_cycle(n.t, 3, n.t.n(), [&](const std::vector<int>& cycle) {
        if (is_vertex_link(n.t, cycle) || (!skip_normal.empty() && normal_cycle(cycle) == skip_normal)) return true;
        all.push_back({is_shrinking(n.t, cycle) ? 0 : 1, static_cast<int>(cycle.size()), cycle});
        return all.size() < kMaxCyclesListed;
    });
    std::stable_sort(all.begin(), all.end(), [](const Cycle& a, const Cycle& b) { return std::tie(a.shrinking, a.k) < std::tie(b.shrinking, b.k); });
    if (all.size() > kCostedPerCandidate * static_cast<size_t>(limit)) all.resize(kCostedPerCandidate * static_cast<size_t>(limit));
    std::vector<std::tuple<long, int, int, Candidate>> ranked;
    for (auto& x : all) {
        auto r = split(n.t, x.cycle);
        const std::string k1 = canonical_key(r.t1), k2 = canonical_key(r.t2);
        const long cost = 1 + costs.of(r.t1, k1) + costs.of(r.t2, k2);
        Candidate c;
        c.cycle = x.cycle;
        c.split = n.signature + " = " + signature_of(r.t1).str() + " +" + std::to_string(r.k) + " " + signature_of(r.t2).str();
        c.source = "other split";
        ranked.emplace_back(cost, x.shrinking, r.k, std::move(c));
    }
    std::stable_sort(ranked.begin(), ranked.end(),
                     [](const auto& a, const auto& b) { return std::tie(std::get<0>(a), std::get<1>(a), std::get<2>(a)) < std::tie(std::get<0>(b), std::get<1>(b), std::get<2>(b)); });
    std::vector<Candidate> out;
    for (auto& r : ranked) {
        if (static_cast<int>(out.size()) >= limit) break;
        out.push_back(std::move(std::get<3>(r)));
    }
    return out;
}

/// The partial sheet of a cycle of T(v): the faces at v between the mesh
/// edges of consecutive cycle vertices.
std::vector<int> seed_faces(const HexTopology& t, const Node& n, const std::vector<int>& cycle) {
    std::vector<int> faces;
    for (size_t i = 0; i < cycle.size(); ++i) {
        const int f = t.face_at(n.v, n.ends[cycle[i]], n.ends[cycle[(i + 1) % cycle.size()]]);
        if (f < 0) throw std::logic_error("decompose: a link edge of vertex " + std::to_string(n.v) + " has no face");
        faces.push_back(f);
    }
    return faces;
}

}  // namespace

NodePotential node_potential(const HexMesh& m, CertificateDb* db) {
    Costs costs(db);
    auto s = scan(m, costs, false);
    return {static_cast<long>(s.nodes.size()), s.potential};
}

namespace {

DecomposeResult search(const HexMesh& input, CertificateDb* db, const DecomposeOptions& o, const BoundaryFeatures* features);

/// What the pipeline's stage `name` left: m measured against the input.
DecomposeStage measure(const std::string& name, const HexMesh& input, const HexMesh& m, CertificateDb* db, double angle, double seconds) {
    DecomposeStage s;
    s.name = name;
    s.nodes = node_potential(m, db).nodes;
    s.hexes = static_cast<long>(m.hexes.size());
    s.inverted = static_cast<long>(inverted_hexes(m).size());
    s.min_sj = min_scaled_jacobian(m);
    const ShapeComparison c = compare_shapes(input, m, angle);
    s.to_input = c.b_to_a, s.from_input = c.a_to_b;
    s.features = c.a_features, s.features_kept = c.a_features_kept;
    s.blocks = base_complex(m, hex_topology(m)).blocks;
    s.seconds = seconds;
    return s;
}

double since(std::chrono::steady_clock::time_point t0) { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); }

}  // namespace

DecomposeResult decompose(const HexMesh& input, CertificateDb* db, const DecomposeOptions& o) {
    if (!(o.feature_angle > 0 && o.feature_angle < 180))
        throw InputError("the feature angle " + std::to_string(o.feature_angle) + " is outside (0, 180) degrees");
    auto t0 = std::chrono::steady_clock::now();
    if (!input.hexes.empty()) {  // the mesh is valid first, then its hexes are judged
        check_faces(input);
        if (const std::string why = invalid_vertex(input, singular_graph(input)); !why.empty()) throw InputError("the input mesh is not valid: " + why);
    }
    std::unique_ptr<BoundaryFeatures> features;
    if (o.keep_shape && !input.hexes.empty()) {
        features = std::make_unique<BoundaryFeatures>(input, o.feature_angle);
    }
    const bool staged = !input.hexes.empty();
    DecomposeResult r;
    if (staged) r.stages.push_back(measure("input", input, input, db, o.feature_angle, since(t0)));
    if (o.resume) {  // a checkpoint: valid, labelled, and not to be untangled again
        check_faces(*o.resume);
        if (const std::string why = invalid_vertex(*o.resume, singular_graph(*o.resume)); !why.empty())
            throw InputError("the checkpoint's mesh is not valid: " + why);
        if (features && o.resume->face_patch.size() != o.resume->hexes.size())
            throw InputError("the checkpoint's mesh carries no boundary patch labels (it was written with the boundary free: resume it with --free-boundary)");
    }
    HexMesh untangled;  // the input untangled, where it had inverted hexes
    if (const std::vector<int> bad = inverted_hexes(input); !o.resume && !bad.empty() && (o.untangle || !o.keep_inverted)) {
        std::string which;
        for (size_t i = 0; i < bad.size() && i < 5; ++i) which += (i ? ", " : "") + std::to_string(bad[i] + input.first_index);
        const std::string what = "the input has " + std::to_string(bad.size()) + " inverted or flat hex" + (bad.size() == 1 ? "" : "es") + " (hex " +
                                 which + (bad.size() > 5 ? ", ..." : "") + ")";
        if (!o.untangle) throw InputError(what + ": untangle it first (decompose --untangle, or hexnode untangle; --keep-inverted decomposes it as it is)");
        t0 = std::chrono::steady_clock::now();
        untangled = input;
        UntangleResult u;
        if (features) {
            features->label(untangled);
            u = untangle_keeping_shape(untangled, *features);
        } else {
            u = untangle_interior(untangled);
        }
        if (!u.ok) throw InputError(what + ", and the untangler could not untangle it (min SJ " + std::to_string(u.before) + " -> " + std::to_string(u.after) + ")");
        untangled.face_patch.clear();
        r.stages.push_back(measure("untangling", input, untangled, db, o.feature_angle, since(t0)));
    }
    const HexMesh& start = o.resume ? *o.resume : untangled.hexes.empty() ? input : untangled;
    t0 = std::chrono::steady_clock::now();
    {
        DecomposeResult found = search(start, db, o, features.get());
        std::swap(found.stages, r.stages);
        r = std::move(found);
    }
    if (staged) r.stages.push_back(measure("inflations", input, r.mesh, db, o.feature_angle, since(t0)));
    if (features && o.optimize && staged && !r.interrupted) {
        t0 = std::chrono::steady_clock::now();
        ShapeOptimizeOptions so;
        if (o.progress) so.progress = o.progress;
        optimize_keeping_shape(r.mesh, *features, so);
        r.stages.push_back(measure("shape optimisation", input, r.mesh, db, o.feature_angle, since(t0)));
    }
    bool moved = false;  // by a relaxation or a relaxed placement (free boundary)
    for (const DecomposeStep& s : r.steps) moved = moved || s.relaxed || s.placed_by_relaxation;
    if (moved && !features) r.boundary_distance = BoundarySurface(input).farthest(r.mesh);
    return r;
}

namespace {

/// The search for inflations that remove every node (decompose's core), as
/// one object: the state of a run, a method per phase of a step and one per
/// dead-end policy, tried in this order when no candidate of a state lowers
/// the potential:
///   restart             start again from the input with the first step's
///                       next candidate (options.restarts);
///   place_by_relaxation optimise the step's candidates that would lower the
///                       potential but could not be placed
///                       (options.relax_placements);
///   relax               optimise the mesh and try the step again
///                       (options.relax);
///   take_escape         take the valid inflation that raised the potential
///                       least (options.escapes);
///   stop                give up, saying why.
class Search {
public:
    Search(const HexMesh& input, CertificateDb* db, const DecomposeOptions& o, const BoundaryFeatures* features)
        : input_(input), db_(db), o_(o), features_(features), costs_(db), rng_(o.seed), restarts_left_(o.restarts), escapes_left_(o.escapes) {
        check_options();
        check_faces(input);
        res_.mesh = input;
        // A resumed mesh keeps the labels its run gave it (DecomposeOptions::resume).
        if (features && res_.mesh.face_patch.size() != res_.mesh.hexes.size()) features->label(res_.mesh);
        cur_ = scan(input, costs_, false);  // decompose checked that every interior vertex's link is a sphere
        res_.nodes_before = static_cast<long>(cur_.nodes.size());
        res_.potential_before = cur_.potential;
    }

    DecomposeResult run() {
        for (;;) {
            remember();
            if (cur_.nodes.empty()) {
                res_.complete = true;
                break;
            }
            if (stopping()) {
                res_.interrupted = true;
                res_.stop_reason = "interrupted after " + std::to_string(res_.steps.size()) + " inflations";
                break;
            }
            if (static_cast<int>(res_.steps.size()) >= o_.max_inflations) {
                res_.stop_reason = "--max-inflations " + std::to_string(o_.max_inflations) + " reached";
                break;
            }
            const bool done = step();
            if (o_.progress)
                o_.progress("decompose: " + std::to_string(res_.steps.size()) + " inflations, " + std::to_string(cur_.nodes.size()) + " nodes left");
            // A stop request ends a step between candidates (and the relaxed
            // placements between two): the top of the loop reports it.
            if (done || stopping() || restart() || place_by_relaxation()) continue;
            if (stopping() || relax() || take_escape()) continue;
            stop();
            break;
        }
        return finish();
    }

private:
    /// The state before a step, kept on the path: its node order and how
    /// many candidates it had used (the one taken included); a restart
    /// resumes the first step at the next one.
    struct Saved {
        HexMesh mesh;
        Scan scan;
        std::vector<int> order;
        long resume = 0;
    };
    /// A candidate's inflation kept for a dead end: an escape (valid, but
    /// not lowering the potential) or an unplaced one (lowering it, but
    /// with a hex inverted).
    struct Kept {
        DecomposeStep step;
        HexMesh mesh;
        Scan scan;
    };

    void check_options() const {
        const DecomposeOptions& o = o_;
        kDecomposeMaxInflations.check(o.max_inflations);
        kDecomposeMaxCandidates.check(o.max_candidates);
        kDecomposeVariants.check(o.variants);
        kDecomposeBacktracks.check(o.backtracks);
        kDecomposeRestarts.check(o.restarts);
        kDecomposeEscapes.check(o.escapes);
        kDecomposeRelaxPlacements.check(o.relax_placements);
        kDecomposeMaxBoundaryDistance.check(o.max_boundary_distance);
        kDecomposeRings.check(o.rings);
    }

    /// A stop was asked for (DecomposeOptions::stop): checked between steps
    /// and between a step's candidates, so it is heeded within one candidate.
    bool stopping() const { return o_.stop && o_.stop->load(); }

    /// No restart is left to take instead of a dead end's other policies.
    bool at_dead_end() const { return restarts_left_ == 0 || path_.empty(); }

    /// Keep the state with the lowest potential seen (then the fewest nodes).
    void remember() {
        const long nn = static_cast<long>(cur_.nodes.size());
        if (best_.nodes >= 0 && std::pair(cur_.potential, nn) >= std::pair(best_.potential, best_.nodes)) return;
        best_.nodes = nn;
        best_.potential = cur_.potential;
        best_.mesh = res_.mesh;
        best_.steps = res_.steps;
        best_.left.clear();
        for (const Node& n : cur_.nodes) best_.left.push_back(n.v);
    }

    /// A relaxation: the whole mesh optimised, its boundary on the input's
    /// shape (features) or free; returns (before, after, boundary drift).
    std::tuple<double, double, double> relax_mesh(HexMesh& m) const {
        if (features_) {
            const ShapeOptimizeResult r = optimize_keeping_shape(m, *features_);
            return {r.before, r.after, 0.0};
        }
        const OptimizeResult r = optimize_mesh(m, OptimizeOptions());
        return {r.before, r.after, r.boundary_drift};
    }

    /// The step that inflating candidate c of node n gives (inf: its
    /// inflation, valid).
    DecomposeStep make_step(const Node& n, const Candidate& c, const GrownSheet& grown, const Inflated& inf) const {
        DecomposeStep st;
        st.node = n.v;
        st.signature = n.signature;
        st.key = n.key;
        st.split = c.split;
        st.split_source = c.source;
        st.sheet_faces = static_cast<long>(grown.faces.size());
        st.closed_at = grown.closed_at;
        st.offset = inf.offset;
        st.rings = inf.rings;
        st.backtracks = grown.backtracks;
        st.crossing_edges = static_cast<long>(grown.crossed_at.size());
        st.triple_points = inf.triple_hexes;
        const SingularGraph after = singular_graph(inf.mesh);
        for (const Node& x : cur_.nodes) {
            auto it = std::lower_bound(inf.copies.begin(), inf.copies.end(), std::pair(x.v, -1));
            if (it == inf.copies.end() || it->first != x.v) continue;
            DecomposeStep::Passed p{x.v, x.signature, {vertex_type(inf.mesh, after, x.v)}};
            for (; it != inf.copies.end() && it->first == x.v; ++it) p.after.push_back(vertex_type(inf.mesh, after, it->second));
            st.passed.push_back(std::move(p));
        }
        return st;
    }

    /// Take a step: the state before it goes on the path.
    void take(DecomposeStep st, HexMesh mesh, Scan next) {
        st.nodes_after = static_cast<long>(next.nodes.size());
        st.potential_after = next.potential;
        st.rejected = rejected_;
        path_.push_back({std::move(res_.mesh), std::move(cur_), order_, position_});
        if (relaxation_.done) {
            st.relaxed = true;
            st.relax_min_before = relaxation_.before, st.relax_min_after = relaxation_.after;
            st.relax_boundary_drift = relaxation_.drift;
            relaxation_.done = false;
        }
        res_.steps.push_back(std::move(st));
        res_.mesh = std::move(mesh);
        cur_ = std::move(next);
        resume_ = 0;
        relaxed_here_ = false;
        if (o_.checkpoint) o_.checkpoint(res_.mesh, res_.steps);
    }

    /// How a sheet is closed at singular vertex v along `around`: the cost
    /// of the split of v's type it makes (the cheapest preferred; with a
    /// variant, ties broken at random). Links and split costs are cached
    /// per step.
    double closure_cost(int v, const std::vector<int>& around) {
        auto it = links_.find(v);
        if (it == links_.end()) {
            std::vector<int> ends;
            Triangulation t = vertex_link(res_.mesh, *singular_, v, &ends);
            it = links_.emplace(v, std::make_pair(std::move(t), std::move(ends))).first;
        }
        const auto& [t, ends] = it->second;
        std::vector<int> cycle;
        for (int w : around) {
            auto p = std::lower_bound(ends.begin(), ends.end(), w);
            if (p == ends.end() || *p != w) return kUnknownCost;
            cycle.push_back(static_cast<int>(p - ends.begin()));
        }
        auto [at, fresh] = split_costs_.try_emplace({v, cycle}, std::nullopt);
        if (fresh) {
            try {
                auto r = split(t, cycle);
                at->second = static_cast<double>(costs_.of(r.t1, canonical_key(r.t1)) + costs_.of(r.t2, canonical_key(r.t2)) - costs_.of(t, canonical_key(t)));
            } catch (const InputError&) {
            }
        }
        if (!at->second) return kUnknownCost;
        double noise = 0;
        if (variant_) {
            // A function of the seed alone, drawn once per seed: seeding a
            // std::mt19937 (624 words) on every call was 2-4% of a dead end.
            const unsigned seed = variant_ * 1000003u + static_cast<unsigned>(v) * 7919u + static_cast<unsigned>(around.size()) * 31u +
                                  static_cast<unsigned>(around.back());
            auto [n, drawn] = noise_.try_emplace(seed, 0.0);
            if (drawn) {
                std::mt19937 r(seed);
                n->second = std::uniform_real_distribution<double>(0, kTieBreakNoise)(r);
            }
            noise = n->second;
        }
        return noise + *at->second;
    }

    /// The sheet of candidate c of node n: straight sheets first (every
    /// closure variant), then sheets that may turn where they would cross
    /// themselves; in pass 2 sheets that may cross themselves.
    GrownSheet grow(const HexTopology& topo, const Node& n, const Candidate& c, int pass) {
        const ClosureScore score = [this](int v, const std::vector<int>& around) { return closure_cost(v, around); };
        GrownSheet grown;
        std::string straight;  // why the first straight sheet failed
        const auto growths = pass == 2 ? std::vector{SheetGrowth::cross} : std::vector{SheetGrowth::straight, SheetGrowth::turn};
        for (SheetGrowth growth : growths) {
            for (variant_ = 0; variant_ < static_cast<unsigned>(o_.variants); ++variant_) {
                grown = grow_sheet(topo, seed_faces(topo, n, c.cycle), score, growth, pass ? o_.backtracks : 0);
                if (growth == SheetGrowth::straight && variant_ == 0 && !grown.ok) straight = grown.failure;
                if (grown.ok || grown.closed_at.empty()) break;  // no closure to vary
            }
            if (grown.ok) break;
        }
        if (!grown.ok && pass < 2 && grown.failure != straight) grown.failure = "straight, " + straight + "; turning, " + grown.failure;
        return grown;
    }

    /// Try candidate c of node n: take it when its inflation lowers the
    /// potential (true); else record why not, and keep it as an escape or
    /// an unplaced inflation where a dead end may use it. Returns whether
    /// its sheet grew.
    bool try_candidate(const HexTopology& topo, int ni, size_t ci, int pass, bool& taken) {
        const Node& n = cur_.nodes[ni];
        const Candidate& c = candidates(ni, ci + 1)[ci];
        ++res_.candidates_tried;
        const std::string what = "node " + std::to_string(n.v) + " " + c.split + " (" + c.source +
                                 (pass == 1 ? ", backtracking" : pass == 2 ? ", crossing" : "") + ")";
        auto reject = [&](const std::string& why) { rejected_.push_back(what + ": " + why); };
        const GrownSheet grown = pass == 0 ? grown_first(topo, ni, ci) : grow(topo, n, c, pass);
        if (!grown.ok) {
            reject("sheet: " + grown.failure);
            return false;
        }
        // The node types after an inflation depend on its connectivity only,
        // so the potential is known before the copies are placed, from the
        // links the inflation changed: a candidate that would not lower it
        // is placed only to be kept as this dead end's escape. Where one is
        // placed, the whole mesh is scanned too (the nodes, for the step it
        // may become), and the two potentials must agree.
        std::optional<Scan> next;
        auto worth_placing = [&](const HexMesh& connected, const std::vector<std::pair<int, int>>& copies) {
            next = rescan_changed(connected, topo, copies, cur_, costs_);
            if (!next->invalid.empty()) return false;
            if (!next->lower_than(cur_) && !(at_dead_end() && escapes_left_ > 0 && (!escape_ || next->lower_than(escape_->scan)))) return false;
            Scan whole = scan(connected, costs_, true);
            if (!whole.invalid.empty() || whole.potential != next->potential || whole.multiset != next->multiset)
                throw std::logic_error("decompose: the potential found from the changed links (" + std::to_string(next->potential) +
                                       ") is not the whole mesh's (" + std::to_string(whole.potential) + ")" +
                                       (whole.invalid.empty() ? "" : ": " + whole.invalid));
            next = std::move(whole);
            return true;
        };
        Inflated inf = inflate_sheet(res_.mesh, topo, grown.faces, o_.minimise, o_.rings, features_, worth_placing);
        if (next && !next->invalid.empty()) {
            reject("inflated mesh invalid: " + next->invalid);
        } else if (next && !next->lower_than(cur_)) {
            reject("no progress: potential " + std::to_string(cur_.potential) + " -> " + std::to_string(next->potential) + ", nodes " +
                   std::to_string(cur_.nodes.size()) + " -> " + std::to_string(next->multiset.size()));
            if (inf.ok) {
                DecomposeStep st = make_step(n, c, grown, inf);  // before inf.mesh is moved
                escape_ = Kept{std::move(st), std::move(inf.mesh), std::move(*next)};
            }
        } else if (!inf.ok) {
            reject("inflation: " + inf.failure);
            if (inf.unplaced && at_dead_end() && static_cast<int>(unplaced_.size()) < o_.relax_placements) {
                DecomposeStep st = make_step(n, c, grown, inf);  // before inf.mesh is moved
                unplaced_.push_back({std::move(st), std::move(inf.mesh), std::move(*next)});
            }
        } else {
            DecomposeStep st = make_step(n, c, grown, inf);  // before inf.mesh is moved
            take(std::move(st), std::move(inf.mesh), std::move(*next));
            taken = true;
        }
        return true;
    }

    /// One step: the candidates of every node in order (the recipe's split,
    /// then the others), until one is taken (true). Pass 0 grows every
    /// sheet greedily. Only when no candidate works does pass 1 retry, with
    /// backtracking over closures, the candidates whose sheet did not grow
    /// (the others would fail as before), and then pass 2 every candidate
    /// with sheets that may cross themselves.
    bool step() {
        position_ = 0;
        const HexTopology topo = hex_topology(res_.mesh);
        const SingularGraph now = singular_graph(res_.mesh);
        singular_ = &now;
        links_.clear();
        split_costs_.clear();
        rejected_.clear();
        candidates_.clear();
        grown_.clear();
        if (resume_ == 0) {
            order_.resize(cur_.nodes.size());
            for (size_t i = 0; i < order_.size(); ++i) order_[i] = static_cast<int>(i);
            if (o_.seed) std::shuffle(order_.begin(), order_.end(), rng_);
            if (o_.rank) rank_nodes(topo);
        }
        escape_.reset();
        unplaced_.clear();
        bool taken = false;
        std::vector<char> retry;  // by candidate of pass 0, in order: its sheet did not grow
        for (int pass = 0; pass < kPasses && !taken && !stopping(); ++pass) {
            if ((pass == 1 && o_.backtracks == 0) || (pass == 2 && !o_.crossing)) continue;
            size_t index = 0;  // candidates of this pass, in order
            for (int ni : order_) {
                for (size_t ci = 0; !taken && !stopping() && ci < candidates(ni, ci + 1).size(); ++ci) {  // (a step taken replaced cur_)
                    const size_t i = index++;
                    if (pass == 0) retry.push_back(1);
                    // Skipped: used before the search restarted here, or not to retry.
                    const bool skipped = position_++ < resume_ || (pass == 1 && (i >= retry.size() || !retry[i])) || (pass == 2 && i >= retry.size());
                    if (!skipped) {
                        const bool grew = try_candidate(topo, ni, ci, pass, taken);
                        if (pass == 0) retry[i] = !grew;
                    }
                }
                if (taken || stopping()) break;
            }
        }
        singular_ = nullptr;
        return taken;
    }

    /// The candidates of node ni this step, in the order step() tries
    /// them: the recipe's split, then, once asked for beyond it (`need`),
    /// the other splits, cheapest first (other_candidates); at most
    /// max_candidates. Listed once per step.
    const std::vector<Candidate>& candidates(int ni, size_t need) {
        const Node& n = cur_.nodes[ni];
        auto [it, fresh] = candidates_.try_emplace(ni);
        auto& [list, others] = it->second;
        if (fresh) {
            list = recipe_candidate(n, db_);
            others = list.empty();
            if (others) list = other_candidates(n, costs_, {}, o_.max_candidates);
        }
        if (need > list.size() && !others) {
            others = true;
            for (auto& x : other_candidates(n, costs_, list.front().cycle, o_.max_candidates - 1)) list.push_back(std::move(x));
        }
        return list;
    }

    /// The sheet of candidate ci of node ni as pass 0 grows it, grown once
    /// per step (rank_nodes grows the first of every node, pass 0 all).
    const GrownSheet& grown_first(const HexTopology& topo, int ni, size_t ci) {
        auto it = grown_.find({ni, ci});
        if (it == grown_.end()) it = grown_.emplace(std::pair(ni, ci), grow(topo, cur_.nodes[ni], candidates(ni, ci + 1)[ci], 0)).first;
        return it->second;
    }

    /// Order the nodes (a stable sort of order_) by what each one's first
    /// candidate (its type's recipe, the split of best quality bound, else
    /// the cheapest other) would do: its sheet grown as pass 0 grows it and
    /// inflated without its copies placed, so that only the connectivity,
    /// and so the potential after it (rescan_changed), is known. The nodes
    /// whose first sheet lowers the potential come first, the lowest
    /// potential after first, then the fewest nodes left, then the fewest
    /// sheet faces; the others keep their order behind them. A sheet
    /// through several nodes thus goes before one through its own node
    /// alone (cactus: 1 inflation instead of 7; bone: 4 instead of 8;
    /// results/decompose). Ranking every node by the first of its
    /// candidates that would lower the potential instead (the one pass 0
    /// takes there) was tried: bone then took another split's sheet of 506
    /// faces at its second step and ended with 5 inflations, 2,617 hexes
    /// and a minimum scaled Jacobian of 0.25 (0.73 ranked by the first),
    /// and the (0,0,12) local mesh with 8 inflations (9); ranking the first
    /// four candidates of every node did the same (bone 10 inflations).
    /// Ordering the first four nodes by the lowest potential one more first
    /// sheet reaches from their connectivity changed no mesh of
    /// results/decompose (docs/decomposition.md). Cost: one sheet growth
    /// (kept for pass 0) and one unplaced inflation per node.
    void rank_nodes(const HexTopology& topo) {
        struct Rank {
            bool lowers = false;
            Scan after;
            size_t faces = 0;
        };
        std::vector<Rank> rank(cur_.nodes.size());
        for (int ni : order_) {
            if (stopping()) return;
            if (candidates(ni, 1).empty()) continue;
            const GrownSheet& grown = grown_first(topo, ni, 0);
            if (!grown.ok) continue;
            std::optional<Scan> next;
            inflate_sheet(res_.mesh, topo, grown.faces, false, 1, features_, [&](const HexMesh& connected, const std::vector<std::pair<int, int>>& copies) {
                next = rescan_changed(connected, topo, copies, cur_, costs_);
                return false;
            });
            if (next && next->invalid.empty() && next->lower_than(cur_)) rank[ni] = {true, std::move(*next), grown.faces.size()};
        }
        std::stable_sort(order_.begin(), order_.end(), [&](int a, int b) {
            const Rank &x = rank[a], &y = rank[b];
            if (x.lowers != y.lowers) return x.lowers;
            if (!x.lowers) return false;
            if (x.after.lower_than(y.after)) return true;
            if (y.after.lower_than(x.after)) return false;
            if (x.after.multiset.size() != y.after.multiset.size()) return x.after.multiset.size() < y.after.multiset.size();
            return x.faces < y.faces;
        });
    }

    /// A dead end with restarts left: start again from the input mesh with
    /// the first step's next candidate (the first split decides most;
    /// undoing only the last step cost minutes on the (0,0,12) local mesh).
    bool restart() {
        if (at_dead_end()) return false;
        --restarts_left_;
        ++res_.restarts;
        res_.mesh = std::move(path_.front().mesh);
        cur_ = std::move(path_.front().scan);
        order_ = std::move(path_.front().order);
        resume_ = path_.front().resume;
        path_.clear();
        res_.steps.clear();
        if (o_.checkpoint) o_.checkpoint(res_.mesh, res_.steps);
        return true;
    }

    /// A dead end after the restarts: optimise the candidates that would
    /// lower the potential but could not be placed, and take the first that
    /// untangles with its boundary near the input's surface.
    bool place_by_relaxation() {
        if (unplaced_.empty()) return false;
        if (!input_surface_) input_surface_ = std::make_unique<BoundarySurface>(input_);
        for (auto& u : unplaced_) {
            if (stopping()) break;
            const auto [before, after, drift] = relax_mesh(u.mesh);
            ++res_.placement_relaxations;
            if (o_.progress)
                o_.progress("decompose: a placement relaxed (minimum scaled Jacobian " + std::to_string(before) + " -> " + std::to_string(after) + ")");
            if (after <= 0) continue;
            const double off = input_surface_->farthest(u.mesh);
            if (off > o_.max_boundary_distance) {
                ++res_.placements_too_far;
                continue;
            }
            u.step.placed_by_relaxation = true;
            u.step.placement_min_before = before, u.step.placement_min_after = after;
            u.step.placement_boundary_drift = drift;
            u.step.placement_boundary_distance = off;
            restarts_left_ = 0;  // a commitment, as an escape: no restart undoes it
            take(std::move(u.step), std::move(u.mesh), std::move(u.scan));
            unplaced_.clear();
            return true;
        }
        unplaced_.clear();
        return false;
    }

    /// A dead end after the restarts (options.relax, once per state):
    /// optimise the positions and try this step again.
    bool relax() {
        if (!o_.relax || relaxed_here_ || !at_dead_end()) return false;
        relaxed_here_ = true;
        const auto [before, after, drift] = relax_mesh(res_.mesh);
        relaxation_.done = true;
        relaxation_.before = before, relaxation_.after = after;
        relaxation_.drift = drift;
        ++res_.relaxations;
        if (o_.progress)
            o_.progress("decompose: relaxed the mesh at a dead end (minimum scaled Jacobian " + std::to_string(before) + " -> " + std::to_string(after) + ")");
        cur_ = scan(res_.mesh, costs_, true);
        return true;
    }

    /// A dead end after the restarts: take the valid inflation that raised
    /// the potential least, and go on from there (at most options.escapes
    /// times). An escape is a commitment: a later dead end must not restart
    /// from before it (the restart would find this step's candidates used
    /// and stop there), so no restart is left after one.
    bool take_escape() {
        if (!escape_) return false;
        --escapes_left_;
        restarts_left_ = 0;
        escape_->step.escape = true;
        Kept e = std::move(*escape_);
        escape_.reset();
        take(std::move(e.step), std::move(e.mesh), std::move(e.scan));
        return true;
    }

    /// No policy is left: say why.
    void stop() {
        res_.stop_reason = "no split of any of the " + std::to_string(cur_.nodes.size()) +
                           " remaining nodes gives a manifold sheet that lowers the potential (" + std::to_string(rejected_.size()) +
                           " candidates tried)";
        if (relaxation_.done) {
            char buf[160];
            std::snprintf(buf, sizeof buf, ", after relaxing the mesh (minimum scaled Jacobian %.4f -> %.4f, the boundary moved up to %.2f%% of the diagonal)",
                          relaxation_.before, relaxation_.after, 100 * relaxation_.drift);
            res_.stop_reason += buf;
        }
        if (!rejected_.empty()) res_.stop_reason += "; first: " + rejected_.front();
        if (features_) res_.stop_reason += " (the boundary was held on the input's shape; --free-boundary lets it move)";
        res_.rejected = rejected_;
    }

    /// The result: the state reached, or, when the restarts ended worse
    /// than a state seen, that one.
    DecomposeResult finish() {
        if (!res_.complete && best_.nodes >= 0 &&
            std::pair(best_.potential, best_.nodes) < std::pair(cur_.potential, static_cast<long>(cur_.nodes.size()))) {
            res_.stop_reason = "after " + std::to_string(res_.restarts) + " restarts the best state seen is returned (" +
                               std::to_string(best_.steps.size()) + " inflations); the last dead end: " + res_.stop_reason;
            res_.mesh = std::move(best_.mesh);
            res_.steps = std::move(best_.steps);
            res_.nodes_left = std::move(best_.left);
            return std::move(res_);
        }
        for (const Node& n : cur_.nodes) res_.nodes_left.push_back(n.v);
        return std::move(res_);
    }

    const HexMesh& input_;
    CertificateDb* db_;
    const DecomposeOptions& o_;
    const BoundaryFeatures* features_;
    Costs costs_;
    std::mt19937 rng_;
    std::unordered_map<unsigned, double> noise_;  // closure_cost's tie-break noise per seed
    DecomposeResult res_;
    Scan cur_;                    // the nodes of res_.mesh
    std::vector<Saved> path_;     // the state before each of res_.steps
    std::vector<int> order_;      // this step's node order
    long resume_ = 0;             // candidates of this step already used
    long position_ = 0;           // candidates of this step, in order
    int restarts_left_, escapes_left_;
    std::unique_ptr<BoundarySurface> input_surface_;  // built at the first relaxed placement
    struct {
        long nodes = -1, potential = 0;
        HexMesh mesh;
        std::vector<DecomposeStep> steps;
        std::vector<int> left;
    } best_;  // the state with the lowest potential seen, returned when the search ends with nodes left
    bool relaxed_here_ = false;   // options.relax: at most once per state, recorded on the step that follows
    struct {
        bool done = false;
        double before = 0, after = 0, drift = 0;
    } relaxation_;
    std::vector<std::string> rejected_;  // this step's candidates that did not work, with the reason
    std::optional<Kept> escape_;         // this step's escape
    std::vector<Kept> unplaced_;         // this step's unplaced inflations that would lower the potential, in the order tried
    // Per step, for closure_cost.
    const SingularGraph* singular_ = nullptr;
    std::map<int, std::pair<Triangulation, std::vector<int>>> links_;
    std::map<std::pair<int, std::vector<int>>, std::optional<double>> split_costs_;  // by vertex and cycle of its link: the split's cost (none: no split)
    std::map<int, std::pair<std::vector<Candidate>, bool>> candidates_;  // per node this step: its candidates, and whether the others are listed
    std::map<std::pair<int, size_t>, GrownSheet> grown_;                 // per node and candidate this step: its sheet as pass 0 grows it
    unsigned variant_ = 0;  // 0: the cheapest closure, the shortest among equals; else ties broken at random
};

DecomposeResult search(const HexMesh& input, CertificateDb* db, const DecomposeOptions& o, const BoundaryFeatures* features) {
    return Search(input, db, o, features).run();
}

}  // namespace

}  // namespace hexnode
