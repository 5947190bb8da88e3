#pragma once
// One OMPL planner as a Columba solver (`ompl:RRTstar`, ...): the planner plans on the problem's
// path form (planning.hpp) until the run's budget says stop (meter.hpp), its path is resampled to
// the form's W waypoints by arc length (resample.hpp) and that decision vector is what the
// evaluator scores, so tables compare like with like.
//
// Budget: one evaluation is W + 1 calls into the path form (validity tests, segment costs), one
// evaluation stays in reserve for the final score. Without a time or an evaluation budget the
// planner gets default_seconds. Seeds: session.hpp (same seed ⇒ same path under an evaluation
// budget, in one process too). Without a solution the straight start–goal line is scored (or the
// planner's approximate path, when it has one); the trace row's phase says which, and the stop
// reason is `failure` unless a budget ran out first.

#include <cstdint>
#include <string>
#include <vector>

#include "columba/options.hpp"
#include "columba/solver.hpp"
#include "planners.hpp"
#include "planning.hpp"

namespace columba::ompl {

class OmplSolver final : public Solver {
 public:
  static OptionSet options(const Planner& planner);
  OmplSolver(const Planner& planner, const Options& options);

  std::string name() const override { return "ompl:" + planner_.name; }
  std::string extra_info() const override;
  Requirements requirements() const override;
  Result solve(const Problem& problem, const std::vector<Vector>& start, Context& context) override;

 private:
  const Planner& planner_;
  std::string objective_;  // "auto", "segments" or "length"
  double default_seconds_;
  PlanSettings settings_;  // all but the objective, settled per problem
  // The batch option (samples_per_batch, num_samples) and its value, when the planner has one.
  std::string batch_option_;
  std::int64_t batch_samples_ = 0;
  std::string summary_;  // the options that differ from OMPL's defaults
};

}  // namespace columba::ompl
