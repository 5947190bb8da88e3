#pragma once
// What a run may spend. Every limit is optional; the first one reached stops the run.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>

namespace columba {

struct Budget {
  std::optional<std::int64_t> evaluations;  // objective evaluations (gradient calls count as one)
  std::optional<std::int64_t> iterations;   // solver iterations, as the solver counts them
  std::optional<double> seconds;            // wall-clock time
  std::optional<double> target;             // stop as soon as a cost <= target is found

  // The tighter of two budgets, field by field (a pipeline stage inside a pipeline total).
  Budget tightened_by(const Budget& other) const;
  bool empty() const { return !evaluations && !iterations && !seconds && !target; }
};

// {"evaluations": 1000, "iterations": null, "seconds": 2.5, "target": null}; unknown keys and bad
// values are usage errors naming `where` (a file or a flag).
Budget budget_from_json(const nlohmann::json& json, const std::string& where);
nlohmann::json to_json(const Budget& budget);

}  // namespace columba
