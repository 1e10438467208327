// counts.h - the facts the verifier holds the stored counts against, each
// from a source independent of hexnode.
#pragma once

namespace verify {

/// OEIS A000109: the number of sphere triangulations with minimum degree 3
/// (3-connected planar triangulations) on n vertices, n = 4..20; -1 outside.
long a000109(long n);

/// The number of those with n vertices and maximum degree at most d, for
/// n = 4..16 (every d); -1 outside. Source: plantri's output (`plantri n`,
/// the same class), each graph's maximum degree counted by a separate
/// program; the table sums to A000109 for every n.
long count_with_max_degree(long n, long d);

}  // namespace verify
