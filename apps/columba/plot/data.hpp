#pragma once
// What `columba plot` draws, gathered from a campaign's records: per problem, the convergence of
// every pipeline (mean and interquartile range of the best cost per iteration over the runs), the
// iterations where a phase starts (the pigeon solvers' landmark phase, a pipeline's next stage),
// and each pipeline's best path with the world under it, or, for a fleet, each pipeline's best
// run with every vehicle's path and speed.

#include <array>
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "plot/separation.hpp"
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

// A path a figure draws: a pipeline's best path, or a vehicle of a fleet's best run.
struct BestPath {
  std::size_t pipeline = 0;  // the pipeline's index into PlotData::pipelines
  std::int64_t run = 0;
  double cost = 0;
  std::vector<Point3D> vertices;
  std::size_t colour = 0;  // pipeline_colour's index: the pipeline's, or the vehicle's
  std::string title;       // the legend entry
  std::string stem;        // names its data files
};

// The best run of a fleet problem (a report with "vehicles") for one pipeline.
struct BestFleet {
  std::size_t pipeline = 0;
  std::int64_t run = 0;
  double cost = 0;
  double separation = 0;  // d (km), the report's "separation"
  std::vector<FleetVehicle> vehicles;
};

struct ProblemPlots {
  std::string label;
  std::string stem;     // names its figures: file_stem(label), or with the fleet's pipeline
  std::string subject;  // what its path figures show, for their titles
  std::vector<ConvergenceCurve> curves;
  std::vector<PhaseStart> phases;  // distinct, by iteration
  std::vector<BestPath> paths;     // empty when the problem reports no path
  std::vector<BestFleet> fleets;   // a fleet problem's best run per pipeline, instead of paths
  World world;
};

struct PlotData {
  std::vector<std::string> pipelines;  // labels in order of first appearance
  std::vector<ProblemPlots> problems;
};

// Whether the record's report holds a path (report keys "path", or "start", "waypoints", "goal").
bool reports_path(const nlohmann::json& record);
// Whether the record's report is a fleet's ("vehicles", each a path with its "speed").
bool reports_fleet(const nlohmann::json& record);

// The path figures of one fleet run: the problem's world under every vehicle's path, each its
// own colour (the vehicle's index) and legend entry, the figures named LABEL__PIPELINE.
ProblemPlots fleet_view(const PlotData& data, const ProblemPlots& problem, const BestFleet& fleet);

// worlds: a world per problem label given on the command line; otherwise the best record's
// report["world"], if the problem reports one.
PlotData collect_plot_data(const std::vector<nlohmann::json>& records,
                           const std::map<std::string, World>& worlds);

}  // namespace columba::cli
