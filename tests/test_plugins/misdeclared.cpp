// A plugin whose solver declares the option "batch" twice, so building its OptionSet throws a
// columba::Error: a bug in one plugin, which must be reported and skipped like any other.

#include "probe_solvers.hpp"

namespace {
class Misdeclared final : public columba::Solver {
 public:
  static columba::OptionSet options() {
    return columba::test_plugins::RandomSearch::options().integer("batch", 1, 1, 10, "again");
  }
  explicit Misdeclared(const columba::Options& /*options*/) {}
  std::string name() const override { return "misdeclared"; }
  columba::Result solve(const columba::Problem& /*problem*/,
                        const std::vector<columba::Vector>& /*start*/,
                        columba::Context& context) override {
    return context.finish(columba::StopReason::finished);
  }
};
}  // namespace

COLUMBA_PLUGIN(columba::solver_component<Misdeclared>("misdeclared", "0.1.0",
                                                      "Declares an option twice (test plugin)"))
