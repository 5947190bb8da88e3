#pragma once
// A campaign's runs as an OMPL benchmark log (`columba table --format ompl`), so that OMPL's own
// tooling reads a Columba campaign: `ompl_benchmark_statistics LOG -d results.db` builds the
// SQLite database that Planner Arena (plannerarena.org) plots. The format is the one
// ompl::tools::Benchmark::saveResultsToStream writes and ompl_benchmark_statistics parses
// (OMPL's doc/markdown/benchmark.md, "The benchmark logfile format"):
//
//   Columba version 0.1.0                 the library and its version
//   Experiment map1                       one experiment: one problem label of the campaign
//   Running on unknown                    the records keep no host or date
//   Starting at unknown
//   <<<|  ...the problem and its options...  |>>>
//   0 is the random seed                  each run's own seed is a run property
//   0.25 seconds per run                  the runs' time budget, when they share one; else 0
//   0 MB per run
//   40 runs per planner                   the most runs of any pipeline
//   12.3 seconds spent to collect the data
//   1 enum type
//   status|finished|converged|...         Columba's stop reasons, in their enum order
//   2 planners
//   BITstar+SLSQP                         a pipeline label, then its settings:
//   20 common properties
//   pipeline = ompl:BITstar -> nlopt:LD_SLSQP
//   stage 1 = ompl:BITstar                (and "stage 1.rewire_factor = 1.1", ...)
//   8 properties for each run
//   time REAL                             seconds; solved: the report's "feasible" (a finite
//   solved BOOLEAN                        cost when the problem reports none); best cost, its
//   best cost REAL                        ratio to the best known, path length (report), the
//   ...                                   evaluations, iterations, seed and status
//   40 runs
//   0.25; 1; 130.2; ...;                  one line per run, each value followed by "; "
//   .                                     no progress data: traces count evaluations, not time
//
// A property is written only when every run of the experiment has it.

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

namespace columba::campaign {

// Writes the records of one problem label. An empty label takes the only one; with several,
// or an unknown one, a usage error lists the labels.
void write_ompl_log(const std::vector<nlohmann::json>& records, const std::string& problem,
                    std::ostream& out);

}  // namespace columba::campaign
