// Problems that misbehave on purpose, for the evaluator's checks and the CLI's exit codes. Each
// is the sphere on [-1, 1]^dim except where x[0] >= `from`, where it:
//   throwing:  throws std::runtime_error("deliberate failure in evaluate")
//   nan_cost:  returns NaN
//   inf_cost:  returns +inf, and declares that legitimate when `declared` is true
// With the default from = -1 every point misbehaves.

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "columba/plugin.hpp"

namespace columba::test_plugins {
namespace {

enum class Fault { throwing, nan, infinity };

template <Fault F>
class FaultyProblem final : public Problem {
 public:
  static OptionSet options() {
    OptionSet set;
    set.integer("dim", 2, 1, 1000, "number of decision variables")
        .real("from", -1.0, -1.0, 1.0, "misbehave where x[0] >= from");
    if constexpr (F == Fault::infinity)
      set.boolean("declared", false, "declare +inf a legitimate cost (may_return_infinity)");
    return set;
  }

  explicit FaultyProblem(const Options& options)
      : bounds_{Vector::Constant(options.integer("dim"), -1.0),
                Vector::Constant(options.integer("dim"), 1.0)},
        from_(options.real("from")),
        declared_(options.has("declared") && options.boolean("declared")) {}

  std::string name() const override {
    switch (F) {
      case Fault::throwing:
        return "throwing";
      case Fault::nan:
        return "nan_cost";
      case Fault::infinity:
        return "inf_cost";
    }
    return {};
  }
  const Bounds& bounds() const override { return bounds_; }
  bool may_return_infinity() const override { return declared_; }

  double evaluate(ConstVectorRef x) const override {
    if (x(0) < from_) return x.squaredNorm();
    switch (F) {
      case Fault::throwing:
        throw std::runtime_error("deliberate failure in evaluate");
      case Fault::nan:
        return std::numeric_limits<double>::quiet_NaN();
      case Fault::infinity:
        return std::numeric_limits<double>::infinity();
    }
    return 0.0;
  }

 private:
  Bounds bounds_;
  double from_;
  bool declared_;
};

template <Fault F>
Component faulty(const std::string& name, const std::string& summary) {
  return problem_component<FaultyProblem<F>>(name, "0.1.0", summary + " (test plugin)");
}

}  // namespace
}  // namespace columba::test_plugins

COLUMBA_PLUGIN(
    columba::test_plugins::faulty<columba::test_plugins::Fault::throwing>("throwing",
                                                                          "Throws from evaluate"),
    columba::test_plugins::faulty<columba::test_plugins::Fault::nan>("nan_cost", "Returns NaN"),
    columba::test_plugins::faulty<columba::test_plugins::Fault::infinity>(
        "inf_cost", "Returns +inf, declared legitimate or not"))
