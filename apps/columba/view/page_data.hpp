#pragma once
// What the page of `columba view` shows, as the JSON its script reads: per problem the world
// (terrain grid, threats, start, goal, the scenario's name and description), every run's path,
// cost, feasibility and time, the best run of each pipeline, the convergence of each pipeline
// (median and quartiles of the best cost per iteration) and the rows of `columba table`.
//
//   {"title": "...", "pipelines": [{"label": "AOQPIO", "colour": "#1b9e77"}, ...],
//    "problems": [{"label", "name", "description", "best_known_cost",
//                  "world": {"terrain": {"x", "y", "z"} | null, "threats": [{"x", "y", "radius"}],
//                            "start": [x, y, z] | null, "goal": [x, y, z] | null},
//                  "runs": [{"pipeline", "run", "cost", "feasible", "seconds", "path"}],
//                  "best": [{"pipeline", "index"}],  // index into "runs"
//                  "curves": [{"pipeline", "runs", "iteration", "median", "q25", "q75"}],
//                  "table": [{"pipeline", "runs", "best", "median", "mean", "ratio", "feasible",
//                             "seconds"}]}]}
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
