// separation_LABEL: the closest pair of vehicles over time (plot/separation.hpp) of each
// pipeline's best fleet run, against the separation d the fleet must keep.

#include <algorithm>

#include "columba/campaign/text_table.hpp"
#include "plot/figures.hpp"
#include "plot/gnuplot.hpp"

namespace columba::cli {

namespace {

std::string curve_data(const SeparationCurve& curve) {
  std::string text = "# time_s closest_pair_km\n";
  for (std::size_t n = 0; n < curve.time.size(); ++n)
    text += data_number(curve.time[n]) + " " + data_number(curve.distance[n]) + "\n";
  return text;
}

}  // namespace

std::string plot_separation(const PlotData& data, const ProblemPlots& problem,
                            const std::filesystem::path& folder) {
  std::vector<std::pair<const BestFleet*, SeparationCurve>> curves;
  double end = 0, separation = 0;
  for (const BestFleet& fleet : problem.fleets) {
    SeparationCurve curve = separation_over_time(fleet.vehicles, kSeparationIntervals);
    if (curve.time.empty()) continue;
    end = std::max(end, curve.time.back());
    separation = std::max(separation, fleet.separation);
    curves.emplace_back(&fleet, std::move(curve));
  }
  if (curves.empty()) return "";
  const std::string name = "separation_" + problem.stem;
  // The key goes below the plot, one row per entry (d, then each pipeline), as the top view's:
  // the bottom margin leaves it those rows under the x axis's tick labels and title.
  const int key_rows = static_cast<int>(curves.size()) + 1;
  const int height = 600 + 20 * key_rows;
  GnuplotFigure figure(folder, name, 1000, height);
  auto& script = figure.script();
  script << "set lmargin at screen 0.09\nset rmargin at screen 0.96\n"
         << "set bmargin at screen " << data_number((100.0 + 20.0 * key_rows) / height)
         << "\nset tmargin at screen " << data_number(1 - 45.0 / height) << "\n"
         << "set key at screen 0.5, screen " << data_number(8.0 / height)
         << " center bottom vertical box opaque\n";
  script << "set title "
         << gnuplot_quote("Closest pair of vehicles over time on " + problem.label +
                          ": each pipeline's best run")
         << "\nset xlabel 'time since take-off (s)'\nset ylabel 'distance between the closest "
            "pair in the air (km)'\n"
         << "set grid\nset border back\n"
         << "set xrange [0:" << data_number(end) << "]\nset yrange [0:*]\n";
  script << "plot "
         << figure.data_file("d", "0 " + data_number(separation) + "\n" + data_number(end) + " " +
                                      data_number(separation) + "\n")
         << " using 1:2 with lines dashtype 2 linewidth 2 linecolor rgb '#c00000' title "
         << gnuplot_quote("separation d = " + campaign::format_number(separation, 4) + " km");
  for (const auto& [fleet, curve] : curves) {
    const double closest = *std::min_element(curve.distance.begin(), curve.distance.end());
    script << ", \\\n     "
           << figure.data_file(file_stem(data.pipelines[fleet->pipeline]), curve_data(curve))
           << " using 1:2 with lines linewidth 2.5 linecolor rgb "
           << gnuplot_quote(pipeline_colour(fleet->pipeline)) << " title "
           << gnuplot_quote(data.pipelines[fleet->pipeline] + " (run " +
                            std::to_string(fleet->run) + "), closest " +
                            campaign::format_number(closest, 4) + " km");
  }
  script << "\n";
  figure.render();
  return name;
}

}  // namespace columba::cli
