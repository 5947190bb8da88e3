#include "plot/data.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "columba/campaign/report_keys.hpp"
#include "columba/campaign/text_table.hpp"
#include "columba/error.hpp"
#include "path_output.hpp"
#include "plot/gnuplot.hpp"

namespace columba::cli {

namespace {

using Json = nlohmann::json;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::size_t index_of(std::vector<std::string>& list, const std::string& name) {
  const auto it = std::find(list.begin(), list.end(), name);
  if (it != list.end()) return static_cast<std::size_t>(it - list.begin());
  list.push_back(name);
  return list.size() - 1;
}

// The best cost after each iteration 1..length, carried forward past the end of the trace; NaN
// before the first row and where the cost was not finite.
std::vector<double> best_by_iteration(const Json& trace, std::int64_t length) {
  std::vector<double> best(static_cast<std::size_t>(length), kNaN);
  if (!trace.is_array()) return best;
  double current = kNaN;
  std::int64_t filled = 0;
  for (const auto& row : trace) {
    const std::int64_t it = row.value("iteration", std::int64_t{0});
    if (it < 1 || it > length) continue;
    for (; filled < it - 1; ++filled) best[static_cast<std::size_t>(filled)] = current;
    const auto& cost = row["best_cost"];
    current = cost.is_number() && std::isfinite(cost.get<double>()) ? cost.get<double>() : kNaN;
    best[static_cast<std::size_t>(it - 1)] = current;
    filled = it;
  }
  for (; filled < length; ++filled) best[static_cast<std::size_t>(filled)] = current;
  return best;
}

std::int64_t trace_length(const Json& trace) {
  std::int64_t length = 0;
  if (trace.is_array())
    for (const auto& row : trace)
      length = std::max(length, row.value("iteration", std::int64_t{0}));
  return length;
}

// Linear interpolation between order statistics (R's type 7).
double quantile(std::vector<double> sorted_values, double q) {
  const double h = q * static_cast<double>(sorted_values.size() - 1);
  const auto low = static_cast<std::size_t>(std::floor(h));
  const std::size_t high = std::min(low + 1, sorted_values.size() - 1);
  return sorted_values[low] +
         (h - static_cast<double>(low)) * (sorted_values[high] - sorted_values[low]);
}

ConvergenceCurve convergence(std::size_t pipeline, const std::vector<const Json*>& runs) {
  ConvergenceCurve curve;
  curve.pipeline = pipeline;
  curve.runs = runs.size();
  std::int64_t length = 0;
  for (const Json* r : runs) length = std::max(length, trace_length((*r)["trace"]));
  std::vector<std::vector<double>> per_run;
  for (const Json* r : runs) per_run.push_back(best_by_iteration((*r)["trace"], length));
  for (std::int64_t it = 1; it <= length; ++it) {
    std::vector<double> values;
    for (const auto& run : per_run)
      if (const double v = run[static_cast<std::size_t>(it - 1)]; !std::isnan(v))
        values.push_back(v);
    if (values.empty()) continue;
    std::sort(values.begin(), values.end());
    double sum = 0;
    for (const double v : values) sum += v;
    curve.iteration.push_back(it);
    curve.mean.push_back(sum / static_cast<double>(values.size()));
    curve.median.push_back(quantile(values, 0.5));
    curve.q25.push_back(quantile(values, 0.25));
    curve.q75.push_back(quantile(values, 0.75));
  }
  return curve;
}

// Iterations where the trace's phase changes (from one named phase to another).
void add_phase_starts(const Json& trace, std::vector<PhaseStart>& phases) {
  if (!trace.is_array()) return;
  std::string previous;
  for (const auto& row : trace) {
    const std::string phase = row.value("phase", std::string());
    if (!previous.empty() && !phase.empty() && phase != previous) {
      const PhaseStart start{row.value("iteration", std::int64_t{0}), phase};
      const bool known = std::any_of(phases.begin(), phases.end(), [&](const PhaseStart& p) {
        return p.iteration == start.iteration && p.phase == start.phase;
      });
      if (!known) phases.push_back(start);
    }
    if (!phase.empty()) previous = phase;
  }
}

double cost_of(const Json& record) {
  const auto& cost = record["best_cost"];
  return cost.is_number() ? cost.get<double>() : std::numeric_limits<double>::infinity();
}

const Json* best_run(const std::vector<const Json*>& runs) {
  return *std::min_element(runs.begin(), runs.end(),
                           [](const Json* a, const Json* b) { return cost_of(*a) < cost_of(*b); });
}

std::vector<Point3D> points_of(const Json& vertices) {
  std::vector<Point3D> points;
  for (const auto& vertex : vertices)
    points.push_back({vertex[0].get<double>(), vertex[1].get<double>(), vertex[2].get<double>()});
  return points;
}

std::optional<BestPath> best_path(const PlotData& data, std::size_t pipeline,
                                  const std::vector<const Json*>& runs) {
  const Json* best = best_run(runs);
  if (!reports_path(*best)) return std::nullopt;
  BestPath path{pipeline, (*best)["run"].get<std::int64_t>(), cost_of(*best), {}, pipeline,
                "",       file_stem(data.pipelines[pipeline])};
  path.title = data.pipelines[pipeline] + " (run " + std::to_string(path.run) +
               ", J = " + campaign::format_number(path.cost, 6) + ")";
  path.vertices =
      points_of(path_from_report((*best)["report"], (*best).value("problem", std::string())));
  return path;
}

std::optional<BestFleet> best_fleet(std::size_t pipeline, const std::vector<const Json*>& runs) {
  const Json* best = best_run(runs);
  if (!reports_fleet(*best)) return std::nullopt;
  const Json& report = (*best)["report"];
  const std::string problem = (*best).value("problem", std::string());
  BestFleet fleet{pipeline,
                  (*best)["run"].get<std::int64_t>(),
                  cost_of(*best),
                  report.value(campaign::report_keys::separation, 0.0),
                  {}};
  for (const Json& vehicle : report[campaign::report_keys::vehicles]) {
    const std::string name = vehicle.value("name", std::string());
    if (!vehicle.contains("speed") || !vehicle["speed"].is_number() ||
        !(vehicle["speed"].get<double>() > 0))
      throw usage_error("the report of a " + problem + " run: vehicle '" + name +
                        "' has no positive \"speed\" (km/s)");
    fleet.vehicles.push_back(
        {name, vehicle["speed"].get<double>(), points_of(path_from_report(vehicle, problem))});
  }
  return fleet;
}

World world_of(const std::string& label, const std::vector<const Json*>& records,
               const std::map<std::string, World>& worlds) {
  if (const auto it = worlds.find(label); it != worlds.end()) return it->second;
  for (const Json* r : records) {
    const auto& report = (*r)["report"];
    if (report.is_object() && report.contains(campaign::report_keys::world))
      return world_from_json(report[campaign::report_keys::world],
                             "the report of " + label + "'s records");
  }
  return {};
}

}  // namespace

bool reports_fleet(const Json& record) {
  const auto& report = record["report"];
  return report.is_object() && report.contains(campaign::report_keys::vehicles) &&
         report[campaign::report_keys::vehicles].is_array() &&
         !report[campaign::report_keys::vehicles].empty();
}

ProblemPlots fleet_view(const PlotData& data, const ProblemPlots& problem, const BestFleet& fleet) {
  const std::string& pipeline = data.pipelines[fleet.pipeline];
  ProblemPlots view;
  view.label = problem.label;
  view.stem = problem.stem + "__" + file_stem(pipeline);
  view.subject = "Every vehicle of " + pipeline + "'s best run (run " + std::to_string(fleet.run) +
                 ", J = " + campaign::format_number(fleet.cost, 6) + ")";
  view.world = problem.world;
  for (std::size_t k = 0; k < fleet.vehicles.size(); ++k) {
    const FleetVehicle& v = fleet.vehicles[k];
    BestPath path{fleet.pipeline, fleet.run, fleet.cost, v.path, k, "", file_stem(v.name)};
    path.title = v.name + " (" + campaign::format_number(1000 * v.speed, 4) + " m/s, lands at " +
                 campaign::format_number(arrival_time(v), 5) + " s)";
    view.paths.push_back(std::move(path));
  }
  return view;
}

bool reports_path(const Json& record) {
  namespace keys = campaign::report_keys;
  const auto& report = record["report"];
  return report.is_object() && (report.contains(keys::path) ||
                                (report.contains(keys::waypoints) && report.contains(keys::start) &&
                                 report.contains(keys::goal)));
}

PlotData collect_plot_data(const std::vector<Json>& records,
                           const std::map<std::string, World>& worlds) {
  PlotData data;
  std::vector<std::string> problems;
  std::map<std::pair<std::size_t, std::size_t>, std::vector<const Json*>> groups;
  for (const auto& record : records) {
    if (!record.contains("problem_label") || !record.contains("pipeline_label"))
      throw usage_error(
          "a result record without problem_label and pipeline_label (not written by "
          "`columba bench`)");
    const std::size_t p = index_of(problems, record["problem_label"].get<std::string>());
    const std::size_t s = index_of(data.pipelines, record["pipeline_label"].get<std::string>());
    groups[{p, s}].push_back(&record);
  }
  for (std::size_t p = 0; p < problems.size(); ++p) {
    ProblemPlots plots;
    plots.label = problems[p];
    plots.stem = file_stem(plots.label);
    plots.subject = "Best path of each pipeline";
    std::vector<const Json*> all;
    for (std::size_t s = 0; s < data.pipelines.size(); ++s) {
      const auto it = groups.find({p, s});
      if (it == groups.end()) continue;
      plots.curves.push_back(convergence(s, it->second));
      add_phase_starts((*it->second.front())["trace"], plots.phases);
      if (auto path = best_path(data, s, it->second)) plots.paths.push_back(std::move(*path));
      if (auto fleet = best_fleet(s, it->second)) plots.fleets.push_back(std::move(*fleet));
      all.insert(all.end(), it->second.begin(), it->second.end());
    }
    std::sort(plots.phases.begin(), plots.phases.end(),
              [](const PhaseStart& a, const PhaseStart& b) { return a.iteration < b.iteration; });
    plots.world = world_of(plots.label, all, worlds);
    data.problems.push_back(std::move(plots));
  }
  return data;
}

}  // namespace columba::cli
