#pragma once
// The SPSO benchmark of Phung & Ha (duongpm/SPSO) as a Columba problem: plan n nodes between a
// fixed start and goal over a real elevation grid, at the benchmark's own cost (MyCost.m).

#include <memory>
#include <string>

#include "columba/options.hpp"
#include "columba/problem.hpp"
#include "spso_cost.hpp"

namespace columba::spso {

class SpsoUavProblem final : public Problem {
 public:
  static OptionSet options();
  explicit SpsoUavProblem(const Options& options);

  std::string name() const override { return "spso_uav"; }
  std::string extra_info() const override;
  const Bounds& bounds() const override { return bounds_; }
  double evaluate(ConstVectorRef x) const override;
  // A path through a threat or a node below ground costs +inf, as in the benchmark.
  bool may_return_infinity() const override { return true; }
  // cost, the four terms, feasible, path_length and the path with absolute altitudes.
  nlohmann::json report(ConstVectorRef x) const override;

 private:
  // The first point of the path that H(round(y), round(x)) cannot index, or points() if none.
  std::size_t first_outside(const PathView& path) const;

  Scenario scenario_;
  std::shared_ptr<const Terrain> terrain_;
  std::string heights_;
  Bounds bounds_;
};

}  // namespace columba::spso
