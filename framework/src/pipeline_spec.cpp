// The pipeline's specification: its text and JSON forms, and command-line options per stage.

#include "columba/pipeline_spec.hpp"

#include <exception>
#include <sstream>
#include <string>

#include "columba/error.hpp"

namespace columba {

namespace {

std::string trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\n");
  if (first == std::string::npos) return {};
  return text.substr(first, text.find_last_not_of(" \t\n") - first + 1);
}

constexpr int kMaxStarts = 1000;

// A stage setting ("starts", "from") from JSON (an integer) or the command line (its text), in
// [1, highest].
int parse_setting(const nlohmann::json& value, const std::string& where, const char* key,
                  int highest) {
  long long number = 0;
  bool ok = value.is_number_integer();
  if (ok) number = value.get<long long>();
  if (value.is_string()) {
    const std::string text = value.get<std::string>();
    std::size_t used = 0;
    try {
      number = std::stoll(text, &used);
      ok = used == text.size();
    } catch (const std::exception&) {
      ok = false;
    }
  }
  if (!ok || number < 1 || number > highest)
    throw usage_error(where + ": \"" + key + "\" must be an integer in [1, " +
                      std::to_string(highest) + "], got " + value.dump());
  return static_cast<int>(number);
}

int parse_starts(const nlohmann::json& value, const std::string& where) {
  return parse_setting(value, where, "starts", kMaxStarts);
}

// "from" names an earlier stage; that it is earlier is checked with the whole pipeline.
int parse_from(const nlohmann::json& value, const std::string& where) {
  return parse_setting(value, where, "from", kMaxStarts);
}

void check_sources(const PipelineSpec& spec, const std::string& where) {
  for (std::size_t i = 0; i < spec.stages.size(); ++i)
    if (spec.stages[i].from >= static_cast<int>(i) + 1)
      throw usage_error(where + ": stage " + std::to_string(i + 1) + " ('" + spec.stages[i].solver +
                        "'): \"from\" must name an earlier stage (1 to " + std::to_string(i) +
                        "), got " + std::to_string(spec.stages[i].from));
}

StageSpec stage_from_json(const nlohmann::json& json, const std::string& where) {
  if (json.is_string()) return {json.get<std::string>(), nlohmann::json::object(), {}, 1};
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
    } else if (key == "starts") {
      stage.starts = parse_starts(value, where + " (stage '" + stage.solver + "')");
    } else if (key == "from") {
      stage.from = parse_from(value, where + " (stage '" + stage.solver + "')");
    } else {
      throw usage_error(where + ": unknown stage key \"" + key +
                        "\"; valid keys: solver, options, budget, starts, from");
    }
  }
  return stage;
}

// The settings a stage of the text form may carry: the JSON form's budget keys, "starts" and
// "from".
const char* const kStageSettings = "evaluations, iterations, seconds, target, starts, from";

bool is_stage_setting(const std::string& key) {
  return key == "evaluations" || key == "iterations" || key == "seconds" || key == "target" ||
         key == "starts" || key == "from";
}

// "NAME" or "NAME[KEY=VALUE,...]", read as the JSON form's stage {"solver": NAME, "budget":
// {...}, "starts": k}.
StageSpec stage_from_text(const std::string& text, const std::string& pipeline) {
  const std::string where = "pipeline '" + pipeline + "'";
  const auto open = text.find('[');
  if (open == std::string::npos && text.find(']') == std::string::npos)
    return {text, nlohmann::json::object(), {}, 1};
  const std::string name = trim(text.substr(0, open));
  if (open == std::string::npos || open == 0 || text.back() != ']' ||
      text.find_first_of("[]", open + 1) != text.size() - 1)
    throw usage_error(where + ": stage '" + text +
                      "': write its settings once, after the solver name: NAME[KEY=VALUE,...]");
  nlohmann::json stage = {{"solver", name}}, budget = nlohmann::json::object();
  std::istringstream items(text.substr(open + 1, text.size() - open - 2));
  for (std::string item; std::getline(items, item, ',');) {
    const auto equals = item.find('=');
    const std::string key = trim(item.substr(0, equals));
    const std::string value = equals == std::string::npos ? "" : trim(item.substr(equals + 1));
    const auto number = nlohmann::json::parse(value, nullptr, false);
    if (!is_stage_setting(key) || number.is_discarded() || !number.is_number())
      throw usage_error(where + ": stage '" + name + "': '" + trim(item) +
                        "' is not KEY=NUMBER with KEY one of " + kStageSettings);
    (key == "starts" || key == "from" ? stage[key] : budget[key]) = number;
  }
  if (!budget.empty()) stage["budget"] = budget;
  return stage_from_json(stage, where);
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
    const std::string name =
        trim(text.substr(begin, arrow == std::string::npos ? std::string::npos : arrow - begin));
    if (name.empty()) throw usage_error("pipeline '" + text + "' has an empty stage");
    spec.stages.push_back(stage_from_text(name, text));
    if (arrow == std::string::npos) break;
    begin = arrow + 2;
  }
  check_sources(spec, "pipeline '" + text + "'");
  return spec;
}

PipelineSpec pipeline_from_json(const nlohmann::json& json, const std::string& where) {
  PipelineSpec spec;
  const nlohmann::json* stages = &json;
  if (json.is_object()) {
    for (const auto& [key, value] : json.items())
      if (key != "stages" && key != "budget")
        throw usage_error(where + ": unknown pipeline key \"" + key +
                          "\"; valid keys: stages, budget");
    if (!json.contains("stages")) throw usage_error(where + ": missing key \"stages\"");
    stages = &json["stages"];
    if (json.contains("budget")) spec.budget = budget_from_json(json["budget"], where);
  } else if (json.is_string()) {
    return parse_pipeline(json.get<std::string>());
  }
  if (!stages->is_array() || stages->empty())
    throw usage_error(where + ": \"stages\" must be a non-empty array");
  for (const auto& stage : *stages) spec.stages.push_back(stage_from_json(stage, where));
  check_sources(spec, where);
  return spec;
}

nlohmann::json to_json(const PipelineSpec& spec) {
  nlohmann::json stages = nlohmann::json::array();
  for (const auto& s : spec.stages) {
    stages.push_back({{"solver", s.solver},
                      {"options", s.options},
                      {"budget", to_json(s.budget)},
                      {"starts", s.starts}});
    if (s.from != 0) stages.back()["from"] = s.from;
  }
  return {{"stages", stages}, {"budget", to_json(spec.budget)}};
}

namespace {

// "starts" and "from" are the pipeline's own stage settings, not solver options.
void set_stage_option(StageSpec& stage, const std::string& option, const nlohmann::json& value) {
  if (option == "starts") {
    stage.starts = parse_starts(value, "--solver-opt " + stage.solver + ".starts");
  } else if (option == "from") {
    stage.from = parse_from(value, "--solver-opt " + stage.solver + ".from");
  } else {
    stage.options[option] = value;
  }
}

}  // namespace

void apply_stage_options(PipelineSpec& spec, const nlohmann::json& key_values) {
  for (const auto& [key, value] : key_values.items()) {
    if (spec.stages.size() == 1) {
      set_stage_option(spec.stages.front(), key, value);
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
        set_stage_option(spec.stages[i], option, value);
        applied = true;
      }
    }
    if (!applied)
      throw usage_error("--solver-opt " + key + ": no stage '" + stage_name + "' in pipeline '" +
                        spec.text() + "' (use a 1-based index or a solver name)");
  }
  check_sources(spec, "--solver-opt");
}

}  // namespace columba
