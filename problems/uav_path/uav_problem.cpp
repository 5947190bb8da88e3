#include "uav_problem.hpp"

#include <cmath>

#include "bundled_maps.hpp"
#include "columba/error.hpp"
#include "constraints.hpp"
#include "cost.hpp"
#include "geo.hpp"
#include "gradient.hpp"
#include "least_squares.hpp"
#include "path.hpp"
#include "report.hpp"
#include "scenario.hpp"
#include "world.hpp"

namespace columba::uav {

Bounds decision_bounds(const Model& m) {
  const Eigen::Index w = m.waypoints;
  Bounds b{Vector(3 * w), Vector(3 * w)};
  b.lower << Vector::Zero(w), Vector::Constant(w, -m.scenario.half_width),
      Vector::Constant(w, m.scenario.z_min);
  b.upper << Vector::Constant(w, m.track_length), Vector::Constant(w, m.scenario.half_width),
      Vector::Constant(w, m.scenario.z_max);
  return b;
}

OptionSet UavPathProblem::options() {
  const std::vector<std::string> maps = bundled_map_names();
  return OptionSet()
      .choice("map", maps.front(), maps, "bundled map (used unless scenario is given)")
      .text("scenario", "",
            "scenario JSON file (format: problems/uav_path/README.md); overrides map")
      .optional_integer("waypoints", 1, 100000, "number of waypoints W (overrides the scenario's)")
      .boolean("order_constraints", true,
               "the constrained form holds the waypoints' order along the track (u_i <= u_i+1)");
}

Model model_from_options(const Options& options) {
  const std::string file = options.text("scenario");
  Scenario scenario = file.empty() ? parse_scenario(bundled_map(options.text("map")),
                                                    "bundled map '" + options.text("map") + "'")
                                   : load_scenario_file(file);
  std::optional<int> waypoints;
  if (options.has("waypoints")) waypoints = static_cast<int>(options.integer("waypoints"));
  return build_model(std::move(scenario), waypoints);
}

UavPathProblem::UavPathProblem(const Options& options)
    : UavPathProblem(model_from_options(options), options.boolean("order_constraints")) {}

UavPathProblem::UavPathProblem(Model model, bool order_constraints)
    : model_(std::move(model)),
      order_constraints_(order_constraints),
      bounds_(decision_bounds(model_)),
      path_form_(std::make_unique<UavPathForm>(model_)),
      world_(describe_world(model_)),
      geo_(describe_geo(model_)) {}

std::string UavPathProblem::extra_info() const {
  return name() + ", " + model_.scenario.name + ", W = " + std::to_string(model_.waypoints) + ", " +
         std::to_string(model_.threat_count()) + " threats";
}

double UavPathProblem::evaluate(ConstVectorRef x) const { return cost(model_, x.data()); }

double UavPathProblem::evaluate_with_gradient(ConstVectorRef x, VectorRef gradient) const {
  return cost_and_gradient(model_, x.data(), gradient.data());
}

Eigen::Index UavPathProblem::constraint_count() const {
  return uav::constraint_count(model_, order_constraints_);
}

ConstrainedValue UavPathProblem::evaluate_constrained(ConstVectorRef x, VectorRef g) const {
  return uav::evaluate_constrained(model_, x.data(), order_constraints_, g.data(), nullptr,
                                   nullptr);
}

ConstrainedValue UavPathProblem::evaluate_constrained_with_derivatives(ConstVectorRef x,
                                                                       VectorRef g,
                                                                       VectorRef objective_gradient,
                                                                       double* jacobian) const {
  return uav::evaluate_constrained(model_, x.data(), order_constraints_, g.data(),
                                   objective_gradient.data(), jacobian);
}

std::vector<JacobianEntry> UavPathProblem::constraint_jacobian_structure() const {
  if (!order_constraints_) return Problem::constraint_jacobian_structure();
  return jacobian_structure(model_, order_constraints_);
}

std::vector<JacobianEntry> UavPathProblem::lagrangian_hessian_structure() const {
  if (!order_constraints_) return {};
  return uav::lagrangian_hessian_structure(model_);
}

ConstrainedValue UavPathProblem::evaluate_constrained_with_sparse_jacobian(
    ConstVectorRef x, VectorRef g, VectorRef objective_gradient, VectorRef values) const {
  if (!order_constraints_)
    return Problem::evaluate_constrained_with_sparse_jacobian(x, g, objective_gradient, values);
  return evaluate_constrained_sparse(model_, x.data(), order_constraints_, g.data(),
                                     objective_gradient.data(), values.data());
}

Vector UavPathProblem::canonical_point(ConstVectorRef x) const {
  return sorted_along_track(model_, x);
}

Eigen::Index UavPathProblem::residual_count() const { return uav::residual_count(model_); }

void UavPathProblem::residuals(ConstVectorRef x, VectorRef r, double* jacobian) const {
  uav::residuals(model_, x.data(), r.data(), jacobian);
}

nlohmann::json UavPathProblem::report(ConstVectorRef x) const {
  nlohmann::json metrics = uav::report(model_, x.data());
  metrics["world"] = world_;
  if (!geo_.is_null()) metrics["geo"] = geo_;
  return metrics;
}

Vector UavPathProblem::import_point(const nlohmann::json& description) const {
  const int w = model_.waypoints;
  const auto refuse = [w](const std::string& why) {
    return usage_error("problem 'uav_path': waypoints to import must be " + std::to_string(w) +
                       " points [x, y, z] (start and goal excluded): " + why);
  };
  if (!description.is_object() || !description.contains("waypoints") ||
      !description["waypoints"].is_array()) {
    throw refuse("expected {\"waypoints\": [[x, y, z], ...]}");
  }
  const nlohmann::json& points = description["waypoints"];
  if (points.size() != static_cast<std::size_t>(w)) {
    throw refuse("got " + std::to_string(points.size()) + " points");
  }
  Vector x(3 * w);
  for (int i = 0; i < w; ++i) {
    const nlohmann::json& p = points[static_cast<std::size_t>(i)];
    const bool numeric =
        p.is_array() && p.size() == 3 && p[0].is_number() && p[1].is_number() && p[2].is_number();
    if (!numeric) throw refuse("point " + std::to_string(i + 1) + " is not three numbers");
    world_to_frame(model_, p[0].get<double>(), p[1].get<double>(), x[i], x[w + i]);
    x[2 * w + i] = p[2].get<double>();
    if (!std::isfinite(x[i]) || !std::isfinite(x[w + i]) || !std::isfinite(x[2 * w + i])) {
      throw refuse("point " + std::to_string(i + 1) + " is not finite");
    }
  }
  keep_visiting_order(x, w);
  return x;
}

// A scenario's best known cost is that of its own W: the cost of a path changes with the number
// of its waypoints (J_l = Σ l_i² falls as segments shorten), so another W has none known.
std::optional<double> UavPathProblem::best_known_cost() const {
  if (model_.waypoints != model_.scenario.waypoints) return std::nullopt;
  return model_.scenario.best_known_cost;
}

}  // namespace columba::uav
