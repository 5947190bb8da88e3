#pragma once
// The `uav_path` problem: docs/spec.md §2's UAV path planning over a terrain with cylinder threats,
// on a bundled map or a user's scenario file, with the exact gradient, the least-squares form and a
// report of the path.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "columba/hessian_structure.hpp"
#include "columba/options.hpp"
#include "columba/problem.hpp"
#include "model.hpp"
#include "path_form.hpp"

namespace columba::uav {

class UavPathProblem final : public Problem, public HessianStructure {
 public:
  // map (a bundled map), scenario (a file; overrides map), waypoints (overrides the scenario's W).
  static OptionSet options();
  explicit UavPathProblem(const Options& options);
  explicit UavPathProblem(Model model, bool order_constraints = true);
  // The path form refers to the model: a problem stays where it was made.
  UavPathProblem(const UavPathProblem&) = delete;
  UavPathProblem& operator=(const UavPathProblem&) = delete;

  std::string name() const override { return "uav_path"; }
  std::string extra_info() const override;
  const Bounds& bounds() const override { return bounds_; }
  double evaluate(ConstVectorRef x) const override;

  bool has_gradient() const override { return true; }
  double evaluate_with_gradient(ConstVectorRef x, VectorRef gradient) const override;

  bool has_least_squares() const override { return true; }
  Eigen::Index residual_count() const override;
  void residuals(ConstVectorRef x, VectorRef residuals, double* jacobian) const override;

  // The constrained form (constraints.hpp): f = J without the penalty, g the terrain, threat
  // and (option order_constraints) waypoint-order rows, with exact derivatives.
  bool has_constraints() const override { return true; }
  Eigen::Index constraint_count() const override;
  bool has_constraint_derivatives() const override { return true; }
  ConstrainedValue evaluate_constrained(ConstVectorRef x, VectorRef constraints) const override;
  ConstrainedValue evaluate_constrained_with_derivatives(ConstVectorRef x, VectorRef constraints,
                                                         VectorRef objective_gradient,
                                                         double* jacobian) const override;
  // The banded sparse Jacobian (constraints.hpp), offered with the order rows, which keep a
  // constrained solve on sorted vectors where the band is exact; without them the dense
  // defaults stand in.
  bool has_sparse_constraint_jacobian() const override { return order_constraints_; }
  std::vector<JacobianEntry> constraint_jacobian_structure() const override;
  ConstrainedValue evaluate_constrained_with_sparse_jacobian(ConstVectorRef x,
                                                             VectorRef constraints,
                                                             VectorRef objective_gradient,
                                                             VectorRef values) const override;
  // With the band, the Hessian's: waypoints that share a segment (constraints.hpp).
  std::vector<JacobianEntry> lagrangian_hessian_structure() const override;
  // The waypoints sorted along the track: the same path, and the order rows hold.
  Vector canonical_point(ConstVectorRef x) const override;

  const PathForm* path_form() const override { return path_form_.get(); }

  nlohmann::json report(ConstVectorRef x) const override;
  // {"waypoints": [[x, y, z], ...]}: W points in world coordinates (start and goal excluded) to
  // the decision vector, by u = (p − start)·ê, v = (p − start)·n̂, h = z. A point off the track's
  // box gives a vector outside the bounds, which evaluate() still scores.
  bool can_import() const override { return true; }
  Vector import_point(const nlohmann::json& description) const override;
  std::optional<double> best_known_cost() const override;

  const Model& model() const { return model_; }

 private:
  Model model_;
  bool order_constraints_;
  Bounds bounds_;
  std::unique_ptr<UavPathForm> path_form_;  // refers to model_
  nlohmann::json world_;                    // describe_world(model_), added to every report
  nlohmann::json geo_;                      // describe_geo(model_), added when not null
};

// The box of the decision vector (docs/spec.md §2.2): u in [0, L], |v| <= half_width, h in
// [z_min, z_max].
Bounds decision_bounds(const Model& model);

// The model the options describe: the scenario file when given, else the bundled map.
Model model_from_options(const Options& options);

}  // namespace columba::uav
