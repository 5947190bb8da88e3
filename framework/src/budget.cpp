#include "columba/budget.hpp"

#include <algorithm>
#include <cmath>

#include "columba/error.hpp"

namespace columba {

namespace {
template <class T>
std::optional<T> tighter(const std::optional<T>& a, const std::optional<T>& b) {
  if (!a) return b;
  if (!b) return a;
  return std::min(*a, *b);
}

template <class T>
nlohmann::json optional_json(const std::optional<T>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}
}  // namespace

Budget Budget::tightened_by(const Budget& other) const {
  Budget b;
  b.evaluations = tighter(evaluations, other.evaluations);
  b.iterations = tighter(iterations, other.iterations);
  b.seconds = tighter(seconds, other.seconds);
  // The target is a goal, not a limit: the stricter (lower) target would run longer, so the
  // stage's own target wins when both are given.
  b.target = target ? target : other.target;
  return b;
}

Budget budget_from_json(const nlohmann::json& json, const std::string& where) {
  if (json.is_null()) return {};
  if (!json.is_object()) throw usage_error(where + ": \"budget\" must be an object");
  Budget b;
  for (const auto& [key, value] : json.items()) {
    if (value.is_null()) continue;
    const std::string name = where + ": budget." + key;
    if (key == "evaluations" || key == "iterations") {
      if (!value.is_number_integer() || value.get<std::int64_t>() < 1)
        throw usage_error(name + " must be a positive integer, got " + value.dump());
      (key == "evaluations" ? b.evaluations : b.iterations) = value.get<std::int64_t>();
    } else if (key == "seconds") {
      if (!value.is_number() || !(value.get<double>() > 0.0) || !std::isfinite(value.get<double>()))
        throw usage_error(name + " must be a positive number, got " + value.dump());
      b.seconds = value.get<double>();
    } else if (key == "target") {
      if (!value.is_number() || !std::isfinite(value.get<double>()))
        throw usage_error(name + " must be a finite number, got " + value.dump());
      b.target = value.get<double>();
    } else {
      throw usage_error(where + ": unknown budget key \"" + key +
                        "\"; valid keys: evaluations, iterations, seconds, target");
    }
  }
  return b;
}

nlohmann::json to_json(const Budget& budget) {
  return {{"evaluations", optional_json(budget.evaluations)},
          {"iterations", optional_json(budget.iterations)},
          {"seconds", optional_json(budget.seconds)},
          {"target", optional_json(budget.target)}};
}

}  // namespace columba
