#pragma once
// What the page of `columba view` shows, as the JSON its script reads: per problem the world
// (terrain grid, threats, start, goal, the scenario's name and description), every run's path,
// cost, feasibility and time, the best run of each pipeline, the convergence of each pipeline
// (median and quartiles of the best cost per iteration), the rows of `columba table` and, for a
// fleet, the vehicles of its best run.
//
//   {"title": "...", "pipelines": [{"label": "AOQPIO", "colour": "#1b9e77"}, ...],
//    "problems": [{"label", "name", "description", "best_known_cost",
//                  "world": {"terrain": {"x", "y", "z"} | null, "threats": [{"x", "y", "radius"}],
//                            "start": [x, y, z] | null, "goal": [x, y, z] | null},
//                  "runs": [{"pipeline", "run", "cost", "feasible", "seconds", "path"}],
//                  "best": [{"pipeline", "index"}],  // index into "runs"
//                  "curves": [{"pipeline", "runs", "iteration", "median", "q25", "q75"}],
//                  "table": [{"pipeline", "runs", "best", "median", "mean", "ratio", "feasible",
//                             "seconds"}],
//                  "fleet": null | {"run", "separation", "min_separation",
//                                   "vehicles": [{"name", "colour", "speed", "arrival_time",
//                                                 "feasible", "path"}]}}]}
//
// "fleet" is the problem's least-cost run among those whose report holds "vehicles" (a fleet,
// docs/plugins.md "Several paths"), "run" its index into "runs": every vehicle's path, speed and
// arrival time as its report gives them, the report's "separation" (the distance the vehicles
// must keep) and "min_separation"; the page flies the vehicles along their paths in time.
//
// Numbers keep six significant digits (a campaign's page stays a few megabytes); a non-finite
// number is null.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace columba::cli {

// records: result records, each with problem_label and pipeline_label (as `columba bench`
// writes them).
nlohmann::json view_page_data(const std::vector<nlohmann::json>& records, const std::string& title);

}  // namespace columba::cli
