#include "resample.hpp"

#include <algorithm>

#include "columba/error.hpp"

namespace columba::ompl {

std::vector<Vector> resample(const std::vector<Vector>& polyline, int waypoints) {
  if (polyline.size() < 2) throw Error("ompl: a path needs a start and a goal to be resampled");
  std::vector<double> at(polyline.size(), 0.0);  // arc length at each vertex
  for (std::size_t i = 1; i < polyline.size(); ++i)
    at[i] = at[i - 1] + (polyline[i] - polyline[i - 1]).norm();
  const double length = at.back();
  std::vector<Vector> points;
  points.reserve(static_cast<std::size_t>(std::max(waypoints, 0)));
  std::size_t segment = 1;  // the segment (segment − 1, segment) holding the next arc length
  for (int j = 1; j <= waypoints; ++j) {
    const double s = length * j / (waypoints + 1);
    while (segment + 1 < polyline.size() && at[segment] < s) ++segment;
    const double span = at[segment] - at[segment - 1];
    const double t = span > 0 ? std::clamp((s - at[segment - 1]) / span, 0.0, 1.0) : 0.0;
    points.push_back(polyline[segment - 1] + t * (polyline[segment] - polyline[segment - 1]));
  }
  return points;
}

}  // namespace columba::ompl
