#include "columba/registry.hpp"

#include <algorithm>
#include <boost/dll/shared_library.hpp>
#include <cstdlib>
#include <deque>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>

#include "columba/eigen_abi.hpp"
#include "columba/error.hpp"
#include "columba/internal/sibling_library.hpp"
#include "plugin_file.hpp"
#include "plugin_index.hpp"

namespace columba {

namespace fs = std::filesystem;

namespace {

using Library = std::shared_ptr<boost::dll::shared_library>;

// A component, either described by its opened file or known from the file's index entry only
// (kind, name and file; `opened` false) until a command asks for it.
struct Entry {
  ComponentInfo info;
  const Component* component = nullptr;  // lives in the library, which `library` keeps loaded
  Library library;
  bool opened = false;
  bool gone = false;  // indexed, but the opened file failed or no longer provides it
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
  std::deque<Entry> entries;       // a deque: find() hands out references that must stay valid
  std::vector<fs::path> unopened;  // indexed files not opened yet, in scan order
  std::vector<ComponentInfo> infos;
  bool infos_current = false;
  std::vector<LoadFailure> failures;
  std::mutex mutex;  // lookups open files lazily, possibly from several threads of a campaign

  void scan(const fs::path& folder, std::set<fs::path>& seen) {
    for (const auto& file : plugin_files(folder)) {
      std::error_code ec;
      const fs::path canonical = fs::canonical(file, ec);
      if (!seen.insert(ec ? file : canonical).second) continue;
      if (const auto indexed = detail::read_index_entry(file))
        add_indexed(file, *indexed);
      else
        load(file);
    }
  }

  void add_indexed(const fs::path& file, const detail::IndexEntry& indexed) {
    for (const auto& [kind, name] : indexed.components)
      add(Entry{ComponentInfo{kind, name, {}, {}, file, {}}, nullptr, nullptr, false, false});
    unopened.push_back(file);
  }

  // Why the file cannot be used, or nothing; `described` gets its components.
  std::optional<std::string> describe(const fs::path& file, std::vector<Entry>& described) {
    if (const auto problem = detail::truncation_problem(file)) return *problem;
    Library library;
    try {
      library = std::make_shared<boost::dll::shared_library>(file.string());
    } catch (const std::exception& e) {
      return "cannot be loaded: " + loader_reason(e.what());
    }
    if (!library->has("columba_abi_version") || !library->has("columba_plugin"))
      return std::string(
          "is not a Columba plugin (no columba_abi_version/columba_plugin symbols; was it built "
          "with the COLUMBA_PLUGIN macro?)");
    const int abi = library->get<const int>("columba_abi_version");
    if (abi != kAbiVersion)
      return "was built against plugin ABI version " + std::to_string(abi) +
             " but this Columba has ABI version " + std::to_string(kAbiVersion) +
             "; rebuild the plugin";
    if (!library->has("columba_eigen_abi"))
      return std::string(
          "is not a Columba plugin (no columba_eigen_abi symbol; was it built with the "
          "COLUMBA_PLUGIN macro?)");
    if (auto mismatch =
            eigen_abi_mismatch(library->get<const EigenAbi>("columba_eigen_abi"), kEigenAbi))
      return *mismatch;
    // Everything the plugin runs to describe itself is guarded: a plugin that throws there is
    // one failed file, never a failed registry.
    try {
      const auto& descriptor = library->get_alias<const PluginDescriptor&()>("columba_plugin")();
      for (const auto& component : descriptor.components) {
        ComponentInfo info{component.kind,
                           component.name,
                           component.version,
                           component.summary,
                           file,
                           component.options ? component.options() : OptionSet()};
        described.push_back({std::move(info), &component, library, true, false});
      }
    } catch (const std::exception& e) {
      described.clear();
      return std::string("failed while describing itself: ") + e.what();
    }
    return std::nullopt;
  }

  // Opens the file; its components replace the index's (those it no longer provides are gone).
  // By value: the caller's path may be the `unopened` element erased here.
  void load(fs::path file) {
    infos_current = false;
    std::erase(unopened, file);
    std::vector<Entry> described;
    const auto problem = describe(file, described);
    if (problem) failures.push_back({file, *problem});
    for (auto& entry : described) {
      Entry* indexed = find_entry(entry.info.kind, entry.info.name);
      if (indexed != nullptr && !indexed->opened && indexed->info.file == file)
        *indexed = std::move(entry);
      else
        add(std::move(entry));
    }
    for (auto& e : entries)
      if (e.info.file == file && !e.opened) e.gone = true;
  }

  void open_all() {
    while (!unopened.empty()) load(unopened.front());
  }

  Entry* find_entry(ComponentKind kind, const std::string& name) {
    for (auto& e : entries)
      if (!e.gone && e.info.kind == kind && e.info.name == name) return &e;
    return nullptr;
  }

  void add(Entry entry) {
    if (const Entry* known = find_entry(entry.info.kind, entry.info.name))
      throw Error("two plugins define the " + owner_text(entry.info.kind, entry.info.name) + ": " +
                  known->info.file.string() + " and " + entry.info.file.string() +
                  "; remove one of them from the plugin path");
    entries.push_back(std::move(entry));
    infos_current = false;
  }

  const std::vector<ComponentInfo>& all_infos() {
    open_all();
    if (!infos_current) {
      infos.clear();
      for (const auto& e : entries)
        if (!e.gone) infos.push_back(e.info);
      infos_current = true;
    }
    return infos;
  }

  std::string failure_of(const fs::path& file) const {
    for (const auto& f : failures)
      if (f.file == file) return f.reason;
    return "it no longer provides it (a stale index entry)";
  }

  const Entry& entry(ComponentKind kind, const std::string& name) {
    if (Entry* e = find_entry(kind, name)) {
      if (e->opened) return *e;
      const fs::path file = e->info.file;
      load(file);
      if (Entry* opened = find_entry(kind, name); opened != nullptr && opened->opened)
        return *opened;
      throw usage_error(owner_text(kind, name) + ": its plugin file " + file.string() +
                        " failed to load: " + failure_of(file));
    }
    std::string known;
    for (const auto& e : entries)
      if (!e.gone && e.info.kind == kind) known += (known.empty() ? "" : ", ") + e.info.name;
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
  const fs::path beside = (framework_folder() / "columba" / "plugins").lexically_normal();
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

const std::vector<ComponentInfo>& Registry::components() const {
  const std::lock_guard lock(impl_->mutex);
  return impl_->all_infos();
}

const std::vector<LoadFailure>& Registry::failures() const {
  const std::lock_guard lock(impl_->mutex);
  impl_->open_all();
  return impl_->failures;
}

const std::vector<LoadFailure>& Registry::failures_so_far() const {
  const std::lock_guard lock(impl_->mutex);
  return impl_->failures;
}

const std::vector<fs::path>& Registry::folders() const { return impl_->folders; }

const ComponentInfo& Registry::find(ComponentKind kind, const std::string& name) const {
  const std::lock_guard lock(impl_->mutex);
  return impl_->entry(kind, name).info;
}

const ComponentInfo& Registry::find_any(const std::string& name) const {
  const auto& all = components();
  for (const auto& c : all)
    if (c.name == name) return c;
  std::string known;
  for (const auto& c : all) known += (known.empty() ? "" : ", ") + c.name;
  throw usage_error("unknown plugin '" + name + "'; available: " + known);
}

std::vector<std::string> Registry::names(ComponentKind kind) const {
  const std::lock_guard lock(impl_->mutex);
  std::vector<std::string> names;
  for (const auto& e : impl_->entries)
    if (!e.gone && e.info.kind == kind) names.push_back(e.info.name);
  return names;
}

Options Registry::resolve_options(ComponentKind kind, const std::string& name,
                                  const nlohmann::json& options) const {
  return find(kind, name).options.resolve(options, owner_text(kind, name));
}

void Registry::write_index_entry(const fs::path& plugin_file) {
  Impl alone;
  std::vector<Entry> described;
  if (const auto problem = alone.describe(plugin_file, described))
    throw Error("'" + plugin_file.string() + "' " + *problem);
  detail::IndexEntry entry;
  for (const auto& e : described) entry.components.emplace_back(e.info.kind, e.info.name);
  detail::write_index_entry(plugin_file, entry);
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

// An entry found (and its file opened) under the lock; once opened, an entry never changes.
template <class Impl>
const Entry& locked_entry(Impl& impl, ComponentKind kind, const std::string& name) {
  const std::lock_guard lock(impl.mutex);
  return impl.entry(kind, name);
}

// The deleter holds the library: the object's code stays loaded as long as the object lives.
template <class T>
std::shared_ptr<T> holding_library(std::unique_ptr<T> object, const Library& library) {
  return std::shared_ptr<T>(object.release(), [library](T* p) { delete p; });
}

}  // namespace

std::shared_ptr<Problem> Registry::make_problem(const std::string& name,
                                                const nlohmann::json& options) const {
  const Entry& e = locked_entry(*impl_, ComponentKind::problem, name);
  const Options resolved = resolve_options(ComponentKind::problem, name, options);
  return holding_library(make_guarded(owner_text(ComponentKind::problem, name),
                                      [&] { return e.component->make_problem(resolved); }),
                         e.library);
}

std::shared_ptr<Solver> Registry::make_solver(const std::string& name,
                                              const nlohmann::json& options) const {
  const Entry& e = locked_entry(*impl_, ComponentKind::solver, name);
  const Options resolved = resolve_options(ComponentKind::solver, name, options);
  return holding_library(make_guarded(owner_text(ComponentKind::solver, name),
                                      [&] { return e.component->make_solver(resolved); }),
                         e.library);
}

}  // namespace columba
