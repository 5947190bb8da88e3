#pragma once
// The SPSO benchmark of Phung & Ha (duongpm/SPSO) as a Columba problem: plan n nodes between a
// fixed start and goal over a real elevation grid, at the benchmark's own cost (MyCost.m).

#include <memory>
#include <string>

#include "columba/options.hpp"
#include "columba/problem.hpp"
#include "spso_cost.hpp"
#include "spso_encoding.hpp"
#include "spso_path_form.hpp"

namespace columba::spso {

class SpsoUavProblem final : public Problem {
 public:
  // The most nodes a path may have: spherical vectors are converted in a buffer of this size on
  // the stack, so evaluate() never allocates.
  static constexpr std::size_t kMaxNodes = 1000;

  static OptionSet options();
  explicit SpsoUavProblem(const Options& options);

  std::string name() const override { return "spso_uav"; }
  std::string extra_info() const override;
  const Bounds& bounds() const override { return bounds_; }
  double evaluate(ConstVectorRef x) const override;
  // A path through a threat or a node below ground costs +inf, as in the benchmark.
  bool may_return_infinity() const override { return true; }
  // cost, the four terms, feasible, path_length and the path with absolute altitudes, and the
  // constrained form's objective and violation.
  nlohmann::json report(ConstVectorRef x) const override;

  // The constrained form (README.md, "Constrained form"): f is the cost with its +inf cases
  // continued by their finite formulas, and g measures how far each segment is inside a threat
  // and each node below ground or off the grid. Tolerance 0: g <= 0 exactly when evaluate() is
  // finite. No derivatives: f jumps at the terrain's cells and J4's 45-degree thresholds.
  bool has_constraints() const override { return true; }
  Eigen::Index constraint_count() const override;
  double constraint_tolerance() const override { return 0.0; }
  ConstrainedValue evaluate_constrained(ConstVectorRef x, VectorRef constraints) const override;

  // The path form (spso_path_form.hpp): the nodes in the benchmark's coordinates, validity
  // against the threats' collision cylinders, no decomposition (J4 spans two segments).
  const PathForm* path_form() const override { return path_form_.get(); }

 private:
  using NodeBuffer = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, 3 * kMaxNodes, 1>;

  // The first point of the path that H(round(y), round(x)) cannot index, or points() if none.
  std::size_t first_outside(const PathView& path) const;
  // Calls f with the Cartesian nodes of x, converted first when the encoding is spherical.
  template <class F>
  auto with_nodes(ConstVectorRef x, F&& f) const {
    if (encoding_ == Encoding::cartesian) return f(x);
    NodeBuffer nodes(x.size());
    spherical_to_cartesian(scenario_, terrain_->columns(), terrain_->rows(), x, nodes);
    return f(ConstVectorRef(nodes));
  }
  double cost(ConstVectorRef nodes) const;
  // f and the cost of the constrained form, g into constraints.
  ConstrainedValue constrained(ConstVectorRef nodes, VectorRef constraints) const;
  // objective_terms() of the path, each node off the grid first moved onto its edge (the
  // benchmark has no height there).
  double objective(ConstVectorRef nodes) const;
  nlohmann::json path_report(ConstVectorRef nodes) const;

  Scenario scenario_;
  std::shared_ptr<const Terrain> terrain_;
  std::string heights_;
  Encoding encoding_;
  Bounds bounds_;
  std::unique_ptr<SpsoPathForm> path_form_;  // refers to scenario_ and *terrain_
};

}  // namespace columba::spso
