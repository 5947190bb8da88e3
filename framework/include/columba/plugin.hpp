#pragma once
// Writing a plugin: the descriptor a shared library exports and the one macro that exports it.
//
//   class Annealing final : public columba::Solver {
//    public:
//     static columba::OptionSet options();            // declared parameters
//     explicit Annealing(const columba::Options&);    // built from resolved options
//     ...
//   };
//   COLUMBA_PLUGIN(columba::solver_component<Annealing>("annealing", "1.0.0",
//                                                        "Simulated annealing"))
//
// One library may export several components: pass several, or a std::vector<Component> built by
// a function; solver_family() below builds one from a table of the library's methods (the
// NLopt plugin's family of `nlopt:` solvers). The library exports three symbols:
// `columba_abi_version` (an int, read first), `columba_eigen_abi` (the plugin's Eigen settings,
// columba/eigen_abi.hpp, read next) and `columba_plugin` (a Boost.DLL alias of a function
// returning the descriptor), so the registry refuses a plugin built against another ABI, or with
// Eigen flags that make vectors incompatible, before it touches anything whose layout may differ.

#include <boost/config.hpp>
#include <boost/dll/alias.hpp>
#include <functional>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "columba/abi.hpp"
#include "columba/eigen_abi.hpp"
#include "columba/options.hpp"
#include "columba/problem.hpp"
#include "columba/solver.hpp"

namespace columba {

enum class ComponentKind { problem, solver };
const char* to_string(ComponentKind kind);

struct Component {
  ComponentKind kind = ComponentKind::solver;
  std::string name;
  std::string version;
  std::string summary;
  std::function<OptionSet()> options;
  std::function<std::unique_ptr<Solver>(const Options&)> make_solver;
  std::function<std::unique_ptr<Problem>(const Options&)> make_problem;
};

struct PluginDescriptor {
  int abi_version = kAbiVersion;
  std::vector<Component> components;
};

namespace detail {
template <class Base, class T, class Declare, class Make>
Component component(ComponentKind kind, std::string name, std::string version, std::string summary,
                    Declare declare, Make make) {
  static_assert(std::is_base_of_v<Base, T>, "the component's class must derive from its kind");
  Component c;
  c.kind = kind;
  c.name = std::move(name);
  c.version = std::move(version);
  c.summary = std::move(summary);
  c.options = std::move(declare);
  auto made = [make = std::move(make)](const Options& o) -> std::unique_ptr<Base> {
    return make(o);
  };
  if constexpr (std::is_same_v<Base, Solver>) {
    c.make_solver = std::move(made);
  } else {
    c.make_problem = std::move(made);
  }
  return c;
}

template <class Base, class T>
Component component(ComponentKind kind, std::string name, std::string version,
                    std::string summary) {
  return component<Base, T>(
      kind, std::move(name), std::move(version), std::move(summary), [] { return T::options(); },
      [](const Options& o) { return std::make_unique<T>(o); });
}
}  // namespace detail

// A solver component from a class with `static OptionSet options()` and a constructor taking
// `const Options&`.
template <class S>
Component solver_component(std::string name, std::string version, std::string summary) {
  return detail::component<Solver, S>(ComponentKind::solver, std::move(name), std::move(version),
                                      std::move(summary));
}

// A problem component, likewise.
template <class P>
Component problem_component(std::string name, std::string version, std::string summary) {
  return detail::component<Problem, P>(ComponentKind::problem, std::move(name), std::move(version),
                                       std::move(summary));
}

// A family of solver components from one table of a library's methods, one component per row
// (NLopt's algorithms, pagmo's, OMPL's planners, Ceres' methods), all run by one class S that
// declares `static OptionSet options(const Row&)` and has a constructor `S(const Row&, const
// Options&)`. `name(row)` and `summary(row)` give each row's component name ("nlopt:LN_BOBYQA")
// and one-line summary. The components refer to the rows, so the table must live as long as the
// library: return it from a function-local static.
//
//   const std::vector<Algorithm>& algorithms();   // the table
//   COLUMBA_PLUGIN(columba::solver_family<NloptSolver>(
//       algorithms(), "1.0.0", [](const Algorithm& a) { return "nlopt:" + a.name(); },
//       [](const Algorithm& a) { return std::string("NLopt ") + a.summary; }))
template <class S, class Row, class Name, class Summary>
std::vector<Component> solver_family(const std::vector<Row>& rows, const std::string& version,
                                     Name name, Summary summary) {
  std::vector<Component> family;
  for (const Row& row : rows) {
    const Row* r = &row;
    family.push_back(detail::component<Solver, S>(
        ComponentKind::solver, name(row), version, summary(row), [r] { return S::options(*r); },
        [r](const Options& o) { return std::make_unique<S>(*r, o); }));
  }
  return family;
}

namespace detail {
inline void append(std::vector<Component>& all, Component c) { all.push_back(std::move(c)); }
inline void append(std::vector<Component>& all, std::vector<Component> many) {
  for (auto& c : many) all.push_back(std::move(c));
}
template <class... Parts>
PluginDescriptor make_descriptor(Parts&&... parts) {
  PluginDescriptor d;
  (append(d.components, std::forward<Parts>(parts)), ...);
  return d;
}
}  // namespace detail

}  // namespace columba

// The two ABI records, for a plugin that writes its descriptor alias by hand (a test plugin).
#define COLUMBA_PLUGIN_ABI_RECORDS                                                    \
  extern "C" BOOST_SYMBOL_EXPORT const int columba_abi_version;                       \
  extern "C" BOOST_SYMBOL_EXPORT const int columba_abi_version = COLUMBA_ABI_VERSION; \
  extern "C" BOOST_SYMBOL_EXPORT const ::columba::EigenAbi columba_eigen_abi;         \
  extern "C" BOOST_SYMBOL_EXPORT const ::columba::EigenAbi columba_eigen_abi = ::columba::kEigenAbi;

#define COLUMBA_PLUGIN(...)                                        \
  COLUMBA_PLUGIN_ABI_RECORDS                                       \
  namespace {                                                      \
  const ::columba::PluginDescriptor& columba_plugin_descriptor() { \
    static const ::columba::PluginDescriptor descriptor =          \
        ::columba::detail::make_descriptor(__VA_ARGS__);           \
    return descriptor;                                             \
  }                                                                \
  }                                                                \
  BOOST_DLL_ALIAS(columba_plugin_descriptor, columba_plugin)
