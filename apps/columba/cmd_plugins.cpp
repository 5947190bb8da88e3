// `columba plugins` and `columba plugins show NAME`.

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

void list_plugins(const Registry& registry) {
  TextTable table({"name", "kind", "version", "summary", "file"});
  for (const auto kind : {ComponentKind::solver, ComponentKind::problem})
    for (const auto& c : registry.components())
      if (c.kind == kind)
        table.add_row(
            {c.name, to_string(c.kind), c.version, c.summary, c.file.filename().string()});
  table.print(std::cout);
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

const ComponentInfo& find_any(const Registry& registry, const std::string& name) {
  for (const auto& c : registry.components())
    if (c.name == name) return c;
  std::string known;
  for (const auto& c : registry.components()) known += (known.empty() ? "" : ", ") + c.name;
  throw usage_error("unknown plugin '" + name + "'; available: " + known);
}

void show_plugin(const Registry& registry, const std::string& name) {
  const ComponentInfo& c = find_any(registry, name);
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
