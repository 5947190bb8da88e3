// `columba plugins` and `columba plugins show NAME`.

#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>

#include "cli_support.hpp"
#include "columba/campaign/text_table.hpp"
#include "columba/error.hpp"
#include "commands.hpp"

namespace columba::cli {

using campaign::format_number;
using campaign::TextTable;

namespace {

std::string default_text(const OptionSpec& spec) {
  if (spec.default_value.is_null()) return "(unset)";
  if (spec.default_value.is_string()) return spec.default_value.get<std::string>();
  if (spec.default_value.is_number_float())
    return format_number(spec.default_value.get<double>(), 10);
  return spec.default_value.dump();
}

std::string allowed_text(const OptionSpec& spec) {
  switch (spec.type) {
    case OptionType::integer:
    case OptionType::real:
      return spec.range.to_string();
    case OptionType::boolean:
      return "true | false";
    case OptionType::choice: {
      std::string all;
      for (const auto& c : spec.choices) all += (all.empty() ? "" : " | ") + c;
      return all;
    }
    case OptionType::text:
      return "text";
  }
  return {};
}

// The listing's width: the terminal's when stdout is one, else $COLUMNS, else 120 characters.
std::size_t listing_width() {
  winsize size{};
  if (isatty(STDOUT_FILENO) != 0 && ioctl(STDOUT_FILENO, TIOCGWINSZ, &size) == 0 && size.ws_col > 0)
    return size.ws_col;
  if (const char* columns = std::getenv("COLUMNS")) {
    const long value = std::strtol(columns, nullptr, 10);
    if (value > 0) return static_cast<std::size_t>(value);
  }
  return 120;
}

// `text` in at most `width` characters: cut at the last space that leaves room for "...".
std::string cut_at_word(const std::string& text, std::size_t width) {
  if (text.size() <= width) return text;
  const std::size_t room = width > 3 ? width - 3 : 0;
  std::size_t cut = text.rfind(' ', room);
  if (cut == std::string::npos || cut == 0) cut = room;
  return text.substr(0, cut) + "...";
}

// One row per component, the summary last and cut to fit the listing's width (at least 16
// characters of it); `plugins show NAME` prints a whole one.
void list_components(const Registry& registry) {
  // The widths of the other four columns (at least their headers') and the four gaps of two.
  std::size_t name = 4, kind = 4, version = 7, file = 4;
  for (const auto& c : registry.components()) {
    name = std::max(name, c.name.size());
    kind = std::max(kind, std::string(to_string(c.kind)).size());
    version = std::max(version, c.version.size());
    file = std::max(file, c.file.filename().string().size());
  }
  const std::size_t fixed = name + kind + version + file + 4 * 2;
  const std::size_t width = listing_width();
  const std::size_t summary_width = width > fixed + 16 ? width - fixed : 16;
  TextTable table({"name", "kind", "version", "file", "summary"});
  bool cut = false;
  for (const auto kind : {ComponentKind::solver, ComponentKind::problem})
    for (const auto& c : registry.components()) {
      if (c.kind != kind) continue;
      const std::string summary = cut_at_word(c.summary, summary_width);
      cut = cut || summary != c.summary;
      table.add_row({c.name, to_string(c.kind), c.version, c.file.filename().string(), summary});
    }
  table.print(std::cout);
  if (cut) std::cout << "\n(summaries cut to fit; `columba plugins show NAME` prints one whole)\n";
}

void list_plugins(const Registry& registry) {
  list_components(registry);
  if (!registry.failures().empty()) {
    std::cout << "\nFiles that failed to load:\n";
    TextTable failures({"file", "reason"});
    for (const auto& f : registry.failures()) failures.add_row({f.file.string(), f.reason});
    failures.print(std::cout);
  }
  std::cout << "\nSearched:";
  for (const auto& folder : registry.folders()) std::cout << ' ' << folder.string();
  std::cout << '\n';
}

void show_plugin(const Registry& registry, const std::string& name) {
  const ComponentInfo& c = registry.find_any(name);
  std::cout << c.name << " (" << to_string(c.kind) << ", version " << c.version << ")\n"
            << c.summary << "\nfile: " << c.file.string() << "\n\n";
  if (c.options.specs().empty()) {
    std::cout << "No options.\n";
    return;
  }
  TextTable table({"option", "type", "default", "allowed", "description"});
  for (const auto& spec : c.options.specs())
    table.add_row(
        {spec.name, to_string(spec.type), default_text(spec), allowed_text(spec), spec.doc});
  table.print(std::cout);
}

// Writes each file's index entry; a file that cannot be opened is reported and left without one
// (the registry then opens it at every start, which also reports why it fails).
void index_plugins(const std::vector<std::string>& files) {
  for (const auto& file : files) {
    try {
      Registry::write_index_entry(file);
    } catch (const Error& e) {
      std::cerr << "columba: warning: not indexed: " << e.what() << '\n';
    }
  }
}

}  // namespace

void add_plugins_command(CLI::App& app) {
  auto* plugins = app.add_subcommand("plugins", "List the solvers and problems found in plugins");
  auto* show =
      plugins->add_subcommand("show", "Show one plugin's options (type, default, range, doc)");
  auto name = std::make_shared<std::string>();
  show->add_option("name", *name, "Solver or problem name")->required();
  show->callback([name] { show_plugin(open_registry(), *name); });
  auto* index = plugins->add_subcommand(
      "index",
      "Write the plugin index entry (FILE.index.json) of each plugin file, so that commands "
      "open only the plugins they use (columba_add_plugin does this at build time)");
  auto files = std::make_shared<std::vector<std::string>>();
  index->add_option("files", *files, "Plugin files (.so)")->required()->check(CLI::ExistingFile);
  index->callback([files] { index_plugins(*files); });
  plugins->callback([plugins] {
    if (plugins->get_subcommands().empty()) list_plugins(open_registry());
  });
}

}  // namespace columba::cli
