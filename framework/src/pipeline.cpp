#include "columba/pipeline.hpp"

#include <algorithm>
#include <chrono>
#include <limits>

#include "columba/error.hpp"
#include "columba/random.hpp"

namespace columba {

namespace {

std::string trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\n");
  if (first == std::string::npos) return {};
  return text.substr(first, text.find_last_not_of(" \t\n") - first + 1);
}

StageSpec stage_from_json(const nlohmann::json& json, const std::string& where) {
  if (json.is_string()) return {json.get<std::string>(), nlohmann::json::object(), {}};
  if (!json.is_object() || !json.contains("solver") || !json["solver"].is_string())
    throw usage_error(where + ": a stage must be a solver name or an object with a \"solver\" key");
  StageSpec stage;
  stage.solver = json["solver"].get<std::string>();  // before "budget", which sorts first
  for (const auto& [key, value] : json.items()) {
    if (key == "solver") {
      stage.solver = value.get<std::string>();
    } else if (key == "options") {
      if (!value.is_object()) throw usage_error(where + ": stage \"options\" must be an object");
      stage.options = value;
    } else if (key == "budget") {
      stage.budget = budget_from_json(value, where + " (stage '" + stage.solver + "')");
    } else {
      throw usage_error(where + ": unknown stage key \"" + key +
                        "\"; valid keys: solver, options, budget");
    }
  }
  return stage;
}

}  // namespace

std::string PipelineSpec::text() const {
  std::string all;
  for (const auto& stage : stages) all += (all.empty() ? "" : " -> ") + stage.solver;
  return all;
}

PipelineSpec parse_pipeline(const std::string& text) {
  PipelineSpec spec;
  std::size_t begin = 0;
  for (;;) {
    const auto arrow = text.find("->", begin);
    const std::string name = trim(text.substr(begin, arrow == std::string::npos ? std::string::npos : arrow - begin));
    if (name.empty()) throw usage_error("pipeline '" + text + "' has an empty stage");
    spec.stages.push_back({name, nlohmann::json::object(), {}});
    if (arrow == std::string::npos) break;
    begin = arrow + 2;
  }
  return spec;
}

PipelineSpec pipeline_from_json(const nlohmann::json& json, const std::string& where) {
  PipelineSpec spec;
  const nlohmann::json* stages = &json;
  if (json.is_object()) {
    for (const auto& [key, value] : json.items())
      if (key != "stages" && key != "budget")
        throw usage_error(where + ": unknown pipeline key \"" + key + "\"; valid keys: stages, budget");
    if (!json.contains("stages")) throw usage_error(where + ": missing key \"stages\"");
    stages = &json["stages"];
    if (json.contains("budget")) spec.budget = budget_from_json(json["budget"], where);
  } else if (json.is_string()) {
    return parse_pipeline(json.get<std::string>());
  }
  if (!stages->is_array() || stages->empty())
    throw usage_error(where + ": \"stages\" must be a non-empty array");
  for (const auto& stage : *stages) spec.stages.push_back(stage_from_json(stage, where));
  return spec;
}

nlohmann::json to_json(const PipelineSpec& spec) {
  nlohmann::json stages = nlohmann::json::array();
  for (const auto& s : spec.stages)
    stages.push_back({{"solver", s.solver}, {"options", s.options}, {"budget", to_json(s.budget)}});
  return {{"stages", stages}, {"budget", to_json(spec.budget)}};
}

void apply_stage_options(PipelineSpec& spec, const nlohmann::json& key_values) {
  for (const auto& [key, value] : key_values.items()) {
    if (spec.stages.size() == 1) {
      spec.stages.front().options[key] = value;
      continue;
    }
    const auto dot = key.rfind('.');
    if (dot == std::string::npos)
      throw usage_error("--solver-opt " + key + ": the pipeline '" + spec.text() +
                        "' has several stages; name the stage, e.g. 1." + key + " or " +
                        spec.stages.front().solver + "." + key);
    const std::string stage_name = key.substr(0, dot);
    const std::string option = key.substr(dot + 1);
    bool applied = false;
    for (std::size_t i = 0; i < spec.stages.size(); ++i) {
      if (stage_name == std::to_string(i + 1) || stage_name == spec.stages[i].solver) {
        spec.stages[i].options[option] = value;
        applied = true;
      }
    }
    if (!applied)
      throw usage_error("--solver-opt " + key + ": no stage '" + stage_name + "' in pipeline '" +
                        spec.text() + "' (use a 1-based index or a solver name)");
  }
}

namespace {

Budget remaining_of(const Budget& total, std::int64_t evaluations_used, double seconds_used) {
  Budget left = total;
  if (left.evaluations) left.evaluations = *left.evaluations - evaluations_used;
  if (left.seconds) left.seconds = *left.seconds - seconds_used;
  // left.iterations stays whole: each stage gets it, as solvers count iterations differently
  return left;
}

void append_trace(std::vector<TraceRow>& all, const Result& stage, const std::string& solver,
                  bool label_phase, std::int64_t evaluation_offset, std::int64_t iteration_offset) {
  const double best_before = all.empty() ? std::numeric_limits<double>::infinity() : all.back().best_cost;
  for (TraceRow row : stage.trace) {
    row.iteration += iteration_offset;
    row.evaluations += evaluation_offset;
    row.best_cost = std::min(row.best_cost, best_before);
    if (label_phase && row.phase.empty()) row.phase = solver;
    all.push_back(std::move(row));
  }
}

}  // namespace

PipelineResult run_pipeline(const Registry& registry, const Problem& problem,
                            const PipelineSpec& spec, const RunSettings& settings) {
  if (spec.stages.empty()) throw usage_error("empty pipeline");
  std::vector<std::shared_ptr<Solver>> solvers;
  for (std::size_t k = 0; k < spec.stages.size(); ++k) {
    solvers.push_back(registry.make_solver(spec.stages[k].solver, spec.stages[k].options));
    check_requirements(*solvers.back(), problem, k > 0);
  }
  const Budget total = spec.budget.tightened_by(settings.budget);
  const auto clock_start = std::chrono::steady_clock::now();
  PipelineResult out;
  Result& result = out.result;
  result.best_cost = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < spec.stages.size(); ++k) {
    const double used = std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start).count();
    const Budget left = remaining_of(total, result.evaluations, used);
    if ((left.evaluations && *left.evaluations <= 0) || (left.seconds && *left.seconds <= 0)) break;
    if (k > 0 && total.target && result.best_cost <= *total.target) break;
    RunSettings stage_settings = settings;
    stage_settings.seed = k == 0 ? settings.seed : derive_seed(settings.seed, {"stage"}, k);
    stage_settings.budget = spec.stages[k].budget.tightened_by(left);
    std::vector<Vector> start;
    if (k > 0) start.push_back(result.best_x);
    const Result stage = run_solver(problem, *solvers[k], start, stage_settings);

    StageResult record;
    record.solver = spec.stages[k].solver;
    record.version = registry.find(ComponentKind::solver, record.solver).version;
    record.options = registry.resolve_options(ComponentKind::solver, record.solver,
                                              spec.stages[k].options).json();
    record.cost_in = result.best_cost;
    record.cost_out = stage.best_cost;
    record.evaluations = stage.evaluations;
    record.iterations = stage.iterations;
    record.seconds = stage.seconds;
    record.stop_reason = stage.stop_reason;
    out.stages.push_back(record);

    append_trace(result.trace, stage, record.solver, spec.stages.size() > 1, result.evaluations,
                 result.iterations);
    if (stage.best_cost < result.best_cost) {
      result.best_cost = stage.best_cost;
      result.best_x = stage.best_x;
    }
    result.evaluations += stage.evaluations;
    result.iterations += stage.iterations;
    result.stop_reason = stage.stop_reason;
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start).count();
  return out;
}

nlohmann::json to_json(const StageResult& stage) {
  auto finite_or_null = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  return {{"solver", stage.solver},
          {"version", stage.version},
          {"options", stage.options},
          {"cost_in", finite_or_null(stage.cost_in)},
          {"cost_out", finite_or_null(stage.cost_out)},
          {"evaluations", stage.evaluations},
          {"iterations", stage.iterations},
          {"seconds", stage.seconds},
          {"stop_reason", to_string(stage.stop_reason)}};
}

}  // namespace columba
