#include "columba/result.hpp"

#include <array>
#include <fstream>
#include <utility>

#include "columba/error.hpp"

namespace columba {

namespace {
constexpr std::array<std::pair<StopReason, const char*>, 9> kStopReasonNames{{
    {StopReason::finished, "finished"},
    {StopReason::converged, "converged"},
    {StopReason::evaluations, "evaluations"},
    {StopReason::iterations, "iterations"},
    {StopReason::seconds, "seconds"},
    {StopReason::target, "target"},
    {StopReason::observer, "observer"},
    {StopReason::roundoff_limited, "roundoff_limited"},
    {StopReason::failure, "failure"},
}};
}  // namespace

const char* to_string(StopReason reason) {
  for (const auto& [r, name] : kStopReasonNames)
    if (r == reason) return name;
  return "?";
}

StopReason stop_reason_from_string(const std::string& text) {
  for (const auto& [r, name] : kStopReasonNames)
    if (text == name) return r;
  throw Error("unknown stop reason '" + text + "'");
}

nlohmann::json to_json(const TraceRow& row) {
  nlohmann::json j = {
      {"iteration", row.iteration}, {"evaluations", row.evaluations}, {"best_cost", row.best_cost}};
  if (row.population > 0) j["population"] = row.population;
  if (!row.phase.empty()) j["phase"] = row.phase;
  return j;
}

nlohmann::json to_json(const std::vector<TraceRow>& trace) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& row : trace) rows.push_back(to_json(row));
  return rows;
}

std::vector<TraceRow> trace_from_json(const nlohmann::json& json) {
  std::vector<TraceRow> trace;
  for (const auto& j : json) {
    TraceRow row;
    row.iteration = j.at("iteration").get<std::int64_t>();
    row.evaluations = j.at("evaluations").get<std::int64_t>();
    row.best_cost = j.at("best_cost").is_null() ? std::numeric_limits<double>::infinity()
                                                : j.at("best_cost").get<double>();
    row.population = j.value("population", std::int64_t{0});
    row.phase = j.value("phase", std::string{});
    trace.push_back(std::move(row));
  }
  return trace;
}

void write_trace_csv(const std::vector<TraceRow>& trace, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw Error("cannot write trace file '" + path + "'");
  out.precision(17);
  out << "iteration,evaluations,best_cost,population,phase\n";
  for (const auto& row : trace)
    out << row.iteration << ',' << row.evaluations << ',' << row.best_cost << ',' << row.population
        << ',' << row.phase << '\n';
  if (!out) throw Error("error while writing trace file '" + path + "'");
}

}  // namespace columba
