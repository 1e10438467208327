// sphere.h - the verifier's own sphere triangulations (trusted base).
//
// Written independently of src/: a rotation system as counter-clockwise
// neighbour lists, the planar_code reader, the validity checks, the split
// along a cycle (the numbering convention of results/SCHEMA.md), graph6, and
// a canonical code for embedded maps. Nothing here searches: every function
// runs in time polynomial in n, without backtracking.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace verify {

/// rot[v] = neighbours of v, counter-clockwise.
using Rotation = std::vector<std::vector<int>>;

/// Decode binary planar_code (1-based, clockwise lists, no header).
/// Returns an empty string on success, else what is wrong.
std::string decode_planar_code(std::string_view bytes, Rotation& out);

/// "" if rot is a sphere triangulation with minimum degree 3 (simple,
/// connected, all faces triangles, Euler characteristic 2, links are
/// cycles), else the first problem found.
std::string check_sphere(const Rotation& rot);

/// Counts by degree from 3, at least three entries: "(0,2,8,1)".
std::string signature(const Rotation& rot);
/// regular | curve | node | anomaly (as in results/SCHEMA.md).
std::string type_class(const Rotation& rot);
int max_degree(const Rotation& rot);

/// graph6 of the graph of rot, vertices as labelled.
std::string graph6(const Rotation& rot);

/// "" and the two children if `cycle` is a simple cycle of rot, else the
/// problem. Child numbering: kept vertices in increasing order, then the
/// apex; child 1 lies left of the directed cycle.
std::string split(const Rotation& rot, const std::vector<int>& cycle, Rotation& left, Rotation& right);

/// "" and the number of vertices strictly left and right of the directed
/// cycle if `cycle` is a simple cycle of rot that separates it (as split(),
/// without building the children, which have left + k + 1 and right + k + 1
/// vertices), else the problem. Cost O(n + E).
std::string split_sides(const Rotation& rot, const std::vector<int>& cycle, int& left, int& right);

/// Relabel by map (map[v] = new label); "" or the problem (not a permutation).
std::string relabel(const Rotation& rot, const std::vector<int>& map, Rotation& out);

/// Same labelled map, or the same with every rotation reversed.
bool same_map_up_to_reversal(const Rotation& a, const Rotation& b);

/// The least breadth-first code over both orientations, from the roots at
/// vertices of least degree whose neighbours' degrees, read from the root
/// dart on, form the least sequence (sphere.cpp, least_codes): equal for
/// two triangulations exactly when they are isomorphic as unoriented maps.
/// Precondition: check_sphere(rot) is "". Cost O(n + E) per root tried.
std::vector<uint8_t> canonical_code(const Rotation& rot);
/// Number of (dart, orientation) roots attaining the least codes: |Aut|
/// with reflections; and whether the map is chiral. With `code`, also the
/// canonical code (as canonical_code, from the same pass).
void symmetry(const Rotation& rot, long& aut, bool& chiral, std::vector<uint8_t>* code = nullptr);

/// A 64-bit hash of a canonical code (FNV-1a, then a final mix). Equal
/// types have equal hashes; the duplicate checks report equal hashes as a
/// duplicate, so a collision can only raise a false alarm.
uint64_t code_hash(const std::vector<uint8_t>& code);

}  // namespace verify
