// The Ceres plugin: trust-region least squares (ceres:lm, ceres:dogleg) and line search
// (ceres:lbfgs, ceres:bfgs, ceres:ncg) refiners, one component per row of the method table.

#include "columba/plugin.hpp"

#include "ceres_solver.hpp"
#include "settings.hpp"

COLUMBA_PLUGIN(columba::solver_family<columba::ceres::CeresSolver>(
    columba::ceres::methods(), "1.0.0",
    [](const columba::ceres::MethodInfo& m) { return "ceres:" + m.name; },
    [](const columba::ceres::MethodInfo& m) { return m.summary; }))
