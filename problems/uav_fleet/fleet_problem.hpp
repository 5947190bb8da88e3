#pragma once
// The `uav_fleet` problem (docs/spec.md §5): several UAVs over one uav_path world, each from its
// own start to its own goal at its own constant speed, kept d apart at every sampled common time
// and (simultaneous arrival) landing within s seconds of each other. The cost, constrained form
// and sparse Jacobian are fleet_form.hpp's over every vehicle; part() gives a planner the same
// problem over one vehicle against fixed others.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "columba/options.hpp"
#include "columba/path.hpp"
#include "columba/problem.hpp"
#include "fleet_form.hpp"
#include "path_form.hpp"

namespace columba::fleet {

// A vehicle's path form with its speed appended to the decision vector (the speed the
// sub-problem was made with), so that a planner's path becomes a whole block.
class VehiclePathForm final : public PathForm {
 public:
  VehiclePathForm(const uav::Model& model, double speed) : path_(model), speed_(speed) {}

  int waypoint_count() const override { return path_.waypoint_count(); }
  Vector start() const override { return path_.start(); }
  Vector goal() const override { return path_.goal(); }
  const Bounds& workspace() const override { return path_.workspace(); }
  bool valid(ConstVectorRef p, double* clearance) const override {
    return path_.valid(p, clearance);
  }
  std::vector<Vector> decision_to_waypoints(ConstVectorRef x) const override;
  Vector waypoints_to_decision(const std::vector<Vector>& waypoints) const override;
  bool decomposes() const override { return true; }
  double vertex_cost(ConstVectorRef p) const override { return path_.vertex_cost(p); }
  double segment_cost(ConstVectorRef a, ConstVectorRef b) const override {
    return path_.segment_cost(a, b);
  }

 private:
  uav::UavPathForm path_;
  double speed_;
};

class FleetProblem final : public Problem {
 public:
  // scenario (a fleet scenario file, required), waypoints (every vehicle's W), time_samples (M).
  static OptionSet options();
  explicit FleetProblem(const Options& options);
  // The problem over `selection` (empty: every vehicle free), the vehicles not free held at
  // `fixed` (a whole fleet's vector; empty: the middle of every vehicle's bounds).
  FleetProblem(std::shared_ptr<const FleetModel> model, Selection selection, Vector fixed);
  // The same, with the world and geo of the reports already described (a part's parent's).
  FleetProblem(std::shared_ptr<const FleetModel> model, Selection selection, Vector fixed,
               std::shared_ptr<const nlohmann::json> world,
               std::shared_ptr<const nlohmann::json> geo);
  FleetProblem(const FleetProblem&) = delete;
  FleetProblem& operator=(const FleetProblem&) = delete;

  std::string name() const override { return "uav_fleet"; }
  std::string extra_info() const override;
  const Bounds& bounds() const override { return bounds_; }
  double evaluate(ConstVectorRef x) const override { return form_.cost(x); }

  bool has_gradient() const override { return true; }
  double evaluate_with_gradient(ConstVectorRef x, VectorRef gradient) const override {
    return form_.cost_and_gradient(x, gradient);
  }

  bool has_constraints() const override { return true; }
  Eigen::Index constraint_count() const override { return form_.constraint_count(); }
  bool has_constraint_derivatives() const override { return true; }
  ConstrainedValue evaluate_constrained(ConstVectorRef x, VectorRef constraints) const override {
    return form_.constrained(x, constraints, nullptr, nullptr);
  }
  ConstrainedValue evaluate_constrained_with_derivatives(ConstVectorRef x, VectorRef constraints,
                                                         VectorRef objective_gradient,
                                                         double* jacobian) const override {
    return form_.constrained(x, constraints, objective_gradient.data(), jacobian);
  }
  bool has_sparse_constraint_jacobian() const override { return true; }
  std::vector<JacobianEntry> constraint_jacobian_structure() const override {
    return form_.jacobian_structure();
  }
  ConstrainedValue evaluate_constrained_with_sparse_jacobian(ConstVectorRef x,
                                                             VectorRef constraints,
                                                             VectorRef objective_gradient,
                                                             VectorRef values) const override {
    return form_.constrained_sparse(x, constraints, objective_gradient, values);
  }
  Vector canonical_point(ConstVectorRef x) const override { return form_.canonical_point(x); }

  // Only for a single vehicle flying alone (a one-vehicle fleet, or part() with no other vehicle
  // active), where the cost is uav_path's and decomposes.
  const PathForm* path_form() const override { return path_form_.get(); }

  nlohmann::json report(ConstVectorRef x) const override;
  // {"vehicles": [{"name", "waypoints": [[x, y, z], ...], "speed"}, ...]}: every vehicle, in the
  // scenario's order, its W waypoints (start and goal excluded) in world coordinates and its
  // speed (km/s), as a report's "vehicles" hold them; what `evaluate --mission` builds from a
  // fleet's flight plans. The waypoints are flown in the given order: a waypoint whose u, back
  // from x and y, falls behind the one before by rounding alone (up to 1 mm) takes its u, so
  // that ties in u stay in order. Refused (a usage error naming the vehicle) in any other form.
  bool can_import() const override {
    return form_.free_vehicles().size() == model_->vehicles.size();
  }
  Vector import_point(const nlohmann::json& description) const override;
  std::optional<double> best_known_cost() const override;

  const FleetForm& form() const { return form_; }
  std::shared_ptr<const FleetModel> model() const { return model_; }
  // Vehicle k alone over its block, the others held at `full` (a whole fleet's vector); the
  // vehicles in `others` fly too, fixed, and tie k through their pairs' rows.
  std::unique_ptr<FleetProblem> part(int k, ConstVectorRef full,
                                     const std::vector<int>& others) const;
  // This problem with only the separation rows of the pairs flagged in `sampled` (K·K flags,
  // Selection::sampled), for a planner that screens out the pairs far apart.
  std::unique_ptr<FleetProblem> screened(std::vector<bool> sampled) const;

 private:
  std::shared_ptr<const FleetModel> model_;
  FleetForm form_;
  Bounds bounds_;
  std::unique_ptr<VehiclePathForm> path_form_;
  // What every report adds (the world, geo), computed once and shared with the parts.
  std::shared_ptr<const nlohmann::json> world_, geo_;
};

}  // namespace columba::fleet
