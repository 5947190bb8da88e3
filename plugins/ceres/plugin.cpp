// The Ceres plugin: trust-region least squares (ceres:lm, ceres:dogleg) and line search
// (ceres:lbfgs, ceres:bfgs, ceres:ncg) refiners.

#include "columba/plugin.hpp"

#include <memory>
#include <vector>

#include "ceres_solver.hpp"

namespace columba::ceres_plugin {
namespace {

Component component(Method method, const char* summary) {
  Component c;
  c.kind = ComponentKind::solver;
  c.name = std::string("ceres:") + to_string(method);
  c.version = "1.0.0";
  c.summary = summary;
  c.options = [method] { return options(method); };
  c.make_solver = [method](const Options& o) -> std::unique_ptr<Solver> {
    return std::make_unique<CeresSolver>(method, o);
  };
  return c;
}

std::vector<Component> ceres_components() {
  return {
      component(Method::lm, "Ceres Levenberg-Marquardt on the least-squares form, bounded"),
      component(Method::dogleg, "Ceres dogleg trust region on the least-squares form, bounded"),
      component(Method::lbfgs, "Ceres L-BFGS line search on cost and gradient, result projected"),
      component(Method::bfgs, "Ceres BFGS line search on cost and gradient, result projected"),
      component(Method::ncg,
                "Ceres nonlinear conjugate gradients on cost and gradient, result projected"),
  };
}

}  // namespace
}  // namespace columba::ceres_plugin

COLUMBA_PLUGIN(columba::ceres_plugin::ceres_components())
