#include "plot/figures.hpp"

#include <cmath>
#include <iostream>

namespace columba::cli {

bool has_finite_cost(const ProblemPlots& problem) {
  for (const auto& curve : problem.curves)
    for (const double mean : curve.mean)
      if (std::isfinite(mean)) return true;
  return false;
}

std::vector<std::string> plot_problem(const PlotData& data, const ProblemPlots& problem,
                                      const std::filesystem::path& folder) {
  if (!has_finite_cost(problem)) {
    std::cerr << "columba: note: " << problem.label
              << ": no run found a finite cost; no figures for it\n";
    return {};
  }
  std::vector<std::string> names{plot_convergence(data, problem, folder)};
  if (problem.paths.empty() && problem.fleets.empty()) return names;
  if (!problem.world.terrain && problem.world.threats.empty())
    std::cerr << "columba: note: " << problem.label << ": no world (terrain, threats) in the "
              << "reports; give one with --world " << problem.label << "=FILE.json\n";
  const auto path_figures = [&](const ProblemPlots& view) {
    names.push_back(plot_top_view(view, folder));
    names.push_back(plot_3d_view(view, folder));
    names.push_back(plot_altitude(view, folder));
  };
  if (!problem.paths.empty()) path_figures(problem);
  for (const BestFleet& fleet : problem.fleets) path_figures(fleet_view(data, problem, fleet));
  if (const std::string name = plot_separation(data, problem, folder); !name.empty())
    names.push_back(name);
  return names;
}

}  // namespace columba::cli
