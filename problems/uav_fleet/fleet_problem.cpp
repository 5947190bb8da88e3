#include "fleet_problem.hpp"

#include <cmath>

#include "columba/error.hpp"
#include "fleet_report.hpp"
#include "geo.hpp"
#include "uav_problem.hpp"
#include "world.hpp"

namespace columba::fleet {

namespace {

std::shared_ptr<const FleetModel> model_from_options(const Options& o) {
  const std::string file = o.text("scenario");
  if (file.empty())
    throw usage_error(
        "problem 'uav_fleet': option 'scenario' is required: a fleet scenario file "
        "(format: problems/uav_fleet/README.md; examples/fleet/crossing.json)");
  std::optional<int> waypoints, samples;
  if (o.has("waypoints")) waypoints = static_cast<int>(o.integer("waypoints"));
  if (o.has("time_samples")) samples = static_cast<int>(o.integer("time_samples"));
  return std::make_shared<const FleetModel>(
      build_fleet_model(load_fleet_scenario_file(file), waypoints, samples));
}

// Every full vector of the fleet: each vehicle's waypoints in the middle of its bounds, at the
// middle of its speed range.
Vector middle_of_bounds(const FleetModel& m) {
  Vector x(m.dimension);
  for (int k = 0; k < m.vehicle_count(); ++k) {
    const Bounds b = uav::decision_bounds(m.vehicles[static_cast<std::size_t>(k)]);
    const SpeedRange& v = m.scenario.vehicles[static_cast<std::size_t>(k)].speed;
    x.segment(m.offsets[static_cast<std::size_t>(k)], b.dimension()) = (b.lower + b.upper) / 2;
    x[m.offsets[static_cast<std::size_t>(k)] + b.dimension()] = (v.min + v.max) / 2;
  }
  return x;
}

Bounds bounds_of(const FleetForm& form) {
  const FleetModel& m = form.model();
  Bounds bounds{Vector(form.dimension()), Vector(form.dimension())};
  for (const int k : form.free_vehicles()) {
    const Bounds b = uav::decision_bounds(m.vehicles[static_cast<std::size_t>(k)]);
    const SpeedRange& v = m.scenario.vehicles[static_cast<std::size_t>(k)].speed;
    bounds.lower.segment(form.column_of(k), b.dimension()) = b.lower;
    bounds.upper.segment(form.column_of(k), b.dimension()) = b.upper;
    bounds.lower[form.column_of(k) + b.dimension()] = v.min;
    bounds.upper[form.column_of(k) + b.dimension()] = v.max;
  }
  return bounds;
}

// The path form of a vehicle flying alone, or null.
std::unique_ptr<VehiclePathForm> path_form_of(const FleetForm& form) {
  const FleetModel& m = form.model();
  if (form.free_vehicles().size() != 1 || !form.pairs().empty()) return nullptr;
  const int k = form.free_vehicles().front();
  return std::make_unique<VehiclePathForm>(
      m.vehicles[static_cast<std::size_t>(k)],
      form.fixed()[m.offsets[static_cast<std::size_t>(k)] + m.speed_index(k)]);
}

nlohmann::json world_of(const FleetModel& m) {
  std::vector<const uav::Model*> models;
  for (const uav::Model& v : m.vehicles) models.push_back(&v);
  return uav::describe_shared_world(models);
}

}  // namespace

std::vector<Vector> VehiclePathForm::decision_to_waypoints(ConstVectorRef x) const {
  return path_.decision_to_waypoints(x.head(x.size() - 1));
}

Vector VehiclePathForm::waypoints_to_decision(const std::vector<Vector>& waypoints) const {
  const Vector path = path_.waypoints_to_decision(waypoints);
  Vector x(path.size() + 1);
  x << path, speed_;
  return x;
}

OptionSet FleetProblem::options() {
  return OptionSet()
      .text("scenario", "",
            "fleet scenario JSON file (format: problems/uav_fleet/README.md); required")
      .optional_integer("waypoints", 1, 100000, "every vehicle's number of waypoints W")
      .optional_integer("time_samples", 1, 100000,
                        "separation samples M per pair of vehicles (default: docs/spec.md §5.3)");
}

FleetProblem::FleetProblem(const Options& options)
    : FleetProblem(model_from_options(options), Selection{}, Vector()) {}

FleetProblem::FleetProblem(std::shared_ptr<const FleetModel> model, Selection selection,
                           Vector fixed)
    : FleetProblem(
          model, std::move(selection), std::move(fixed),
          std::make_shared<const nlohmann::json>(world_of(*model)),
          std::make_shared<const nlohmann::json>(uav::describe_geo(model->vehicles.front()))) {}

FleetProblem::FleetProblem(std::shared_ptr<const FleetModel> model, Selection selection,
                           Vector fixed, std::shared_ptr<const nlohmann::json> world,
                           std::shared_ptr<const nlohmann::json> geo)
    : model_(std::move(model)),
      form_(
          model_,
          selection.active.empty() ? Selection::all(model_->vehicle_count()) : std::move(selection),
          fixed.size() == 0 ? middle_of_bounds(*model_) : std::move(fixed)),
      bounds_(bounds_of(form_)),
      path_form_(path_form_of(form_)),
      world_(std::move(world)),
      geo_(std::move(geo)) {}

std::string FleetProblem::extra_info() const {
  std::string free;
  for (const int k : form_.free_vehicles())
    free +=
        (free.empty() ? "" : ", ") + model_->scenario.vehicles[static_cast<std::size_t>(k)].name;
  return name() + ", " + model_->scenario.world.name + ", " +
         std::to_string(model_->vehicle_count()) + " vehicles (free: " + free + "), " +
         std::to_string(model_->time_samples) + " time samples per pair";
}

nlohmann::json FleetProblem::report(ConstVectorRef x) const {
  nlohmann::json metrics = fleet_report(form_, x);
  metrics["world"] = *world_;
  if (!geo_->is_null()) metrics["geo"] = *geo_;
  return metrics;
}

namespace {

// Vehicle k's W waypoints of an import description, each three finite numbers.
std::vector<Vector> imported_waypoints(const nlohmann::json& points, int w,
                                       const std::string& key) {
  if (!points.is_array() || points.size() != static_cast<std::size_t>(w))
    throw usage_error("problem 'uav_fleet': " + key + " must be " + std::to_string(w) +
                      " points [x, y, z] (start and goal excluded), got " +
                      (points.is_array() ? std::to_string(points.size()) + " points"
                                         : std::string(points.type_name())));
  std::vector<Vector> waypoints;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const nlohmann::json& p = points[i];
    Vector v(3);
    for (std::size_t c = 0; c < 3 && p.is_array() && p.size() == 3 && p[c].is_number(); ++c)
      v[static_cast<Eigen::Index>(c)] = p[c].get<double>();
    if (!p.is_array() || p.size() != 3 || !p[0].is_number() || !p[1].is_number() ||
        !p[2].is_number() || !v.allFinite())
      throw usage_error("problem 'uav_fleet': " + key + "[" + std::to_string(i) +
                        "] is not three finite numbers");
    waypoints.push_back(std::move(v));
  }
  return waypoints;
}

}  // namespace

Vector FleetProblem::import_point(const nlohmann::json& description) const {
  const std::size_t count = model_->vehicles.size();
  if (!description.is_object() || !description.contains("vehicles") ||
      !description["vehicles"].is_array() || description["vehicles"].size() != count)
    throw usage_error(
        "problem 'uav_fleet' imports every vehicle's path at once, {\"vehicles\": [{" +
        std::string("\"name\", \"waypoints\", \"speed\"}, ...]} with ") + std::to_string(count) +
        " vehicles in the scenario's order; give --x FILE or the fleet's --mission");
  Vector x = form_.fixed();
  for (std::size_t k = 0; k < count; ++k) {
    const nlohmann::json& v = description["vehicles"][k];
    const std::string& name = model_->scenario.vehicles[k].name;
    const std::string key = "vehicles[" + std::to_string(k) + "]";
    if (!v.is_object() || v.value("name", std::string()) != name)
      throw usage_error("problem 'uav_fleet': " + key + " must be vehicle '" + name +
                        "' (the scenario's order)");
    if (!v.contains("speed") || !v["speed"].is_number() ||
        !std::isfinite(v["speed"].get<double>()) || !(v["speed"].get<double>() > 0))
      throw usage_error("problem 'uav_fleet': " + key + ".speed (vehicle '" + name +
                        "') must be a positive number of km/s");
    const uav::Model& model = model_->vehicles[k];
    Vector path = uav::UavPathForm(model).waypoints_to_decision(imported_waypoints(
        v.value("waypoints", nlohmann::json()), model.waypoints, key + ".waypoints"));
    uav::keep_visiting_order(path, model.waypoints);
    const int offset = model_->offsets[k];
    x.segment(offset, path.size()) = path;
    x[offset + model_->speed_index(static_cast<int>(k))] = v["speed"].get<double>();
  }
  return x;
}

std::optional<double> FleetProblem::best_known_cost() const {
  if (form_.free_vehicles().size() != model_->vehicles.size()) return std::nullopt;
  return model_->scenario.world.best_known_cost;
}

std::unique_ptr<FleetProblem> FleetProblem::part(int k, ConstVectorRef full,
                                                 const std::vector<int>& others) const {
  Selection selection{std::vector<bool>(model_->vehicles.size(), false),
                      std::vector<bool>(model_->vehicles.size(), false),
                      {}};
  selection.active[static_cast<std::size_t>(k)] = selection.free[static_cast<std::size_t>(k)] =
      true;
  for (const int other : others) selection.active[static_cast<std::size_t>(other)] = true;
  return std::make_unique<FleetProblem>(model_, std::move(selection), Vector(full), world_, geo_);
}

std::unique_ptr<FleetProblem> FleetProblem::screened(std::vector<bool> sampled) const {
  Selection selection = form_.selection();
  selection.sampled = std::move(sampled);
  return std::make_unique<FleetProblem>(model_, std::move(selection), form_.fixed(), world_, geo_);
}

}  // namespace columba::fleet
