// memory_budget.h - how much memory this process may still allocate, so
// that a command can refuse, before the work, a result that will not fit
// (refine's --levels) instead of dying of bad_alloc half-way.
#pragma once

namespace hexnode {

/// The memory this process may still allocate, in bytes: the least of the
/// machine's available memory (/proc/meminfo MemAvailable) and the address
/// space and data limits (ulimit -v, -d) less what is in use; +inf where
/// none of them can be read. Cost: reads two /proc files.
double allocatable_bytes();

}  // namespace hexnode
