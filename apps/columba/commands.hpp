#pragma once
// The subcommands of `columba`. Each add_*_command registers its options and its action on the
// application; actions throw columba::Error, which main() turns into a message and an exit code
// (2 for usage errors, 1 for failures during a run).

#include <CLI/CLI.hpp>

namespace columba::cli {

void add_plugins_command(CLI::App& app);
void add_run_command(CLI::App& app);
void add_evaluate_command(CLI::App& app);
void add_export_command(CLI::App& app);
void add_bench_command(CLI::App& app);
void add_table_command(CLI::App& app);
void add_plot_command(CLI::App& app);
void add_report_command(CLI::App& app);
void add_view_command(CLI::App& app);

}  // namespace columba::cli
