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
    std::vector<int> first{0}, heads;
    for (auto& l : ccw) {
        heads.insert(heads.end(), l.begin(), l.end());
        first.push_back(static_cast<int>(heads.size()));
    }
    Triangulation t;
    t.assign_rotation(first, heads);
    return t;
}

void Triangulation::assign_rotation(const std::vector<int>& first, const std::vector<int>& heads) {
    if (first.empty() || first.front() != 0 || first.back() != static_cast<int>(heads.size()) ||
        !std::is_sorted(first.begin(), first.end()))
        throw InputError("assign_rotation: the offsets do not run from 0 to the number of darts");
    first_ = first;
    head_ = heads;
    const int n = static_cast<int>(first.size()) - 1, darts = static_cast<int>(heads.size());
    tail_.resize(darts);
    twin_.assign(darts, -1);
    for (int v = 0; v < n; ++v)
        for (int d = first_[v]; d < first_[v + 1]; ++d) {
            const int w = head_[d];
            if (w < 0 || w >= n)
                throw InputError("vertex " + std::to_string(v) + " lists neighbour " + std::to_string(w) + ", outside 0.." +
                                 std::to_string(n - 1));
            tail_[d] = v;
        }
    // Twin pointers: each dart v -> w pairs with the first still unpaired
    // dart w -> v (multi-edges survive here so that validate() can name them).
    // Fast path, O(E), for a graph without multi-edges (where the pairing is
    // unique): a dart w -> x with w < x waits in x's slots (x has as many as
    // its degree); at x, at[y] is the dart x -> y, which pairs with the
    // waiting dart from y. Anything left (a multi-edge, an asymmetric list)
    // goes to the general scan below, which names the problem.
    thread_local std::vector<int> at, slot, fill;
    at.assign(n, -1);
    fill.assign(n, 0);
    slot.resize(darts);
    bool simple = true;
    for (int x = 0; x < n && simple; ++x) {
        for (int e = first_[x]; e < first_[x + 1]; ++e) {
            if (at[head_[e]] >= 0) simple = false;
            at[head_[e]] = e;
        }
        for (int i = 0; i < fill[x]; ++i) {
            const int e = slot[first_[x] + i], f = at[tail_[e]];
            if (f >= 0) twin_[e] = f, twin_[f] = e;
        }
        for (int e = first_[x]; e < first_[x + 1]; ++e) {
            const int y = head_[e];
            at[y] = -1;
            if (y > x && fill[y] < first_[y + 1] - first_[y]) slot[first_[y] + fill[y]++] = e;
        }
    }
    if (!simple) twin_.assign(darts, -1);
    for (int d = 0; d < darts; ++d) {
        if (twin_[d] >= 0) continue;
        const int v = tail_[d], w = head_[d];
        int match = -1;
        for (int e = first_[w]; e < first_[w + 1]; ++e) {
            if (head_[e] == v && twin_[e] < 0 && e != d) {
                match = e;
                break;
            }
        }
        if (match < 0)
            throw InputError("adjacency is not symmetric: vertex " + std::to_string(v) + " lists " + std::to_string(w) + " but " +
                             std::to_string(w) + " does not list " + std::to_string(v) + " back");
        twin_[d] = match;
        twin_[match] = d;
    }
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
