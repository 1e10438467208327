// reference.h - the verifier's plain checks (`hexnode-verify --reference`).
//
// The same checks as sphere.h's, written the plain way: neighbour lists
// scanned for every lookup (no positions, predecessor or dart tables, no
// bit sets), every breadth-first code built whole and compared as a vector,
// the decoders appending entry by entry. With --reference the verifier runs
// these instead of sphere.cpp's fast versions, on one thread, and finds
// duplicates with std::sort (theorem.cpp); tests/verify.cpp checks that both
// give the same verdicts and counts, on good and on tampered input. So the
// fast paths listed in verify/README.md can be audited against this file,
// which reads as the specification.
//
// Each function has the contract of its namespace-verify namesake in
// sphere.h (same inputs, same preconditions, the same "" or problem); the
// messages are the same where the problem is found at the same place. Cost:
// a factor of about the degree above the fast versions (index_of scans).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "sphere.h"

namespace verify {

/// Whether the plain checks below replace the fast ones (set once, by
/// main, before any check runs; read by every dispatching function).
void use_reference(bool on);
bool reference();

namespace plain {

std::string decode_planar_code(std::string_view bytes, Rotation& out);
std::string decode_breadth_first(std::string_view bytes, Rotation& out);
std::string check_sphere(const Rotation& rot);
/// side[v] for every vertex: 0 on the cycle, 1 left of it, 2 right of it
/// (-1: reached from neither, which a sphere triangulation never leaves);
/// "" or the problem, as verify::split.
std::string cycle_sides(const Rotation& rot, const std::vector<int>& cycle, std::vector<int>& side);
std::string split_sides(const Rotation& rot, const std::vector<int>& cycle, int& left, int& right);
void canonical_code(const Rotation& rot, std::vector<uint8_t>& code);
void symmetry(const Rotation& rot, long& aut, bool& chiral, std::vector<uint8_t>* code);
std::string check_least_root(const Rotation& rot);

}  // namespace plain
}  // namespace verify
