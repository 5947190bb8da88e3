#pragma once
// The figures of `columba plot`, one function each; every one writes NAME.gp, its data files,
// NAME.png and NAME.svg into `folder` and returns NAME.
//
//   convergence_LABEL  mean best cost against iteration per pipeline, interquartile band, a dashed
//                      line where a phase starts (paper Figs. 6-8)
//   topview_LABEL      each pipeline's best path over the terrain (colour map) with the threat
//                      cylinders as circles (Figs. 3a-5a, from above)
//   view3d_LABEL       the same in 3-D
//   altitude_LABEL     the altitude of each best path against along-track distance, the terrain
//                      under it filled (Figs. 3b-5b)
// A fleet (reports with "vehicles") gets, instead of the three path figures, the same three of
// each pipeline's best run with every vehicle its own colour and legend entry,
// topview_LABEL__PIPELINE, view3d_LABEL__PIPELINE, altitude_LABEL__PIPELINE, and
//   separation_LABEL   the distance between the closest pair of vehicles over time of each
//                      pipeline's best run (plot/separation.hpp), the separation d as a line
// The path figures need paths: problems whose reports have none get only the convergence figure.
// plot_problem draws every figure a problem has, in the order above.

#include <filesystem>
#include <string>
#include <vector>

#include "plot/data.hpp"

namespace columba::cli {

std::string plot_convergence(const PlotData& data, const ProblemPlots& problem,
                             const std::filesystem::path& folder);
// The path figures draw problem.paths, named by problem.stem and titled by problem.subject.
std::string plot_top_view(const ProblemPlots& problem, const std::filesystem::path& folder);
std::string plot_3d_view(const ProblemPlots& problem, const std::filesystem::path& folder);
std::string plot_altitude(const ProblemPlots& problem, const std::filesystem::path& folder);
// Of problem.fleets, those with two vehicles or more; an empty name when there is none.
std::string plot_separation(const PlotData& data, const ProblemPlots& problem,
                            const std::filesystem::path& folder);

// The time grid of the separation figure: intervals of separation_over_time.
inline constexpr int kSeparationIntervals = 2000;

// Whether some run of the problem found a finite cost (there is a curve to draw).
bool has_finite_cost(const ProblemPlots& problem);

// Every figure of the problem; their names. A problem without a finite cost gets none, and a
// problem with paths but no world (terrain, threats) its figures without one; each is noted on
// stderr (the second with the --world option that gives a world).
std::vector<std::string> plot_problem(const PlotData& data, const ProblemPlots& problem,
                                      const std::filesystem::path& folder);

}  // namespace columba::cli
