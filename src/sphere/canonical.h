// canonical.h - canonical keys and automorphism groups (nauty, and the map).
//
// The canonical key of a type is the graph6 string of nauty's canonically
// labelled graph, byte-identical to what `nauty-labelg` prints for the same
// graph. Because a sphere triangulation is 3-connected, its graph determines
// the embedding up to reflection (Whitney), so the key identifies the type up
// to mirror image, and |Aut(graph)| = |Aut(map)| counting reflections.
//
// Chirality needs the embedding: T is chiral when no automorphism reverses
// orientation, i.e. T is not isomorphic to its mirror image as an oriented
// map. That is decided here with breadth-first map codes, independently of
// nauty.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "triangulation.h"

namespace hexnode {

struct CanonicalForm {
    /// graph6 of the canonically labelled graph (no newline).
    std::string key;
    /// canon[v] = canonical label of vertex v (the key's vertex numbering).
    std::vector<int> canon;
    /// |Aut(T)|: all automorphisms of the graph (= of the map, reflections included).
    long aut_order = 0;
    /// orbits[v] = smallest vertex in v's orbit under Aut(T).
    std::vector<int> orbits;
};

/// nauty's canonical form of t's graph. Thread-safe (nauty is built with
/// thread-local storage). Cost: nauty's, small for n <= 64.
/// Throws InputError for n > 64 * 1024 (absurd).
CanonicalForm canonical_form(const Triangulation& t);
/// canonical_form(t).key.
std::string canonical_key(const Triangulation& t);
/// nauty's canonical form of a graph6 string, as nauty-labelg would print it.
std::string canonical_key_of_graph6(const std::string& g6);

/// Breadth-first code of the map seen from root dart `root`, counter-
/// clockwise (mirror = false) or clockwise (mirror = true): vertices are
/// numbered 1, 2, ... in the order first met; each vertex in turn lists the
/// numbers of its neighbours starting from the dart it was reached by,
/// followed by 0. Two roots give equal codes iff an (orientation preserving,
/// or reversing when the mirror flags differ) isomorphism maps one root dart
/// to the other. Length n + 2E. Cost O(n + E).
std::vector<uint16_t> map_code(const Triangulation& t, int root, bool mirror);

struct MapSymmetry {
    /// min over all roots and both senses: an isomorphism invariant of the
    /// unoriented map (equal for T and its mirror image).
    std::vector<uint16_t> code;
    /// min over roots, counter-clockwise only: invariant of the oriented map.
    std::vector<uint16_t> oriented_code;
    long automorphisms = 0;          ///< all map automorphisms
    long rotations = 0;              ///< orientation-preserving ones
    bool chiral = false;             ///< rotations == automorphisms
};

/// All map codes of t, and what they say about symmetry. Every root's code
/// is compared with the least so far and built only as far as it agrees
/// with it. Cost O(E^2) at worst (a highly symmetric t), close to O(E) x a
/// few entries per root in practice.
MapSymmetry map_symmetry(const Triangulation& t);

/// Automorphisms of t as vertex permutations (perm[v] = image of v),
/// reflections included unless `oriented`. From breadth-first map codes,
/// ranked as map_symmetry() does. Cost O(E^2) at worst.
std::vector<std::vector<int>> automorphisms(const Triangulation& t, bool oriented = false);

}  // namespace hexnode
