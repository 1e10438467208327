#include "triangulation.h"

#include <algorithm>
#include <numeric>

#include "error.h"

namespace hexnode {

namespace {
std::string dart_name(const Triangulation& t, int d) {
    return std::to_string(t.tail(d)) + "->" + std::to_string(t.head(d));
}
}  // namespace

Triangulation Triangulation::from_rotation(const std::vector<std::vector<int>>& ccw) {
    Triangulation t;
    const int n = static_cast<int>(ccw.size());
    t.first_.assign(n + 1, 0);
    for (int v = 0; v < n; ++v) t.first_[v + 1] = t.first_[v] + static_cast<int>(ccw[v].size());
    const int darts = t.first_[n];
    t.head_.resize(darts);
    t.tail_.resize(darts);
    t.twin_.assign(darts, -1);
    for (int v = 0; v < n; ++v) {
        for (size_t i = 0; i < ccw[v].size(); ++i) {
            int w = ccw[v][i];
            if (w < 0 || w >= n)
                throw InputError("vertex " + std::to_string(v) + " lists neighbour " +
                                 std::to_string(w) + ", outside 0.." + std::to_string(n - 1));
            t.head_[t.first_[v] + i] = w;
            t.tail_[t.first_[v] + i] = v;
        }
    }
    // Twin pointers: each dart v -> w pairs with the first still unpaired
    // dart w -> v (multi-edges survive here so that validate() can name them).
    for (int d = 0; d < darts; ++d) {
        if (t.twin_[d] >= 0) continue;
        const int v = t.tail_[d], w = t.head_[d];
        // Pair with the first unpaired dart w -> v.
        int match = -1;
        for (int e = t.first_[w]; e < t.first_[w + 1]; ++e) {
            if (t.head_[e] == v && t.twin_[e] < 0 && e != d) {
                match = e;
                break;
            }
        }
        if (match < 0)
            throw InputError("adjacency is not symmetric: vertex " + std::to_string(v) + " lists " +
                             std::to_string(w) + " but " + std::to_string(w) +
                             " does not list " + std::to_string(v) + " back");
        t.twin_[d] = match;
        t.twin_[match] = d;
    }
    return t;
}

int Triangulation::find_dart(int u, int w) const {
    for (int d = first_[u]; d < first_[u + 1]; ++d)
        if (head_[d] == w) return d;
    return -1;
}

int Triangulation::max_degree() const {
    int m = 0;
    for (int v = 0; v < n(); ++v) m = std::max(m, degree(v));
    return m;
}

int Triangulation::min_degree() const {
    int m = n() > 0 ? degree(0) : 0;
    for (int v = 0; v < n(); ++v) m = std::min(m, degree(v));
    return m;
}

std::vector<int> Triangulation::degrees() const {
    std::vector<int> d(n());
    for (int v = 0; v < n(); ++v) d[v] = degree(v);
    return d;
}

void Triangulation::validate() const {
    const int nv = n();
    if (nv < 4)
        throw ValidationError("a sphere triangulation needs at least 4 vertices, this one has " +
                              std::to_string(nv));
    // Simple graph: no loops, no repeated neighbour.
    for (int v = 0; v < nv; ++v) {
        for (int d = first_[v]; d < first_[v + 1]; ++d) {
            if (head_[d] == v)
                throw ValidationError("vertex " + std::to_string(v) + " has a loop (not a simple graph)");
            for (int e = first_[v]; e < d; ++e)
                if (head_[e] == head_[d])
                    throw ValidationError("vertices " + std::to_string(v) + " and " +
                                          std::to_string(head_[d]) +
                                          " are joined by more than one edge (not a simple graph)");
        }
        if (twin_.size() != head_.size()) throw ValidationError("twin array has the wrong size");
    }
    for (int d = 0; d < num_darts(); ++d)
        if (twin_[d] < 0 || twin_[twin_[d]] != d || head_[twin_[d]] != tail_[d])
            throw ValidationError("dart " + dart_name(*this, d) + " has an inconsistent twin");
    // Minimum degree 3.
    for (int v = 0; v < nv; ++v)
        if (degree(v) < 3)
            throw ValidationError("vertex " + std::to_string(v) + " has degree " +
                                  std::to_string(degree(v)) +
                                  ": degree <= 2 is not a hex node (an edge of valence <= 2)");
    // Connected.
    std::vector<char> seen(nv, 0);
    std::vector<int> stack{0};
    seen[0] = 1;
    int reached = 1;
    while (!stack.empty()) {
        int v = stack.back();
        stack.pop_back();
        for (int w : neighbours(v))
            if (!seen[w]) {
                seen[w] = 1;
                ++reached;
                stack.push_back(w);
            }
    }
    if (reached != nv) {
        int v = static_cast<int>(std::find(seen.begin(), seen.end(), 0) - seen.begin());
        throw ValidationError("the graph is not connected: vertex " + std::to_string(v) +
                              " cannot be reached from vertex 0");
    }
    // Every face a triangle.
    for (int d = 0; d < num_darts(); ++d) {
        int len = 1;
        for (int e = face_next(d); e != d && len <= num_darts(); e = face_next(e)) ++len;
        if (len != 3)
            throw ValidationError("the face to the left of dart " + dart_name(*this, d) + " has " +
                                  std::to_string(len) + " sides, not 3");
    }
    // Euler characteristic (faces are counted as dart orbits / 3).
    const int e = num_edges(), f = num_darts() / 3;
    if (nv - e + f != 2)
        throw ValidationError("Euler characteristic V - E + F = " + std::to_string(nv) + " - " +
                              std::to_string(e) + " + " + std::to_string(f) + " = " +
                              std::to_string(nv - e + f) + ", not 2 (not a sphere)");
    // Every link one cycle: consecutive neighbours adjacent, all distinct
    // (distinctness was checked above with simplicity).
    for (int v = 0; v < nv; ++v)
        for (int d = first_[v]; d < first_[v + 1]; ++d)
            if (!adjacent(head_[d], head_[next_ccw(d)]))
                throw ValidationError("the link of vertex " + std::to_string(v) +
                                      " is not a cycle: neighbours " + std::to_string(head_[d]) +
                                      " and " + std::to_string(head_[next_ccw(d)]) +
                                      " are consecutive but not adjacent");
}

std::vector<std::array<int, 3>> Triangulation::faces() const {
    std::vector<std::array<int, 3>> out;
    out.reserve(num_darts() / 3);
    for (int d = 0; d < num_darts(); ++d) {
        int a = tail_[d], b = head_[d], c = head_[next_ccw(d)];
        if (a < b && a < c) out.push_back({a, b, c});
    }
    std::sort(out.begin(), out.end());
    return out;
}

std::vector<std::vector<int>> Triangulation::rotation() const {
    std::vector<std::vector<int>> r(n());
    for (int v = 0; v < n(); ++v) r[v].assign(neighbours(v).begin(), neighbours(v).end());
    return r;
}

Triangulation Triangulation::mirrored() const {
    auto r = rotation();
    for (auto& l : r) std::reverse(l.begin(), l.end());
    return from_rotation(r).normalised();
}

Triangulation Triangulation::normalised() const {
    auto r = rotation();
    for (auto& l : r)
        if (!l.empty()) std::rotate(l.begin(), std::min_element(l.begin(), l.end()), l.end());
    return from_rotation(r);
}

Triangulation Triangulation::relabelled(const std::vector<int>& new_label) const {
    const int nv = n();
    if (static_cast<int>(new_label.size()) != nv)
        throw InputError("relabelling has " + std::to_string(new_label.size()) +
                         " entries for " + std::to_string(nv) + " vertices");
    std::vector<char> used(nv, 0);
    for (int v = 0; v < nv; ++v) {
        int l = new_label[v];
        if (l < 0 || l >= nv || used[l])
            throw InputError("relabelling is not a permutation (entry " + std::to_string(v) + " = " +
                             std::to_string(l) + ")");
        used[l] = 1;
    }
    std::vector<std::vector<int>> r(nv);
    for (int v = 0; v < nv; ++v)
        for (int w : neighbours(v)) r[new_label[v]].push_back(new_label[w]);
    return from_rotation(r).normalised();
}

}  // namespace hexnode
