// The pagmo plugin: one `pagmo:ALGORITHM` solver component per row of the algorithm table.

#include "columba/plugin.hpp"

#include <memory>
#include <vector>

#include "algorithms.hpp"
#include "pagmo_solver.hpp"

namespace columba::pagmo_plugin {
namespace {

Component component(const Algorithm& algorithm) {
  Component c;
  c.kind = ComponentKind::solver;
  c.name = "pagmo:" + algorithm.name;
  c.version = "1.0.0";
  c.summary = "pagmo 2.18 " + algorithm.summary + " (" + algorithm.url() + ")";
  c.options = [&algorithm] { return PagmoSolver::options(algorithm); };
  c.make_solver = [&algorithm](const Options& options) -> std::unique_ptr<Solver> {
    return std::make_unique<PagmoSolver>(algorithm, options);
  };
  return c;
}

}  // namespace

std::vector<Component> pagmo_components() {
  std::vector<Component> all;
  for (const Algorithm& algorithm : algorithms()) all.push_back(component(algorithm));
  return all;
}

}  // namespace columba::pagmo_plugin

COLUMBA_PLUGIN(columba::pagmo_plugin::pagmo_components())
