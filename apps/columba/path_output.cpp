#include "path_output.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <sstream>

#include "cli_support.hpp"
#include "columba/campaign/report_keys.hpp"
#include "columba/error.hpp"

namespace columba::cli {

namespace keys = campaign::report_keys;

nlohmann::json path_from_report(const nlohmann::json& report, const std::string& problem) {
  nlohmann::json path;
  if (report.is_object() && report.contains(keys::path)) {
    path = report[keys::path];
  } else if (report.is_object() && report.contains(keys::waypoints) &&
             report.contains(keys::start) && report.contains(keys::goal) &&
             report[keys::waypoints].is_array()) {
    path = nlohmann::json::array({report[keys::start]});
    for (const auto& p : report[keys::waypoints]) path.push_back(p);
    path.push_back(report[keys::goal]);
  } else {
    throw usage_error("problem '" + problem +
                      "' reports no path (\"path\", or \"start\", "
                      "\"waypoints\" and \"goal\"), so there is no path to write or draw");
  }
  if (!path.is_array())
    throw usage_error("problem '" + problem +
                      "' reports a \"path\" that is not an array of points");
  for (std::size_t i = 0; i < path.size(); ++i) {
    const auto& p = path[i];
    if (!p.is_array() || p.size() != 3 || !p[0].is_number() || !p[1].is_number() ||
        !p[2].is_number())
      throw usage_error("problem '" + problem + "' reports path vertex " + std::to_string(i) +
                        " as " + p.dump() +
                        "; a path's vertices must be [x, y, z] (docs/plugins.md, report keys)");
  }
  return path;
}

void write_path_csv(const nlohmann::json& report, const std::string& problem,
                    const std::filesystem::path& file) {
  std::ostringstream csv;
  csv.precision(17);
  csv << "x,y,z\n";
  for (const auto& p : path_from_report(report, problem))
    csv << p[0].get<double>() << ',' << p[1].get<double>() << ',' << p[2].get<double>() << '\n';
  write_text(file, csv.str());
}

namespace {

// The problem's own path at the middle of its bounds, or nothing when its report has none.
std::optional<nlohmann::json> reference_path(const Problem& problem) {
  const Bounds& bounds = problem.bounds();
  const Vector middle = 0.5 * (bounds.lower + bounds.upper);
  try {
    return path_from_report(problem.report(middle), problem.name());
  } catch (const Error&) {
    return std::nullopt;
  }
}

bool same_point(const nlohmann::json& a, const nlohmann::json& b) {
  for (std::size_t i = 0; i < 3; ++i) {
    const double x = a[i].get<double>(), y = b[i].get<double>();
    if (!(std::abs(x - y) <= kEndpointTolerance * std::max({1.0, std::abs(x), std::abs(y)})))
      return false;
  }
  return true;
}

std::string point_text(const nlohmann::json& p) {
  std::ostringstream text;
  text.precision(10);
  text << '(' << p[0].get<double>() << ", " << p[1].get<double>() << ", " << p[2].get<double>()
       << ')';
  return text.str();
}

}  // namespace

nlohmann::json waypoints_for_import(const nlohmann::json& points, const Problem& problem,
                                    const std::string& source) {
  const auto path = reference_path(problem);
  if (!path || path->size() < 2) return points;
  const std::size_t w = path->size() - 2;
  if (points.size() == w) return points;
  const nlohmann::json &start = path->front(), &goal = path->back();
  if (points.size() == w + 2 && same_point(points.front(), start) &&
      same_point(points.back(), goal))
    return nlohmann::json(points.begin() + 1, points.end() - 1);
  throw usage_error(source + ": " + std::to_string(points.size()) + " points, but problem '" +
                    problem.name() + "' takes its " + std::to_string(w) +
                    " waypoints (start and goal excluded), or " + std::to_string(w + 2) +
                    " points whose first is its start " + point_text(start) +
                    " and last its goal " + point_text(goal) + " (as `run --path-out` writes)");
}

namespace {

bool parse_number(const std::string& text, double& value) {
  const auto first = text.find_first_not_of(" \t\r");
  const auto last = text.find_last_not_of(" \t\r");
  if (first == std::string::npos) return false;
  const char* begin = text.data() + first;
  const char* end = text.data() + last + 1;
  const auto [stop, error] = std::from_chars(begin, end, value);
  return error == std::errc() && stop == end;
}

}  // namespace

nlohmann::json read_points_csv(const std::filesystem::path& file) {
  return parse_points_csv(read_text(file), file.string());
}

nlohmann::json parse_points_csv(std::string_view text, const std::string& source) {
  std::istringstream lines{std::string(text)};
  nlohmann::json points = nlohmann::json::array();
  std::string line;
  for (int number = 1; std::getline(lines, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
    std::vector<double> values;
    std::istringstream fields(line);
    std::string field;
    while (std::getline(fields, field, ',')) {
      double v = 0.0;
      if (!parse_number(field, v)) {
        values.clear();
        break;
      }
      values.push_back(v);
    }
    if (values.size() != 3) {
      if (number == 1 && points.empty()) continue;  // a header line such as "x,y,z"
      throw usage_error(source + ":" + std::to_string(number) +
                        ": expected three numbers x,y,z, got '" + line + "'");
    }
    points.push_back(values);
  }
  if (points.empty()) throw usage_error(source + ": no x,y,z points");
  return points;
}

}  // namespace columba::cli
