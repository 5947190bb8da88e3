#include <algorithm>
#include <cmath>
#include <limits>

#include "plot/figures.hpp"
#include "plot/gnuplot.hpp"

namespace columba::cli {

namespace {

std::string curve_data(const ConvergenceCurve& curve) {
  std::string text = "# iteration mean q25 q75\n";
  for (std::size_t i = 0; i < curve.iteration.size(); ++i)
    text += std::to_string(curve.iteration[i]) + " " + data_number(curve.mean[i]) + " " +
            data_number(curve.q25[i]) + " " + data_number(curve.q75[i]) + "\n";
  return text;
}

// A log scale when the costs are positive and span more than a decade (a penalised start).
bool wants_log_scale(const ProblemPlots& problem) {
  double low = std::numeric_limits<double>::infinity(), high = 0;
  for (const auto& curve : problem.curves)
    for (std::size_t i = 0; i < curve.iteration.size(); ++i) {
      low = std::min(low, curve.q25[i]);
      high = std::max(high, curve.q75[i]);
    }
  return low > 0 && high / low > 10;
}

void mark_phases(std::ostream& script, const ProblemPlots& problem) {
  for (std::size_t k = 0; k < problem.phases.size(); ++k) {
    const auto x = std::to_string(problem.phases[k].iteration);
    script << "set arrow from " << x << ", graph 0 to " << x
           << ", graph 1 nohead dashtype 2 linewidth 1.5 linecolor rgb '#444444' back\n"
           << "set label " << gnuplot_quote(problem.phases[k].phase + " from " + x) << " at " << x
           << ", graph " << data_number(0.97 - 0.05 * static_cast<double>(k))
           << " offset 0.6,0 textcolor rgb '#444444' front\n";
  }
}

}  // namespace

std::string plot_convergence(const PlotData& data, const ProblemPlots& problem,
                             const std::filesystem::path& folder) {
  const std::string name = "convergence_" + file_stem(problem.label);
  GnuplotFigure figure(folder, name, 1000, 650);
  auto& script = figure.script();
  std::size_t runs = 0;
  for (const auto& curve : problem.curves) runs = std::max(runs, curve.runs);
  script << "set title "
         << gnuplot_quote("Convergence on " + problem.label + ": mean best cost of " +
                          std::to_string(runs) + " runs, band = interquartile range")
         << "\nset xlabel 'iteration'\nset ylabel 'best cost J so far'\n"
         << "set grid\nset key outside right top box\nset border back\n"
         << "set style fill transparent solid 0.18 noborder\n";
  if (wants_log_scale(problem)) script << "set logscale y\n";
  mark_phases(script, problem);
  script << "plot ";
  for (std::size_t i = 0; i < problem.curves.size(); ++i) {
    const auto& curve = problem.curves[i];
    const auto colour = gnuplot_quote(pipeline_colour(curve.pipeline));
    const auto file =
        figure.data_file(file_stem(data.pipelines[curve.pipeline]), curve_data(curve));
    script << (i ? ", \\\n     " : "") << file << " using 1:3:4 with filledcurves fillcolor rgb "
           << colour << " notitle, \\\n     " << file
           << " using 1:2 with lines linewidth 2.5 linecolor rgb " << colour << " title "
           << gnuplot_quote(data.pipelines[curve.pipeline]);
  }
  script << "\n";
  figure.render();
  return name;
}

}  // namespace columba::cli
