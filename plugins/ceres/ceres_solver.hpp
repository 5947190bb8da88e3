#pragma once
// One Ceres method as a Columba refiner (`ceres:lm`, `ceres:dogleg`, `ceres:lbfgs`, `ceres:bfgs`,
// `ceres:ncg`). The class is free of Ceres' headers; the two solve functions below are where
// Ceres is called, one translation unit each.
//
// requirements() declares the problem form each method needs (residuals for lm and dogleg, a
// gradient for the line-search methods) and a start, so a problem without it is refused before
// the run with a message naming what is missing. The start (the first start point) is clamped
// into the bounds.

#include <string>
#include <vector>

#include "columba/options.hpp"
#include "columba/solver.hpp"
#include "settings.hpp"

namespace columba::ceres {

class CeresSolver final : public Solver {
 public:
  static OptionSet options(const MethodInfo& method) { return ceres::options(method.method); }
  CeresSolver(const MethodInfo& method, const Options& options);

  std::string name() const override { return "ceres:" + to_string(settings_.method); }
  std::string extra_info() const override;
  Requirements requirements() const override;
  Result solve(const Problem& problem, const std::vector<Vector>& start, Context& context) override;

 private:
  Options options_;
  Settings settings_;
};

// Trust-region least squares from x (ceres:lm, ceres:dogleg); returns the solver's stop reason.
StopReason solve_least_squares(const Settings& settings, const Problem& problem, Vector x,
                               Context& context);
// Line search on the cost and gradient from x (ceres:lbfgs, ceres:bfgs, ceres:ncg).
StopReason solve_line_search(const Settings& settings, const Problem& problem, Vector x,
                             Context& context);

}  // namespace columba::ceres
