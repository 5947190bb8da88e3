#include "columba/feasibility.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

#include "columba/choice_names.hpp"

namespace columba {
namespace {

const ChoiceNames<ConstraintHandling>& handlings() {
  static const ChoiceNames<ConstraintHandling> names{
      {"penalty", ConstraintHandling::penalty},
      {"feasibility", ConstraintHandling::feasibility},
      {"epsilon", ConstraintHandling::epsilon}};
  return names;
}

}  // namespace

OptionSet& declare_constraint_handling(OptionSet& options) {
  return options
      .choice("constraint_handling", ConstraintHandling::penalty, handlings(),
              "penalty: the problem's cost; feasibility: Deb's rules on f and the violation; "
              "epsilon: Takahama and Sakai's epsilon-level comparison")
      .real("epsilon_cp", 5.0, Range::above(0.0),
            "epsilon: exponent cp of the level's decay (1 - t/T_c)^cp")
      .real("epsilon_tc", 0.2, Range::left_open(0.0, 1.0),
            "epsilon: the level reaches 0 at this fraction T_c of the run's iterations");
}

FeasibilityRule::FeasibilityRule(const Options& options)
    : handling_(options.choice<ConstraintHandling>("constraint_handling")),
      cp_(options.real("epsilon_cp")),
      tc_(options.real("epsilon_tc")) {}

void FeasibilityRule::add_requirements(Requirements& needs) const {
  if (handling_ != ConstraintHandling::penalty) needs.constraints = true;
}

std::string FeasibilityRule::describe() const {
  std::ostringstream out;
  out << "constraint_handling = " << name_of(handlings(), handling_);
  if (handling_ == ConstraintHandling::epsilon) out << " (cp = " << cp_ << ", tc = " << tc_ << ")";
  return out.str();
}

void FeasibilityRule::evaluate(Evaluator& evaluator, const Population& population,
                               VectorRef objectives, VectorRef violations) const {
  if (handling_ == ConstraintHandling::penalty) {
    evaluator.evaluate_batch(population, objectives);
    violations.setZero();
  } else {
    evaluator.evaluate_constrained_batch(population, objectives, violations);
  }
}

void FeasibilityRule::start(const Vector& violations) {
  if (handling_ != ConstraintHandling::epsilon || violations.size() == 0) return;
  std::vector<double> sorted(violations.data(), violations.data() + violations.size());
  std::sort(sorted.begin(), sorted.end());
  const auto theta = static_cast<std::size_t>(0.2 * static_cast<double>(sorted.size()));
  epsilon_start_ = sorted[std::min(theta, sorted.size() - 1)];
  if (!std::isfinite(epsilon_start_)) epsilon_start_ = 0.0;
  epsilon_ = epsilon_start_;
}

void FeasibilityRule::set_iteration(std::int64_t t, std::int64_t total) {
  if (handling_ != ConstraintHandling::epsilon) return;
  const double tc = tc_ * static_cast<double>(total);
  const double left = 1.0 - static_cast<double>(t) / tc;
  epsilon_ = left > 0 ? epsilon_start_ * std::pow(left, cp_) : 0.0;
}

Vector FeasibilityRule::fitness(const Vector& objectives, const Vector& violations) const {
  if (handling_ == ConstraintHandling::penalty) return objectives;
  double worst = -std::numeric_limits<double>::infinity();
  bool any = false;
  for (Eigen::Index i = 0; i < objectives.size(); ++i) {
    if (violations[i] <= epsilon_) {
      worst = std::max(worst, objectives[i]);
      any = true;
    }
  }
  if (!any) worst = 0.0;
  Vector out(objectives.size());
  for (Eigen::Index i = 0; i < objectives.size(); ++i)
    out[i] = violations[i] <= epsilon_ ? objectives[i] : worst + violations[i];
  return out;
}

}  // namespace columba
