#include "columba/campaign/ompl_log.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>

#include "columba/campaign/report_keys.hpp"
#include "columba/error.hpp"
#include "columba/result.hpp"

namespace columba::campaign {

namespace {

using Json = nlohmann::json;
using Runs = std::vector<const Json*>;

constexpr StopReason kStopReasons[] = {
    StopReason::finished,   StopReason::converged,        StopReason::evaluations,
    StopReason::iterations, StopReason::seconds,          StopReason::target,
    StopReason::observer,   StopReason::roundoff_limited, StopReason::failure};

std::string text(const Json& record, const char* key) {
  const auto it = record.find(key);
  if (it == record.end() || !it->is_string())
    throw usage_error(std::string("a result record has no \"") + key +
                      "\" (the file was not written by `columba bench`)");
  return it->get<std::string>();
}

// Shortest round-trip text; OMPL's parser reads "inf" and "nan" as missing values.
std::string real_text(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return "inf";
  char buffer[32];
  return std::string(buffer, std::to_chars(buffer, buffer + sizeof buffer, value).ptr);
}

std::optional<double> number(const Json* value) {
  if (value == nullptr || value->is_null()) return std::numeric_limits<double>::infinity();
  if (!value->is_number()) return std::nullopt;
  return value->get<double>();
}

const Json* field(const Json& record, const char* key) {
  const auto it = record.find(key);
  return it == record.end() ? nullptr : &*it;
}

const Json* report_value(const Json& record, const char* key) {
  const Json* report = field(record, "report");
  return report != nullptr && report->is_object() ? field(*report, key) : nullptr;
}

// A run property: its name and SQL type for the header, and its value in one record (nullopt
// when that record lacks it, which leaves the property out).
struct Property {
  std::string name, type;
  std::function<std::optional<std::string>(const Json&)> value;
};

std::optional<std::string> real_of(const Json* value) {
  const auto n = number(value);
  return n ? std::optional(real_text(*n)) : std::nullopt;
}

std::optional<std::string> integer_of(const Json* value) {
  if (value == nullptr || !value->is_number_integer()) return std::nullopt;
  return value->dump();
}

std::vector<Property> properties() {
  return {
      {"time", "REAL", [](const Json& r) { return real_of(field(r, "seconds")); }},
      {"solved", "BOOLEAN",
       [](const Json& r) -> std::optional<std::string> {
         const Json* feasible = report_value(r, report_keys::feasible);
         if (feasible != nullptr && feasible->is_boolean())
           return feasible->get<bool>() ? "1" : "0";
         const auto cost = number(field(r, "best_cost"));
         return cost && std::isfinite(*cost) ? "1" : "0";
       }},
      {"best cost", "REAL", [](const Json& r) { return real_of(field(r, "best_cost")); }},
      {"cost ratio to best known", "REAL",
       [](const Json& r) -> std::optional<std::string> {
         const auto best = number(field(r, "best_known_cost"));
         const auto cost = number(field(r, "best_cost"));
         if (field(r, "best_known_cost") == nullptr || !best || !cost || *best == 0 ||
             !std::isfinite(*best))
           return std::nullopt;
         return real_text(*cost / *best);
       }},
      {"solution length", "REAL",
       [](const Json& r) -> std::optional<std::string> {
         const Json* length = report_value(r, report_keys::path_length);
         return length != nullptr ? real_of(length) : std::nullopt;
       }},
      {"evaluations", "INTEGER", [](const Json& r) { return integer_of(field(r, "evaluations")); }},
      {"iterations", "INTEGER", [](const Json& r) { return integer_of(field(r, "iterations")); }},
      // 64-bit unsigned seeds do not fit SQLite's signed INTEGER.
      {"seed", "VARCHAR(24)",
       [](const Json& r) -> std::optional<std::string> {
         const Json* seed = field(r, "seed");
         if (seed == nullptr || !seed->is_number_integer()) return std::nullopt;
         return seed->dump();
       }},
      {"status", "ENUM",
       [](const Json& r) -> std::optional<std::string> {
         const Json* reason = field(r, "stop_reason");
         if (reason == nullptr || !reason->is_string()) return std::nullopt;
         const StopReason stop = stop_reason_from_string(reason->get<std::string>());
         const auto* at = std::find(std::begin(kStopReasons), std::end(kStopReasons), stop);
         return std::to_string(at - std::begin(kStopReasons));
       }},
  };
}

// The properties every run has, in the order above.
std::vector<Property> shared_properties(const Runs& runs) {
  std::vector<Property> kept;
  for (Property& p : properties())
    if (std::all_of(runs.begin(), runs.end(),
                    [&](const Json* r) { return p.value(*r).has_value(); }))
      kept.push_back(std::move(p));
  return kept;
}

std::string choose_problem(const std::vector<std::string>& labels, const std::string& wanted) {
  std::string known;
  for (const auto& l : labels) known += (known.empty() ? "" : ", ") + l;
  if (wanted.empty() && labels.size() == 1) return labels.front();
  if (!wanted.empty() && std::find(labels.begin(), labels.end(), wanted) != labels.end())
    return wanted;
  throw usage_error(wanted.empty() ? "an OMPL log holds one experiment, and this campaign has " +
                                         std::to_string(labels.size()) +
                                         " problems: choose one with "
                                         "--problem (" +
                                         known + ")"
                                   : "no problem labelled '" + wanted +
                                         "' in the results; they have: " + known);
}

std::size_t stage_count(const Json& record) {
  const Json* stages = field(record, "stages");
  return stages != nullptr && stages->is_array() ? stages->size() : 0;
}

// The pipeline's settings: the solver chain, then each stage's solver and options, from the run
// that got furthest (a stage the budget never reached is not recorded).
std::vector<std::string> common_properties(const Runs& runs) {
  const Json& record = **std::max_element(
      runs.begin(), runs.end(),
      [](const Json* a, const Json* b) { return stage_count(*a) < stage_count(*b); });
  std::vector<std::string> lines;
  if (const Json* solver = field(record, "solver"); solver != nullptr && solver->is_string())
    lines.push_back("pipeline = " + solver->get<std::string>());
  const Json* stages = field(record, "stages");
  for (std::size_t i = 0; i < stage_count(record); ++i) {
    const Json& stage = (*stages)[i];
    const std::string prefix = "stage " + std::to_string(i + 1);
    if (const Json* solver = field(stage, "solver"); solver != nullptr && solver->is_string())
      lines.push_back(prefix + " = " + solver->get<std::string>());
    if (const Json* options = field(stage, "options"); options != nullptr && options->is_object())
      for (const auto& [key, value] : options->items())
        lines.push_back(prefix + "." + key + " = " + value.dump());
  }
  return lines;
}

std::string setup_text(const Json& record) {
  std::string setup = "problem " + text(record, "problem");
  if (const Json* options = field(record, "options"); options != nullptr && options->is_object())
    if (const Json* problem = field(*options, "problem"); problem != nullptr)
      setup += " " + problem->dump();
  if (const Json* campaign = field(record, "campaign"); campaign != nullptr)
    setup += "\ncampaign " + campaign->dump();
  return setup;
}

// The runs' shared time budget, or 0.
double time_limit(const Runs& runs) {
  std::optional<double> limit;
  for (const Json* r : runs) {
    const Json* budget = field(*r, "budget");
    const Json* seconds =
        budget != nullptr && budget->is_object() ? field(*budget, "seconds") : nullptr;
    if (seconds == nullptr || !seconds->is_number()) return 0;
    if (limit && *limit != seconds->get<double>()) return 0;
    limit = seconds->get<double>();
  }
  return limit.value_or(0);
}

}  // namespace

void write_ompl_log(const std::vector<Json>& records, const std::string& problem,
                    std::ostream& out) {
  std::vector<std::string> problems, pipelines;
  for (const Json& r : records) {
    const std::string label = text(r, "problem_label");
    if (std::find(problems.begin(), problems.end(), label) == problems.end())
      problems.push_back(label);
  }
  if (problems.empty()) throw usage_error("the results hold no runs");
  const std::string chosen = choose_problem(problems, problem);
  Runs runs;
  for (const Json& r : records) {
    if (text(r, "problem_label") != chosen) continue;
    runs.push_back(&r);
    const std::string label = text(r, "pipeline_label");
    if (std::find(pipelines.begin(), pipelines.end(), label) == pipelines.end())
      pipelines.push_back(label);
  }
  const std::vector<Property> columns = shared_properties(runs);
  std::size_t most_runs = 0;
  double total_seconds = 0;
  for (const std::string& p : pipelines)
    most_runs = std::max<std::size_t>(
        most_runs, std::count_if(runs.begin(), runs.end(),
                                 [&](const Json* r) { return text(*r, "pipeline_label") == p; }));
  for (const Json* r : runs) total_seconds += number(field(*r, "seconds")).value_or(0);

  const Json& first = *runs.front();
  const Json* version = field(first, "columba_version");
  out << "Columba version "
      << (version != nullptr && version->is_string() ? version->get<std::string>() : "unknown")
      << "\nExperiment " << chosen << "\nRunning on unknown\nStarting at unknown\n<<<|\n"
      << setup_text(first) << "\n|>>>\n0 is the random seed\n"
      << real_text(time_limit(runs)) << " seconds per run\n0 MB per run\n"
      << most_runs << " runs per planner\n"
      << real_text(total_seconds) << " seconds spent to collect the data\n1 enum type\nstatus";
  for (const StopReason reason : kStopReasons) out << '|' << to_string(reason);
  out << '\n' << pipelines.size() << " planners\n";
  for (const std::string& pipeline : pipelines) {
    Runs own;
    for (const Json* r : runs)
      if (text(*r, "pipeline_label") == pipeline) own.push_back(r);
    const std::vector<std::string> common = common_properties(own);
    out << pipeline << '\n' << common.size() << " common properties\n";
    for (const std::string& line : common) out << line << '\n';
    out << columns.size() << " properties for each run\n";
    for (const Property& p : columns) out << p.name << ' ' << p.type << '\n';
    out << own.size() << " runs\n";
    for (const Json* r : own) {
      for (const Property& p : columns) out << *p.value(*r) << "; ";
      out << '\n';
    }
    out << ".\n";
  }
}

}  // namespace columba::campaign
