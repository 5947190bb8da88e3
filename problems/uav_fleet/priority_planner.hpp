#pragma once
// fleet:priority: priority planning of a uav_fleet (docs/spec.md §5.6).
//
//   1. alone     each vehicle planned by itself (option `alone`, default the lattice's corridors
//                polished by constrained SLSQP): the sub-problem is uav_path's for that
//                vehicle, path form included, so the planners of a single path run on it
//                unchanged;
//   2. timing    simultaneous arrival: one arrival time T* for all, the middle of the times every
//                vehicle can reach at its speeds, [max_k S_k/v_max,k, min_k S_k/v_min,k] (the
//                middle of the two ends when that is empty), and each speed S_k/T* within its
//                range;
//   3. priority  in priority order (option `order`), each vehicle after the first replanned
//                (option `against`, default `nlopt:LD_SLSQP` with explicit constraints screened
//                at 2, as uav.json's refiner) from its own path against the
//                space-time paths of the vehicles before it, fixed: separation and arrival rows
//                to them only;
//   4. polish    every vehicle together (option `polish`, default as `against`; empty: none),
//                or (option `polish_scope`) each vehicle in priority order against all the
//                others, fixed: by default jointly up to 250 decision variables.
//
// Pair screening (option `pair_screen` = r km; unset: off): steps 3 and 4 see the separation rows
// of only the pairs within d + r of each other at their start, and repair the pairs their answer
// brings below d in up to two more rounds (pair_screen.hpp), so that their cost grows with the
// pairs that meet rather than with K².
//
// Each step keeps its input when its result is not better on its own sub-problem. Budget: what
// is left is shared equally among the steps still to run (2K in all, 3K − 1 with a polish per
// vehicle), each step's pipeline run
// by run_pipeline (stage budgets and starts as in any pipeline) and its evaluations charged to
// the run's evaluator; three evaluations of the fleet (after steps 1–2,
// 3 and 4) are kept for the trace. Deterministic: each step's seed is drawn from the run's
// engine in a fixed order, and the planners under it do not depend on the thread count.

#include <optional>
#include <string>

#include "columba/options.hpp"
#include "columba/solver.hpp"

namespace columba::fleet {

class PriorityPlanner final : public Solver {
 public:
  static OptionSet options();
  explicit PriorityPlanner(const Options& options);

  std::string name() const override { return "fleet:priority"; }
  std::string extra_info() const override;
  Result solve(const Problem& problem, const std::vector<Vector>& start, Context& context) override;

 private:
  std::string alone_, against_, polish_;
  bool longest_first_;
  std::optional<double> pair_screen_;
  std::string polish_scope_;
};

}  // namespace columba::fleet
