#pragma once
// Memory that a setting would need, checked before it is allocated. A solver whose allocations
// grow with its options (a population, a lattice level, a planner's batch of samples) estimates
// the bytes first and calls require_memory(), so that a setting beyond this machine is a usage
// error naming those options, never std::bad_alloc in the middle of a run.
//
// What the machine can give: MemAvailable of /proc/meminfo, no more than the address space left
// under the process's RLIMIT_AS (ulimit -v), and no more than COLUMBA_MEMORY_LIMIT when that
// variable is set (bytes, or with a K, M or G suffix: "3G"), the documented limit for shared
// machines and tests. Where none of them can be read, nothing is refused.

#include <optional>
#include <string>

namespace columba {

// Bytes a new allocation can take now; nullopt when no limit is known.
std::optional<double> available_memory_bytes();

// Throws a usage error "WHAT would need about X GB of memory; this machine can give Y GB ..." when
// `bytes` exceed available_memory_bytes(). `what` names the solver and the options that size the
// allocation ("pagmo:cmaes: population = 1000000 on D = 90"). A double, so that products of
// large options cannot overflow.
void require_memory(double bytes, const std::string& what);

}  // namespace columba
