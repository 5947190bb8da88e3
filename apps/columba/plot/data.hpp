#pragma once
// What `columba plot` draws, gathered from a campaign's records: per problem, the convergence of
// every pipeline (mean and interquartile range of the best cost per iteration over the runs), the
// iterations where a phase starts (the pigeon solvers' landmark phase, a pipeline's next stage),
// and each pipeline's best path with the world under it.

#include <array>
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "plot/world.hpp"

namespace columba::cli {

using Point3D = std::array<double, 3>;

struct ConvergenceCurve {
  std::size_t pipeline = 0;  // index into PlotData::pipelines (fixes the colour)
  std::size_t runs = 0;
  std::vector<std::int64_t> iteration;
  std::vector<double> mean, median, q25, q75;
};

struct PhaseStart {
  std::int64_t iteration = 0;  // the first iteration of the phase
  std::string phase;
};

struct BestPath {
  std::size_t pipeline = 0;
  std::int64_t run = 0;
  double cost = 0;
  std::vector<Point3D> vertices;
};

struct ProblemPlots {
  std::string label;
  std::vector<ConvergenceCurve> curves;
  std::vector<PhaseStart> phases;  // distinct, by iteration
  std::vector<BestPath> paths;     // empty when the problem reports no path
  World world;
};

struct PlotData {
  std::vector<std::string> pipelines;  // labels in order of first appearance
  std::vector<ProblemPlots> problems;
};

// Whether the record's report holds a path (report keys "path", or "start", "waypoints", "goal").
bool reports_path(const nlohmann::json& record);

// worlds: a world per problem label given on the command line; otherwise the best record's
// report["world"], if the problem reports one.
PlotData collect_plot_data(const std::vector<nlohmann::json>& records,
                           const std::map<std::string, World>& worlds);

}  // namespace columba::cli
