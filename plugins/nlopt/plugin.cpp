// The NLopt plugin: one `nlopt:ALGORITHM` solver component per row of the algorithm table.

#include "columba/plugin.hpp"

#include <memory>
#include <vector>

#include "algorithms.hpp"
#include "nlopt_solver.hpp"

namespace columba::nlopt {
namespace {

Component component(const Algorithm& algorithm) {
  Component c;
  c.kind = ComponentKind::solver;
  c.name = "nlopt:" + algorithm.name();
  c.version = "1.0.0";
  c.summary = std::string("NLopt ") + algorithm.summary;
  c.options = [algorithm] { return NloptSolver::options(algorithm); };
  c.make_solver = [algorithm](const Options& options) -> std::unique_ptr<Solver> {
    return std::make_unique<NloptSolver>(algorithm, options);
  };
  return c;
}

}  // namespace

std::vector<Component> nlopt_components() {
  std::vector<Component> all;
  for (const Algorithm& algorithm : algorithms()) all.push_back(component(algorithm));
  return all;
}

}  // namespace columba::nlopt

COLUMBA_PLUGIN(columba::nlopt::nlopt_components())
