// `columba view INPUT --out FILE.html`: the interactive page of a run or a campaign
// (view/page.hpp).

#include <filesystem>
#include <iostream>

#include "cli_support.hpp"
#include "columba/error.hpp"
#include "commands.hpp"
#include "view/page.hpp"
#include "view/view_input.hpp"

namespace columba::cli {

namespace {

struct ViewArguments {
  std::string input;
  std::string out;
};

void view(const ViewArguments& args) {
  const ViewInput input = read_view_input(args.input);
  write_view_page(input.records, input.title, args.out);
  std::cout << args.out << '\n';
}

}  // namespace

void add_view_command(CLI::App& app) {
  auto args = std::make_shared<ViewArguments>();
  auto* cmd = app.add_subcommand(
      "view",
      "An interactive page of a run or a campaign (one self-contained HTML file, no network): "
      "terrain, threats and paths in 3-D, convergence and the campaign's table");
  cmd->add_option("input", args->input,
                  "A run record (`columba run --json`), a results.jsonl written by `columba "
                  "bench`, or the folder that holds it")
      ->required()
      ->check(CLI::ExistingPath);
  cmd->add_option("--out", args->out, "The page to write (FILE.html)")->required();
  cmd->callback([args] { view(*args); });
}

}  // namespace columba::cli
