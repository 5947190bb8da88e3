#include "view/page_data.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>

#include "columba/campaign/table.hpp"
#include "path_output.hpp"
#include "plot/data.hpp"
#include "plot/gnuplot.hpp"

namespace columba::cli {

namespace {

using Json = nlohmann::json;

// A convergence curve of thousands of iterations is drawn with at most this many points.
constexpr std::size_t kCurvePoints = 400;

// The report key of a fleet's vehicles (docs/plugins.md, "Several paths").
constexpr const char* kVehicles = "vehicles";

Json short_number(double value) {
  if (!std::isfinite(value)) return nullptr;
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return std::strtod(text, nullptr);
}

Json short_numbers(const std::vector<double>& values) {
  Json out = Json::array();
  for (const double v : values) out.push_back(short_number(v));
  return out;
}

Json point_json(const std::optional<std::array<double, 3>>& point) {
  if (!point) return nullptr;
  return short_numbers({(*point)[0], (*point)[1], (*point)[2]});
}

Json world_json(const World& world) {
  Json out = {{"terrain", nullptr},
              {"threats", Json::array()},
              {"start", point_json(world.start)},
              {"goal", point_json(world.goal)}};
  if (world.terrain) {
    Json rows = Json::array();
    for (const auto& row : world.terrain->heights()) rows.push_back(short_numbers(row));
    out["terrain"] = {{"x", short_numbers(world.terrain->xs())},
                      {"y", short_numbers(world.terrain->ys())},
                      {"z", std::move(rows)}};
  }
  for (const auto& t : world.threats)
    out["threats"].push_back(
        {{"x", short_number(t.x)}, {"y", short_number(t.y)}, {"radius", short_number(t.radius)}});
  return out;
}

// Every k-th iteration so that at most kCurvePoints remain, and always the last.
Json curve_json(const ConvergenceCurve& curve) {
  const std::size_t n = curve.iteration.size();
  const std::size_t step = std::max<std::size_t>(1, (n + kCurvePoints - 1) / kCurvePoints);
  Json out = {{"pipeline", curve.pipeline}, {"runs", curve.runs}};
  std::vector<std::size_t> kept;
  for (std::size_t k = 0; k < n; k += step) kept.push_back(k);
  if (n > 0 && kept.back() != n - 1) kept.push_back(n - 1);
  std::vector<std::int64_t> iteration;
  std::vector<double> median, q25, q75;
  for (const std::size_t i : kept) {
    iteration.push_back(curve.iteration[i]);
    median.push_back(curve.median[i]);
    q25.push_back(curve.q25[i]);
    q75.push_back(curve.q75[i]);
  }
  out["iteration"] = iteration;
  out["median"] = short_numbers(median);
  out["q25"] = short_numbers(q25);
  out["q75"] = short_numbers(q75);
  return out;
}

// The vertices of a path report (a run's, or one vehicle's of a fleet).
Json path_json(const Json& report, const std::string& problem) {
  Json path = Json::array();
  for (const auto& v : path_from_report(report, problem))
    path.push_back(short_numbers({v[0].get<double>(), v[1].get<double>(), v[2].get<double>()}));
  return path;
}

// object[key] when it is a number (shortened) or a boolean, else null.
Json scalar_or_null(const Json& object, const char* key) {
  if (!object.is_object() || !object.contains(key)) return nullptr;
  const Json& value = object[key];
  if (value.is_number()) return short_number(value.get<double>());
  return value.is_boolean() ? value : Json(nullptr);
}

double cost_of(const Json& record) {
  const auto& cost = record["best_cost"];
  return cost.is_number() ? cost.get<double>() : std::numeric_limits<double>::infinity();
}

Json run_json(const Json& record, std::size_t pipeline) {
  const auto& report = record["report"];
  return {{"pipeline", pipeline},
          {"run", record.value("run", std::int64_t{0})},
          {"cost", short_number(cost_of(record))},
          {"feasible", scalar_or_null(report, "feasible")},
          {"seconds", short_number(record.value("seconds", 0.0))},
          {"path", reports_path(record) ? path_json(report, record.value("problem", std::string()))
                                        : Json::array()}};
}

bool reports_fleet(const Json& record) {
  const auto& report = record["report"];
  return report.is_object() && report.contains(kVehicles) && report[kVehicles].is_array();
}

Json vehicle_json(const Json& vehicle, std::size_t k, const std::string& problem) {
  const bool named = vehicle.is_object() && vehicle.contains("name") && vehicle["name"].is_string();
  return {{"name", named ? vehicle["name"].get<std::string>() : "vehicle " + std::to_string(k)},
          {"colour", pipeline_colour(k)},
          {"speed", scalar_or_null(vehicle, "speed")},
          {"arrival_time", scalar_or_null(vehicle, "arrival_time")},
          {"feasible", scalar_or_null(vehicle, "feasible")},
          {"path", path_json(vehicle, problem)}};
}

// The fleet of the problem's least-cost run among those that report vehicles (the first of
// equals); null when none does. "run" indexes the problem's runs, in file order as add_runs
// lists them.
Json fleet_json(const std::vector<Json>& records, const std::string& label) {
  const Json* best = nullptr;
  std::size_t best_index = 0, index = 0;
  for (const auto& record : records) {
    if (record["problem_label"] != label) continue;
    if (reports_fleet(record) && (!best || cost_of(record) < cost_of(*best))) {
      best = &record;
      best_index = index;
    }
    ++index;
  }
  if (!best) return nullptr;
  const Json& report = (*best)["report"];
  const std::string problem = best->value("problem", std::string());
  Json vehicles = Json::array();
  for (std::size_t k = 0; k < report[kVehicles].size(); ++k)
    vehicles.push_back(vehicle_json(report[kVehicles][k], k, problem));
  return {{"run", best_index},
          {"separation", scalar_or_null(report, "separation")},
          {"min_separation", scalar_or_null(report, "min_separation")},
          {"vehicles", std::move(vehicles)}};
}

Json optional_number(const std::optional<double>& value) {
  return value ? short_number(*value) : Json(nullptr);
}

Json table_json(const campaign::CampaignTable& table, const std::string& problem,
                const std::vector<std::string>& pipelines) {
  Json rows = Json::array();
  for (const auto& row : table.rows) {
    if (row.problem != problem) continue;
    const auto index = std::find(pipelines.begin(), pipelines.end(), row.pipeline);
    rows.push_back({{"pipeline", index - pipelines.begin()},
                    {"runs", row.cost.count},
                    {"best", short_number(row.cost.best)},
                    {"median", short_number(row.cost.median)},
                    {"mean", short_number(row.cost.mean)},
                    {"ratio", optional_number(row.ratio_to_best)},
                    {"feasible", optional_number(row.feasible_share)},
                    {"seconds", short_number(row.seconds.mean)}});
  }
  return rows;
}

// The problem's runs in file order, and where each pipeline's best run is among them.
void add_runs(const ProblemPlots& plots, const std::vector<Json>& records,
              const std::vector<std::string>& pipelines, Json& problem) {
  problem["runs"] = Json::array();
  problem["best"] = Json::array();
  std::map<std::pair<std::size_t, std::int64_t>, std::size_t> index;
  for (const auto& record : records) {
    if (record["problem_label"] != plots.label) continue;
    const auto pipeline = static_cast<std::size_t>(
        std::find(pipelines.begin(), pipelines.end(), record["pipeline_label"]) -
        pipelines.begin());
    index.emplace(std::pair{pipeline, record.value("run", std::int64_t{0})},
                  problem["runs"].size());
    problem["runs"].push_back(run_json(record, pipeline));
  }
  for (const auto& best : plots.paths)
    problem["best"].push_back(
        {{"pipeline", best.pipeline}, {"index", index.at({best.pipeline, best.run})}});
}

Json best_known_cost(const std::vector<Json>& records, const std::string& label) {
  for (const auto& record : records)
    if (record["problem_label"] == label && record.contains("best_known_cost") &&
        record["best_known_cost"].is_number())
      return short_number(record["best_known_cost"].get<double>());
  return nullptr;
}

}  // namespace

Json view_page_data(const std::vector<Json>& records, const std::string& title) {
  const PlotData plots = collect_plot_data(records, {});
  const campaign::CampaignTable table = campaign::build_table(records, "");
  Json data = {{"title", title}, {"pipelines", Json::array()}, {"problems", Json::array()}};
  for (std::size_t k = 0; k < plots.pipelines.size(); ++k)
    data["pipelines"].push_back({{"label", plots.pipelines[k]}, {"colour", pipeline_colour(k)}});
  for (const auto& problem_plots : plots.problems) {
    Json problem = {{"label", problem_plots.label},
                    {"name", problem_plots.world.name},
                    {"description", problem_plots.world.description},
                    {"best_known_cost", best_known_cost(records, problem_plots.label)},
                    {"world", world_json(problem_plots.world)},
                    {"curves", Json::array()},
                    {"table", table_json(table, problem_plots.label, plots.pipelines)},
                    {"fleet", fleet_json(records, problem_plots.label)}};
    for (const auto& curve : problem_plots.curves) problem["curves"].push_back(curve_json(curve));
    add_runs(problem_plots, records, plots.pipelines, problem);
    data["problems"].push_back(std::move(problem));
  }
  return data;
}

}  // namespace columba::cli
