#pragma once
// The plugin ABI version: the one number a plugin records at build time and the registry compares
// with its own before it calls anything in the plugin. Bump it whenever a public header changes
// the layout or the virtual interface of a type that crosses the plugin boundary (Problem, Solver,
// Context, Evaluator, Options, Component, PluginDescriptor).

#define COLUMBA_ABI_VERSION 2

namespace columba {
inline constexpr int kAbiVersion = COLUMBA_ABI_VERSION;
}  // namespace columba
