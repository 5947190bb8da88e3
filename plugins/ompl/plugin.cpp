// The OMPL plugin: one `ompl:PLANNER` solver component per row of the planner table.

#include "columba/plugin.hpp"

#include <memory>
#include <vector>

#include "ompl_solver.hpp"
#include "planners.hpp"

namespace columba::ompl_plugin {
namespace {

Component component(const Planner& planner) {
  Component c;
  c.kind = ComponentKind::solver;
  c.name = "ompl:" + planner.name;
  c.version = "1.0.0";
  c.summary = "OMPL 1.5 " + planner.summary + " on the problem's path form (" + planner.url() + ")";
  c.options = [&planner] { return OmplSolver::options(planner); };
  c.make_solver = [&planner](const Options& options) -> std::unique_ptr<Solver> {
    return std::make_unique<OmplSolver>(planner, options);
  };
  return c;
}

}  // namespace

std::vector<Component> ompl_components() {
  std::vector<Component> all;
  for (const Planner& planner : planners()) all.push_back(component(planner));
  return all;
}

}  // namespace columba::ompl_plugin

COLUMBA_PLUGIN(columba::ompl_plugin::ompl_components())
