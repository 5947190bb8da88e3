#include <algorithm>
#include <cmath>
#include <numbers>

#include "plot/figures.hpp"
#include "plot/gnuplot.hpp"

namespace columba::cli {

namespace {

struct Extent {
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
};

Extent extent_of(const ProblemPlots& problem) {
  Extent e{INFINITY, -INFINITY, INFINITY, -INFINITY};
  auto cover = [&](double x, double y, double r) {
    e.x0 = std::min(e.x0, x - r), e.x1 = std::max(e.x1, x + r);
    e.y0 = std::min(e.y0, y - r), e.y1 = std::max(e.y1, y + r);
  };
  for (const auto& path : problem.paths)
    for (const auto& v : path.vertices) cover(v[0], v[1], 0);
  for (const auto& t : problem.world.threats) cover(t.x, t.y, t.radius);
  const double pad = 0.04 * std::max(e.x1 - e.x0, e.y1 - e.y0);
  return {e.x0 - pad, e.x1 + pad, e.y0 - pad, e.y1 + pad};
}

// The terrain on an n x n grid, rows of constant y separated by blank lines (gnuplot's grid form).
std::string terrain_grid(const Terrain2D& terrain, const Extent& e, int n) {
  std::string text = "# x y terrain_height\n";
  for (int j = 0; j < n; ++j) {
    const double y = e.y0 + (e.y1 - e.y0) * j / (n - 1);
    for (int i = 0; i < n; ++i) {
      const double x = e.x0 + (e.x1 - e.x0) * i / (n - 1);
      text +=
          data_number(x) + " " + data_number(y) + " " + data_number(terrain.height(x, y)) + "\n";
    }
    text += "\n";
  }
  return text;
}

std::string path_data(const BestPath& path) {
  std::string text = "# x y z\n";
  for (const auto& v : path.vertices)
    text += data_number(v[0]) + " " + data_number(v[1]) + " " + data_number(v[2]) + "\n";
  return text;
}

// The world's start and goal, or every path's own (a fleet's vehicles each have theirs).
std::vector<Point3D> endpoints(const ProblemPlots& problem) {
  if (problem.world.start && problem.world.goal) return {*problem.world.start, *problem.world.goal};
  std::vector<Point3D> ends;
  for (const auto& path : problem.paths)
    for (const Point3D& p : {path.vertices.front(), path.vertices.back()})
      if (std::find(ends.begin(), ends.end(), p) == ends.end()) ends.push_back(p);
  return ends;
}

// The same colours for the same heights in the top view and the 3-D view.
void terrain_palette(std::ostream& script, const ProblemPlots& problem, const Extent& e) {
  if (!problem.world.terrain) return;
  double low = INFINITY, high = -INFINITY;
  constexpr int kProbes = 161;
  for (int j = 0; j < kProbes; ++j)
    for (int i = 0; i < kProbes; ++i) {
      const double z = problem.world.terrain->height(e.x0 + (e.x1 - e.x0) * i / (kProbes - 1),
                                                     e.y0 + (e.y1 - e.y0) * j / (kProbes - 1));
      low = std::min(low, z), high = std::max(high, z);
    }
  // Flat ground (a fleet's test field) still needs a range for the colours: a kilometre about it.
  if (!(high > low)) low -= 0.5, high += 0.5;
  script << "set palette defined (0 '#31694b', 0.35 '#9dbf6f', 0.65 '#e3d29b', 1 '#9c7650')\n"
         << "set cbrange [" << data_number(low) << ":" << data_number(high) << "]\n"
         << "set format cb '%g'\nset cblabel 'terrain height (km)'\n";
}

// Every path of the figure, one plot clause each; `columns` picks 2-D or 3-D.
std::string path_clauses(const ProblemPlots& problem, GnuplotFigure& figure,
                         const std::string& columns) {
  std::string clauses;
  for (const auto& path : problem.paths)
    clauses += ", \\\n     " + figure.data_file("path_" + path.stem, path_data(path)) + " using " +
               columns +
               " with linespoints linewidth 2.5 pointtype 7 pointsize 0.6 linecolor rgb " +
               gnuplot_quote(pipeline_colour(path.colour)) + " title " + gnuplot_quote(path.title);
  return clauses;
}

std::string endpoint_clause(const ProblemPlots& problem, GnuplotFigure& figure, bool three_d) {
  std::string rows;
  for (const Point3D& p : endpoints(problem))
    rows += data_number(p[0]) + " " + data_number(p[1]) + (three_d ? " " + data_number(p[2]) : "") +
            "\n";
  return ", \\\n     " + figure.data_file(three_d ? "ends3d" : "ends", rows) + " using " +
         (three_d ? "1:2:3" : "1:2") +
         " with points pointtype 5 pointsize 1.8 linecolor rgb '#000000' title 'start, goal'";
}

// Threat cylinders as wireframes: circles at the bottom and top, and vertical lines.
std::string cylinder_data(const std::vector<ThreatCircle>& threats, double top) {
  std::string text;
  constexpr int kSides = 48;
  for (const auto& t : threats) {
    for (const double z : {0.0, top}) {
      for (int k = 0; k <= kSides; ++k) {
        const double a = 2 * std::numbers::pi * k / kSides;
        text += data_number(t.x + t.radius * std::cos(a)) + " " +
                data_number(t.y + t.radius * std::sin(a)) + " " + data_number(z) + "\n";
      }
      text += "\n";
    }
    for (int k = 0; k < kSides; k += 6) {
      const double a = 2 * std::numbers::pi * k / kSides;
      const auto xy = data_number(t.x + t.radius * std::cos(a)) + " " +
                      data_number(t.y + t.radius * std::sin(a));
      text += xy + " 0\n" + xy + " " + data_number(top) + "\n\n";
    }
  }
  return text;
}

void axes(std::ostream& script, const Extent& e) {
  script << "set xlabel 'x east (km)'\nset ylabel 'y north (km)'\n"
         << "set xrange [" << data_number(e.x0) << ":" << data_number(e.x1) << "]\n"
         << "set yrange [" << data_number(e.y0) << ":" << data_number(e.y1) << "]\n";
}

}  // namespace

std::string plot_top_view(const ProblemPlots& problem, const std::filesystem::path& folder) {
  const std::string name = "topview_" + problem.stem;
  // The key goes below the map, one row per entry (the paths, the threats, start and goal); the
  // bottom margin leaves it those rows under the x axis's tick labels and title, so that it
  // covers neither them nor the map.
  const int key_rows = static_cast<int>(problem.paths.size()) + 2;
  const int height = 900 + 20 * key_rows;
  GnuplotFigure figure(folder, name, 1000, height);
  auto& script = figure.script();
  const Extent e = extent_of(problem);
  script << "set title " << gnuplot_quote(problem.subject + " on " + problem.label + ", from above")
         << "\nset size ratio -1\nset lmargin at screen 0.09\nset rmargin at screen 0.84\n"
         << "set bmargin at screen " << data_number((100.0 + 20.0 * key_rows) / height)
         << "\nset tmargin at screen " << data_number(1 - 45.0 / height) << "\n"
         << "set key at screen 0.5, screen " << data_number(8.0 / height)
         << " center bottom vertical box opaque\n";
  axes(script, e);
  terrain_palette(script, problem, e);
  script << "set cblabel offset 1.5, 0\n";  // clear of the colour box's tic labels
  std::string clauses;
  if (problem.world.terrain)
    clauses += ", \\\n     " +
               figure.data_file("terrain", terrain_grid(*problem.world.terrain, e, 161)) +
               " using 1:2:3 with image notitle";
  if (!problem.world.threats.empty()) {
    std::string threats;
    for (const auto& t : problem.world.threats)
      threats += data_number(t.x) + " " + data_number(t.y) + " " + data_number(t.radius) + "\n";
    clauses +=
        ", \\\n     " + figure.data_file("threats", threats) +
        " using 1:2:3 with circles linewidth 2 linecolor rgb '#c00000' fillstyle transparent "
        "solid 0.25 border title 'threat (no-fly cylinder)'";
  }
  clauses += path_clauses(problem, figure, "1:2") + endpoint_clause(problem, figure, false);
  script << "plot " << clauses.substr(8) << "\n";
  figure.render();
  return name;
}

std::string plot_3d_view(const ProblemPlots& problem, const std::filesystem::path& folder) {
  const std::string name = "view3d_" + problem.stem;
  GnuplotFigure figure(folder, name, 1100, 850);
  auto& script = figure.script();
  const Extent e = extent_of(problem);
  double top = 0;
  for (const auto& path : problem.paths)
    for (const auto& v : path.vertices) top = std::max(top, v[2]);
  script << "set title " << gnuplot_quote(problem.subject + " on " + problem.label + ", in 3-D")
         << "\nset view 48, 33, 1, 1.1\nset key at screen 0.98, screen 0.93 box opaque\n"
         << "set zlabel 'altitude (km)' rotate parallel\nset xyplane at 0\nset zrange [0:*]\n"
         << "set pm3d depthorder noborder lighting primary 0.45 specular 0.1\n"
         << "set colorbox vertical user origin 0.92, 0.15 size 0.02, 0.4\n";
  axes(script, e);
  terrain_palette(script, problem, e);
  script << "set cblabel offset 2.5, 0\n";  // clear of the narrow colour box's tic labels
  std::string clauses;
  if (problem.world.terrain)
    clauses += ", \\\n     " +
               figure.data_file("terrain", terrain_grid(*problem.world.terrain, e, 61)) +
               " using 1:2:3 with pm3d fillstyle transparent solid 0.45 notitle";
  if (!problem.world.threats.empty())
    clauses += ", \\\n     " +
               figure.data_file("threats", cylinder_data(problem.world.threats, 1.15 * top)) +
               " using 1:2:3 with lines linewidth 1.5 linecolor rgb '#c00000' title 'threat "
               "(no-fly cylinder)'";
  clauses += path_clauses(problem, figure, "1:2:3") + endpoint_clause(problem, figure, true);
  script << "splot " << clauses.substr(8) << "\n";
  figure.render();
  return name;
}

namespace {

// Along-track distance (horizontal), the path's altitude and the terrain under it, sampled finely.
std::string profile_data(const BestPath& path, const World& world) {
  constexpr int kSamples = 20;
  std::string text = "# along_track_km altitude_km terrain_km\n";
  double s = 0;
  for (std::size_t i = 0; i + 1 < path.vertices.size(); ++i) {
    const auto& a = path.vertices[i];
    const auto& b = path.vertices[i + 1];
    const double length = std::hypot(b[0] - a[0], b[1] - a[1]);
    for (int k = 0; k < kSamples || (k == kSamples && i + 2 == path.vertices.size()); ++k) {
      const double t = static_cast<double>(k) / kSamples;
      const double x = a[0] + t * (b[0] - a[0]), y = a[1] + t * (b[1] - a[1]);
      text += data_number(s + t * length) + " " + data_number(a[2] + t * (b[2] - a[2])) + " " +
              (world.terrain ? data_number(world.terrain->height(x, y)) : std::string("NaN")) +
              "\n";
    }
    s += length;
  }
  return text;
}

double along_track_length(const BestPath& path) {
  double s = 0;
  for (std::size_t i = 1; i < path.vertices.size(); ++i)
    s += std::hypot(path.vertices[i][0] - path.vertices[i - 1][0],
                    path.vertices[i][1] - path.vertices[i - 1][1]);
  return s;
}

std::string vertex_profile(const BestPath& path) {
  std::string text;
  double s = 0;
  for (std::size_t i = 0; i < path.vertices.size(); ++i) {
    if (i > 0)
      s += std::hypot(path.vertices[i][0] - path.vertices[i - 1][0],
                      path.vertices[i][1] - path.vertices[i - 1][1]);
    text += data_number(s) + " " + data_number(path.vertices[i][2]) + "\n";
  }
  return text;
}

}  // namespace

std::string plot_altitude(const ProblemPlots& problem, const std::filesystem::path& folder) {
  const std::string name = "altitude_" + problem.stem;
  const int panels = static_cast<int>(problem.paths.size());
  GnuplotFigure figure(folder, name, 1000, 120 + 210 * panels);
  auto& script = figure.script();
  double top = 0, longest = 0;
  for (const auto& path : problem.paths) {
    for (const auto& v : path.vertices) top = std::max(top, v[2]);
    longest = std::max(longest, along_track_length(path));
  }
  script << "set multiplot layout " << panels << ",1 title "
         << gnuplot_quote("Altitude against along-track distance: " + problem.subject + " on " +
                          problem.label)
         << " margins 0.08, 0.97, " << data_number(60.0 / (120 + 210 * panels)) << ", "
         << data_number(1 - 45.0 / (120 + 210 * panels)) << " spacing 0, "
         << data_number(30.0 / (120 + 210 * panels))
         << "\nset ylabel 'altitude (km)'\nset grid\nset key top right box opaque\n"
         << "set xrange [0:"
         << data_number(longest)
         // Headroom above the highest path for the key (two rows at the top right), so that it
         // covers no path and no terrain.
         << "]\nset yrange [0:" << data_number(1.45 * top) << "]\n"
         << "set style fill solid 0.6 noborder\n";
  for (int k = 0; k < panels; ++k) {
    const auto& path = problem.paths[static_cast<std::size_t>(k)];
    const auto& stem = path.stem;
    const auto samples = figure.data_file("profile_" + stem, profile_data(path, problem.world));
    const auto vertices = figure.data_file("vertices_" + stem, vertex_profile(path));
    if (k + 1 == panels) script << "set xlabel 'along-track distance (km)'\n";
    script << "plot ";
    if (problem.world.terrain)
      script << samples
             << " using 1:3 with filledcurves y1=0 fillcolor rgb '#b39b72' title 'terrain under "
                "the path', ";
    script << samples << " using 1:2 with lines linewidth 2.5 linecolor rgb "
           << gnuplot_quote(pipeline_colour(path.colour)) << " title " << gnuplot_quote(path.title)
           << ", " << vertices << " using 1:2 with points pointtype 7 pointsize 0.7 linecolor rgb "
           << gnuplot_quote(pipeline_colour(path.colour)) << " notitle\n";
  }
  script << "unset multiplot\n";
  figure.render();
  return name;
}

}  // namespace columba::cli
