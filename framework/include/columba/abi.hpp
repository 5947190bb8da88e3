#pragma once
// The plugin ABI version: the one number a plugin records at build time and the registry compares
// with its own before it calls anything in the plugin. Bump it whenever a public header changes
// the layout or the virtual interface of a type that crosses the plugin boundary (Problem, Solver,
// Context, Evaluator, Random, Options, Component, PluginDescriptor). Version 3: Random became
// block-drawn xoshiro256++ lanes (its layout is inlined into every plugin that draws). Version 4:
// the Evaluator times the problem's work (its CostClock is inlined into the planners) and
// Result carries cost_seconds; a plugin also records the Eigen settings that decide how Eigen
// allocates and lays out vectors (`columba_eigen_abi`, columba/eigen_abi.hpp), which the registry
// compares next. Version 5: Random runs eight lanes (its buffer and state grew). Version 6: Problem
// gained the sparse constraint Jacobian (three virtuals in its constrained form).

#define COLUMBA_ABI_VERSION 6

namespace columba {
inline constexpr int kAbiVersion = COLUMBA_ABI_VERSION;
}  // namespace columba
