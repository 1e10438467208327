// triangulation.h - a sphere triangulation as a rotation system.
//
// T(v), the link of a hex-mesh vertex v, is a triangulation of the sphere:
// one vertex per mesh edge at v, one triangle per hex corner at v. This is the
// one data type every other part of hexnode works on.
//
// Numbering convention (the only place it is written down)
// ---------------------------------------------------------
// Vertices are 0 .. n-1. Darts (directed edges) are 0 .. 2E-1 and are stored
// vertex by vertex: the darts leaving v are first(v) .. first(v)+degree(v)-1,
// in COUNTER-CLOCKWISE order around v as seen from outside the sphere.
//
//   dart d      : tail(d) -> head(d)
//   twin(d)     : head(d) -> tail(d)
//   next_ccw(d) : the next dart leaving tail(d), counter-clockwise
//   prev_ccw(d) : the previous one (clockwise neighbour)
//   face_next(d): the next dart of the face to the LEFT of d
//                 = prev_ccw(twin(d))
//
//                  c = head(next_ccw(d))
//                 / \      the face to the left of d
//                /   \     is the counter-clockwise
//               /     \    triangle (a, b, c)
//      a = tail(d) --d--> b = head(d)
//
// Faces are reported as counter-clockwise triples (a, b, c). plantri's
// planar_code lists neighbours CLOCKWISE; the readers and writers in
// planar_code.h reverse the order, so nothing else needs to care.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace hexnode {

class Triangulation {
public:
    /// The empty triangulation (n = 0). Not valid; a placeholder for
    /// default-constructed containers only.
    Triangulation() = default;

    /// Build from a rotation system: ccw[v] lists the neighbours of v in
    /// counter-clockwise order (any starting neighbour).
    /// Preconditions: none. Throws InputError when a neighbour index is out of
    /// range or the adjacency is not symmetric (u lists w but w does not list u,
    /// or lists it a different number of times). Does NOT call validate():
    /// callers that take user input call it; the parsers do.
    /// Cost: O(sum of degree^2) for the twin pointers.
    static Triangulation from_rotation(const std::vector<std::vector<int>>& ccw);

    /// The same from flat arrays, in place (reusing this triangulation's
    /// storage, so a loop over many maps does not allocate): the
    /// neighbours of v, counter-clockwise, are heads[first[v] ..
    /// first[v + 1]), first has n + 1 entries, non-decreasing from 0 to
    /// heads.size() (else InputError). Same checks and throws as
    /// from_rotation (on a throw *this is unspecified).
    /// Cost: O(sum of degree^2) for the twin pointers.
    void assign_rotation(const std::vector<int>& first, const std::vector<int>& heads);

    /// Throws ValidationError naming the first violated property and where:
    /// at least 4 vertices; no loops or multiple edges; connected; every face a
    /// triangle; Euler characteristic V - E + F = 2; every vertex link one
    /// cycle; minimum degree 3. Cost: O(n + E).
    void validate() const;

    int n() const { return static_cast<int>(first_.size()) - 1; }
    int num_darts() const { return static_cast<int>(head_.size()); }
    int num_edges() const { return num_darts() / 2; }
    int num_faces() const { return 2 * num_edges() / 3; }

    int degree(int v) const { return first_[v + 1] - first_[v]; }
    int first(int v) const { return first_[v]; }
    int head(int d) const { return head_[d]; }
    int tail(int d) const { return tail_[d]; }
    int twin(int d) const { return twin_[d]; }
    int next_ccw(int d) const {
        int v = tail_[d];
        return d + 1 == first_[v + 1] ? first_[v] : d + 1;
    }
    int prev_ccw(int d) const {
        int v = tail_[d];
        return d == first_[v] ? first_[v + 1] - 1 : d - 1;
    }
    int face_next(int d) const { return prev_ccw(twin_[d]); }

    /// Neighbours of v, counter-clockwise (a view into the head array).
    std::span<const int> neighbours(int v) const {
        return {head_.data() + first_[v], static_cast<size_t>(degree(v))};
    }
    /// The dart u -> w, or -1 if u and w are not adjacent. Cost: O(degree(u)).
    int find_dart(int u, int w) const;
    bool adjacent(int u, int w) const { return find_dart(u, w) >= 0; }

    int max_degree() const;
    int min_degree() const;
    std::vector<int> degrees() const;

    /// Each face once, as a counter-clockwise triple starting at its
    /// smallest vertex; sorted. Cost: O(E log E).
    std::vector<std::array<int, 3>> faces() const;

    /// The rotation system (ccw neighbour lists), the inverse of from_rotation.
    std::vector<std::vector<int>> rotation() const;

    /// The mirror image: every rotation reversed. Same graph, opposite
    /// orientation.
    Triangulation mirrored() const;

    /// Relabel: vertex v becomes new_label[v]. new_label must be a
    /// permutation of 0..n-1 (throws InputError otherwise). The ccw order is
    /// kept; each rotation starts at its smallest new neighbour label, so two
    /// equal embedded labelled maps compare equal with operator==.
    Triangulation relabelled(const std::vector<int>& new_label) const;

    /// The same map with every rotation starting at its smallest neighbour,
    /// so that operator== compares labelled embedded maps.
    Triangulation normalised() const;

    /// Exact equality of the stored arrays (same labels, same dart order).
    bool operator==(const Triangulation& o) const {
        return first_ == o.first_ && head_ == o.head_;
    }

private:
    std::vector<int> first_{0};  // n + 1 offsets into head_
    std::vector<int> head_;      // dart -> head vertex
    std::vector<int> tail_;      // dart -> tail vertex
    std::vector<int> twin_;      // dart -> reverse dart
};

}  // namespace hexnode
