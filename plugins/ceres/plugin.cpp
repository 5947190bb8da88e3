// The Ceres plugin: trust-region least squares (ceres:lm, ceres:dogleg) and line search
// (ceres:lbfgs, ceres:bfgs, ceres:ncg) refiners, one component per row of the method table.

#include "columba/plugin.hpp"

#include "ceres_solver.hpp"
#include "settings.hpp"

COLUMBA_PLUGIN(columba::solver_family<columba::ceres_plugin::CeresSolver>(
    columba::ceres_plugin::methods(), "1.0.0",
    [](const columba::ceres_plugin::MethodInfo& m) { return "ceres:" + m.name; },
    [](const columba::ceres_plugin::MethodInfo& m) { return m.summary; }))
