#include "columba/registry.hpp"

#include <algorithm>
#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>
#include <cstdlib>
#include <map>
#include <set>
#include <sstream>

#include "columba/error.hpp"
#include "plugin_file.hpp"

namespace columba {

namespace fs = std::filesystem;

namespace {

using Library = std::shared_ptr<boost::dll::shared_library>;

struct Entry {
  ComponentInfo info;
  const Component* component = nullptr;  // lives in the library, which `library` keeps loaded
  Library library;
};

std::vector<fs::path> plugin_files(const fs::path& folder) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& item : fs::directory_iterator(folder, ec))
    if (item.is_regular_file() && item.path().extension() == ".so") files.push_back(item.path());
  std::sort(files.begin(), files.end());
  return files;
}

std::string owner_text(ComponentKind kind, const std::string& name) {
  return std::string(to_string(kind)) + " '" + name + "'";
}

// Boost.DLL's message is "...load() failed (dlerror system message: REASON): ERRNO-TEXT", where
// the errno text is stale (whatever the last failed call left, often "Bad file descriptor"); the
// loader's own reason is the part that says what is wrong with the file.
std::string loader_reason(const std::string& what) {
  const std::string marker = "dlerror system message: ";
  const auto begin = what.find(marker);
  if (begin == std::string::npos) return what;
  const auto from = begin + marker.size();
  const auto end = what.rfind("): ");
  return what.substr(from, end == std::string::npos || end < from ? std::string::npos : end - from);
}

}  // namespace

struct Registry::Impl {
  std::vector<fs::path> folders;
  std::vector<Entry> entries;
  std::vector<ComponentInfo> infos;
  std::vector<LoadFailure> failures;

  void scan(const fs::path& folder, std::set<fs::path>& seen) {
    for (const auto& file : plugin_files(folder)) {
      std::error_code ec;
      const fs::path canonical = fs::canonical(file, ec);
      if (!seen.insert(ec ? file : canonical).second) continue;
      load(file);
    }
  }

  void load(const fs::path& file) {
    if (const auto problem = detail::truncation_problem(file)) {
      failures.push_back({file, *problem});
      return;
    }
    Library library;
    try {
      library = std::make_shared<boost::dll::shared_library>(file.string());
    } catch (const std::exception& e) {
      failures.push_back({file, "cannot be loaded: " + loader_reason(e.what())});
      return;
    }
    if (!library->has("columba_abi_version") || !library->has("columba_plugin")) {
      failures.push_back({file,
                          "is not a Columba plugin (no columba_abi_version/columba_plugin "
                          "symbols; was it built with the COLUMBA_PLUGIN macro?)"});
      return;
    }
    const int abi = library->get<const int>("columba_abi_version");
    if (abi != kAbiVersion) {
      failures.push_back({file, "was built against plugin ABI version " + std::to_string(abi) +
                                    " but this Columba has ABI version " +
                                    std::to_string(kAbiVersion) + "; rebuild the plugin"});
      return;
    }
    // Everything the plugin runs to describe itself is guarded: a plugin that throws there is
    // one failed file, never a failed registry.
    std::vector<Entry> described;
    try {
      const auto& descriptor = library->get_alias<const PluginDescriptor&()>("columba_plugin")();
      for (const auto& component : descriptor.components) {
        ComponentInfo info{component.kind,
                           component.name,
                           component.version,
                           component.summary,
                           file,
                           component.options ? component.options() : OptionSet()};
        described.push_back({std::move(info), &component, library});
      }
    } catch (const std::exception& e) {
      failures.push_back({file, std::string("failed while describing itself: ") + e.what()});
      return;
    }
    for (auto& entry : described) add(std::move(entry));
  }

  void add(Entry entry) {
    for (const auto& known : entries)
      if (known.info.name == entry.info.name && known.info.kind == entry.info.kind)
        throw Error("two plugins define the " + owner_text(entry.info.kind, entry.info.name) +
                    ": " + known.info.file.string() + " and " + entry.info.file.string() +
                    "; remove one of them from the plugin path");
    infos.push_back(entry.info);
    entries.push_back(std::move(entry));
  }

  const Entry& entry(ComponentKind kind, const std::string& name) const {
    for (const auto& e : entries)
      if (e.info.kind == kind && e.info.name == name) return e;
    std::string known;
    for (const auto& e : entries)
      if (e.info.kind == kind) known += (known.empty() ? "" : ", ") + e.info.name;
    std::string message = "unknown " + std::string(to_string(kind)) + " '" + name +
                          "'; available: " + (known.empty() ? "none" : known);
    if (!failures.empty())
      message += " (" + std::to_string(failures.size()) +
                 " plugin file(s) failed to load; see `columba plugins`)";
    throw usage_error(message);
  }
};

std::vector<fs::path> Registry::default_search_path() {
  std::vector<fs::path> folders;
  // libcolumba sits in <prefix>/lib in the build tree and in an install alike; its plugins are in
  // <prefix>/lib/columba/plugins.
  const fs::path library = boost::dll::this_line_location().string();
  const fs::path beside = (library.parent_path() / "columba" / "plugins").lexically_normal();
  std::error_code ec;
  if (fs::is_directory(beside, ec)) {
    folders.push_back(beside);
  } else {
    folders.emplace_back(COLUMBA_INSTALL_PLUGIN_DIR);
  }
  if (const char* path = std::getenv("COLUMBA_PLUGIN_PATH")) {
    std::stringstream list(path);
    std::string folder;
    while (std::getline(list, folder, ':'))
      if (!folder.empty()) folders.emplace_back(folder);
  }
  return folders;
}

Registry::Registry(const std::vector<fs::path>& folders) : impl_(std::make_unique<Impl>()) {
  impl_->folders = folders;
  std::set<fs::path> seen;
  for (const auto& folder : folders) impl_->scan(folder, seen);
}

Registry::~Registry() = default;
Registry::Registry(Registry&&) noexcept = default;
Registry& Registry::operator=(Registry&&) noexcept = default;

const std::vector<ComponentInfo>& Registry::components() const { return impl_->infos; }
const std::vector<LoadFailure>& Registry::failures() const { return impl_->failures; }
const std::vector<fs::path>& Registry::folders() const { return impl_->folders; }

const ComponentInfo& Registry::find(ComponentKind kind, const std::string& name) const {
  return impl_->entry(kind, name).info;
}

std::vector<std::string> Registry::names(ComponentKind kind) const {
  std::vector<std::string> names;
  for (const auto& info : impl_->infos)
    if (info.kind == kind) names.push_back(info.name);
  return names;
}

Options Registry::resolve_options(ComponentKind kind, const std::string& name,
                                  const nlohmann::json& options) const {
  return impl_->entry(kind, name).info.options.resolve(options, owner_text(kind, name));
}

namespace {

// Runs a plugin factory; an exception from the plugin's constructor keeps its kind (a usage error
// for a bad combination of options) and gains the component's name.
template <class Make>
auto make_guarded(const std::string& owner, Make&& make) {
  try {
    return make();
  } catch (const Error& e) {
    // A plugin that names itself (through Options::owner()) already carries the prefix.
    const std::string what = e.what();
    if (what.rfind(owner + ": ", 0) == 0) throw;
    throw Error(owner + ": " + what, e.kind());
  } catch (const std::exception& e) {
    throw Error(owner + " could not be created: " + e.what());
  }
}

}  // namespace

namespace {

// The deleter holds the library: the object's code stays loaded as long as the object lives.
template <class T>
std::shared_ptr<T> holding_library(std::unique_ptr<T> object, const Library& library) {
  return std::shared_ptr<T>(object.release(), [library](T* p) { delete p; });
}

}  // namespace

std::shared_ptr<Problem> Registry::make_problem(const std::string& name,
                                                const nlohmann::json& options) const {
  const Entry& e = impl_->entry(ComponentKind::problem, name);
  const Options resolved = resolve_options(ComponentKind::problem, name, options);
  return holding_library(make_guarded(owner_text(ComponentKind::problem, name),
                                      [&] { return e.component->make_problem(resolved); }),
                         e.library);
}

std::shared_ptr<Solver> Registry::make_solver(const std::string& name,
                                              const nlohmann::json& options) const {
  const Entry& e = impl_->entry(ComponentKind::solver, name);
  const Options resolved = resolve_options(ComponentKind::solver, name, options);
  return holding_library(make_guarded(owner_text(ComponentKind::solver, name),
                                      [&] { return e.component->make_solver(resolved); }),
                         e.library);
}

}  // namespace columba
