// columba: run solvers and problems loaded by name from plugins.

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <new>
#include <optional>
#include <string>

#include "columba/error.hpp"
#include "commands.hpp"

namespace {

// CLI11 answers a first word that is no command ("columba frobnicate") with "A subcommand is
// required": name the word and the commands instead.
std::optional<std::string> unknown_command(CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return std::nullopt;
  const std::string word = argv[1];
  std::string commands;
  for (const CLI::App* command : app.get_subcommands([](CLI::App*) { return true; })) {
    if (command->get_name() == word) return std::nullopt;
    commands += (commands.empty() ? "" : ", ") + command->get_name();
  }
  return "unknown command '" + word + "'; commands: " + commands;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Columba: plugin-based optimisation for UAV path planning (AOQPIO, PIO, QPIO, PSO, "
      "NLopt and Ceres refiners)",
      "columba"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Print help for every subcommand");
  columba::cli::add_plugins_command(app);
  columba::cli::add_run_command(app);
  columba::cli::add_evaluate_command(app);
  columba::cli::add_export_command(app);
  columba::cli::add_bench_command(app);
  columba::cli::add_table_command(app);
  columba::cli::add_plot_command(app);
  columba::cli::add_report_command(app);
  columba::cli::add_view_command(app);
  if (const auto unknown = unknown_command(app, argc, argv)) {
    std::cerr << "columba: error: " << *unknown << "\nRun with --help for more information.\n";
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  } catch (const std::bad_alloc&) {
    // Sizes the inputs give are bounded (docs/cli.md, "Size limits"), but their products
    // (population x dimension, waypoints x threats) can still exceed this machine's memory.
    std::cerr << "columba: error: out of memory: the run needs more memory than this machine can "
                 "give; lower a size (population, dim, waypoints, runs) or use a larger machine\n";
    return 1;
  } catch (const columba::Error& e) {
    std::cerr << "columba: error: " << e.what() << '\n';
    return e.is_usage() ? 2 : 1;
  } catch (const std::exception& e) {
    std::cerr << "columba: error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
