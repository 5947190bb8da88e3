#pragma once
// The registry: finds plugin libraries, checks them, lists their components and makes problems and
// solvers by name.
//
// default_search_path(), in order: the plugin folder beside libcolumba itself
// (<libdir>/columba/plugins, where libdir is the folder the loaded libcolumba.so lives in: the
// build tree's lib/ and an installed tree's alike, wherever the tree was moved), or, when there is
// no such folder, the plugin folder of the install prefix configured at build time; then every
// folder of COLUMBA_PLUGIN_PATH (colon-separated, empty entries ignored). A file reached twice
// (same canonical path) is loaded once. Every `.so` there is opened; a file that fails to load,
// has no descriptor, was built against another ABI version (both versions named) or throws while
// describing itself (its descriptor or a component's options()) is recorded in failures() (file
// and reason) and skipped, so one broken plugin never hides the others. Two components of the same
// kind and name are an error naming both files.
//
// Objects made here hold their library loaded: they may outlive the registry.

#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "columba/options.hpp"
#include "columba/plugin.hpp"
#include "columba/problem.hpp"
#include "columba/solver.hpp"

namespace columba {

struct ComponentInfo {
  ComponentKind kind;
  std::string name;
  std::string version;
  std::string summary;
  std::filesystem::path file;
  OptionSet options;
};

struct LoadFailure {
  std::filesystem::path file;
  std::string reason;
};

class Registry {
 public:
  static std::vector<std::filesystem::path> default_search_path();

  explicit Registry(const std::vector<std::filesystem::path>& folders = default_search_path());
  ~Registry();
  Registry(Registry&&) noexcept;
  Registry& operator=(Registry&&) noexcept;

  const std::vector<ComponentInfo>& components() const;
  const std::vector<LoadFailure>& failures() const;
  const std::vector<std::filesystem::path>& folders() const;

  // The component of that kind and name; a usage error listing the known ones otherwise.
  const ComponentInfo& find(ComponentKind kind, const std::string& name) const;
  std::vector<std::string> names(ComponentKind kind) const;

  // Built with options resolved against the declaration (see OptionSet::resolve).
  std::shared_ptr<Problem> make_problem(const std::string& name,
                                        const nlohmann::json& options = nullptr) const;
  std::shared_ptr<Solver> make_solver(const std::string& name,
                                      const nlohmann::json& options = nullptr) const;
  // The resolved options a make_* call would use (defaults filled in), for result files.
  Options resolve_options(ComponentKind kind, const std::string& name,
                          const nlohmann::json& options) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace columba
