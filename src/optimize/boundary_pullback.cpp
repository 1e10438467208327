#include "boundary_pullback.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "error.h"
#include "hex_topology.h"
#include "mesh_optimizer.h"
#include "mesh_quality.h"
#include "untangler.h"

namespace hexnode {

using namespace vec3;

namespace {

std::string percent(double x) {
    char b[32];
    std::snprintf(b, sizeof b, "%.3f%%", 100 * x);
    return b;
}

}  // namespace

PullbackResult pull_back_boundary(HexMesh& m, const BoundarySurface& surface, const PullbackOptions& o) {
    kPullbackStages.check(o.stages);
    kPullbackHalvings.check(o.halvings);
    OptionRange<int>{"PullbackOptions::max_iterations", kOptimizeMaxIterations.lo, kOptimizeMaxIterations.hi}.check(o.max_iterations);
    if (m.hexes.empty()) throw InputError("the mesh has no hexes");
    const auto t0 = std::chrono::steady_clock::now();
    PullbackResult r;
    r.min_before = r.min_after = min_scaled_jacobian(m);
    if (!(r.min_before > 0)) throw InputError("the mesh has an inverted hex (minimum scaled Jacobian " + std::to_string(r.min_before) + "): untangle it first (hexnode untangle)");
    const HexTopology t = hex_topology(m);
    std::vector<int> boundary, interior, all_hexes(m.hexes.size());
    std::vector<char> used(m.points.size(), 0);
    for (auto& h : m.hexes)
        for (int v : h) used[v] = 1;
    for (size_t v = 0; v < m.points.size(); ++v)
        if (used[v]) (t.boundary_vertex[v] ? boundary : interior).push_back(static_cast<int>(v));
    for (size_t h = 0; h < all_hexes.size(); ++h) all_hexes[h] = static_cast<int>(h);
    r.distance_before = r.distance_after = surface.farthest(m);
    auto say = [&](const std::string& s) {
        if (o.progress) o.progress(s);
    };
    for (int s = 1; s <= o.stages; ++s) {
        std::vector<V3> target(boundary.size());
        for (size_t i = 0; i < boundary.size(); ++i) target[i] = surface.closest(m.points[boundary[i]]);
        bool done = false;
        double f = 1.0 / (o.stages - s + 1);
        for (int attempt = 0; attempt <= o.halvings && !done; ++attempt, f /= 2) {
            HexMesh trial = m;
            for (size_t i = 0; i < boundary.size(); ++i)
                for (int j = 0; j < 3; ++j) trial.points[boundary[i]][j] += f * (target[i][j] - trial.points[boundary[i]][j]);
            if (!inverted_hexes(trial).empty() && !interior.empty()) r.evaluations += untangle(trial, interior, all_hexes).evaluations;
            // Sliding spreads the boundary vertices along the surface; the
            // last full move puts them on it, where they then stay.
            const bool last = s == o.stages && attempt == 0;
            OptimizeOptions oo;
            oo.sliding_boundary = !last;
            oo.fixed_boundary = last;
            oo.max_iterations = o.max_iterations;
            const OptimizeResult q = optimize_mesh(trial, oo);
            r.evaluations += q.evaluations;
            say("pull-back stage " + std::to_string(s) + "/" + std::to_string(o.stages) + (attempt ? " (move halved " + std::to_string(attempt) + "x)" : "") +
                ": minimum scaled Jacobian " + std::to_string(q.after));
            if (!(q.after > 0)) continue;
            m = std::move(trial);
            r.min_after = q.after;
            ++r.stages_done;
            done = true;
            if (attempt > 0 && s == o.stages) r.stopped = "the last stage's full move inverted a hex; half of it did not";
        }
        r.distance_after = surface.farthest(m);
        if (!done) {
            r.stopped = "stage " + std::to_string(s) + " inverted a hex, with its move halved " + std::to_string(o.halvings) + " times too; the boundary is " +
                        percent(r.distance_after) + " of the diagonal off the surface";
            break;
        }
    }
    r.complete = r.stopped.empty();
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
}

}  // namespace hexnode
