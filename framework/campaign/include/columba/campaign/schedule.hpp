#pragma once
// How one process of a campaign shares its cores: `jobs` runs at once, each evaluating on a pool
// of `threads` threads.
//
// Whole runs are the cheap unit of parallelism: two runs side by side share nothing but the
// problem (read-only), while two threads inside a run meet at every batch (150 evaluations of a
// few microseconds each on the paper's maps, too small to split well). So the automatic rule
// fills the cores with runs first and gives a run more than one thread only when there are fewer
// runs than cores (a few large runs):
//
//   neither given   jobs = min(cores, runs), threads = cores / jobs
//   jobs J given    threads = max(1, cores / J)
//   threads T given jobs = max(1, min(runs, cores / T))
//   both given      as given
//
// `cores` is this process's share of the machine: the cores it may run on (its CPU affinity)
// divided by the campaign's processes on the same node under MPI. Results do not depend on the
// schedule: a run's result is a function of its seed alone, whatever its pool size and whichever
// runs share the process with it.

#include <cstddef>

namespace columba::campaign {

struct Schedule {
  int jobs = 1;     // runs at once
  int threads = 1;  // evaluation threads of each run, the run's own thread included
};

// jobs, threads: 0 for automatic (the rule above); runs: the runs this process has to do.
Schedule plan_schedule(int cores, std::size_t runs, int jobs, int threads);

}  // namespace columba::campaign
