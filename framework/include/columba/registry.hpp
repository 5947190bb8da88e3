#pragma once
// The registry: finds plugin libraries, checks them, lists their components and makes problems and
// solvers by name.
//
// default_search_path(), in order: the plugin folder beside libcolumba itself
// (<libdir>/columba/plugins, where libdir is the folder the loaded libcolumba.so lives in: the
// build tree's lib/ and an installed tree's alike, wherever the tree was moved), or, when there is
// no such folder, the plugin folder of the install prefix configured at build time; then every
// folder of COLUMBA_PLUGIN_PATH (colon-separated, empty entries ignored). A file reached twice
// (same canonical path) is loaded once. Every `.so` there is a plugin file; a file that fails to
// load, has no descriptor, was built against another ABI version (both versions named) or throws
// while describing itself (its descriptor or a component's options()) is recorded in failures()
// (file and reason) and skipped, so one broken plugin never hides the others. Two components of
// the same kind and name are an error naming both files.
//
// Files are opened lazily where the plugin index allows it (src/plugin_index.hpp): a file whose
// index entry beside it still matches it (name, size, time, ABI) is known by the names it lists
// and opened only when one of its components is asked for (find, make_*, resolve_options), so a
// run opens only the plugins it uses. A file without a matching entry is opened while scanning,
// as without an index. components() and failures() open every file: they are what
// `columba plugins` reports. The registry is safe to use from several threads.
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

  // Every component and every failed file; both open every file not opened yet.
  const std::vector<ComponentInfo>& components() const;
  const std::vector<LoadFailure>& failures() const;
  // The failures among the files opened so far, without opening more (for warnings on a command
  // that uses a few plugins).
  const std::vector<LoadFailure>& failures_so_far() const;
  const std::vector<std::filesystem::path>& folders() const;

  // The component of that kind and name; a usage error listing the known ones otherwise.
  const ComponentInfo& find(ComponentKind kind, const std::string& name) const;
  // The component of either kind with that name (the first listed, when a problem and a solver
  // share it); a usage error listing every name otherwise. Opens every file, as components() does.
  const ComponentInfo& find_any(const std::string& name) const;
  // The names of that kind, from the index where there is one (no file is opened).
  std::vector<std::string> names(ComponentKind kind) const;

  // Built with options resolved against the declaration (see OptionSet::resolve).
  std::shared_ptr<Problem> make_problem(const std::string& name,
                                        const nlohmann::json& options = nullptr) const;
  std::shared_ptr<Solver> make_solver(const std::string& name,
                                      const nlohmann::json& options = nullptr) const;
  // The resolved options a make_* call would use (defaults filled in), for result files.
  Options resolve_options(ComponentKind kind, const std::string& name,
                          const nlohmann::json& options) const;

  // Writes the index entry of one plugin file (FILE.index.json beside it) after opening the file
  // with every check above; a file that fails them gets no entry and is an Error with the reason.
  // `columba plugins index` runs this when columba_add_plugin() builds a plugin.
  static void write_index_entry(const std::filesystem::path& plugin_file);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace columba
