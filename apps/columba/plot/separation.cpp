#include "plot/separation.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace columba::cli {

namespace {

using Point = std::array<double, 3>;

double distance(const Point& a, const Point& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

double path_length(const FleetVehicle& vehicle) {
  double s = 0;
  for (std::size_t e = 1; e < vehicle.path.size(); ++e)
    s += distance(vehicle.path[e - 1], vehicle.path[e]);
  return s;
}

}  // namespace

double arrival_time(const FleetVehicle& vehicle) { return path_length(vehicle) / vehicle.speed; }

Point position_at(const FleetVehicle& vehicle, double t) {
  double left = vehicle.speed * t;  // arc length still to fly
  for (std::size_t e = 1; e < vehicle.path.size(); ++e) {
    const Point& a = vehicle.path[e - 1];
    const Point& b = vehicle.path[e];
    const double l = distance(a, b);
    if (left < l) {
      const double lambda = left / l;
      return {a[0] + lambda * (b[0] - a[0]), a[1] + lambda * (b[1] - a[1]),
              a[2] + lambda * (b[2] - a[2])};
    }
    left -= l;
  }
  return vehicle.path.back();
}

double closest_pair_distance(const std::vector<FleetVehicle>& vehicles, double t) {
  double closest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < vehicles.size(); ++i)
    for (std::size_t j = i + 1; j < vehicles.size(); ++j)
      if (t <= std::min(arrival_time(vehicles[i]), arrival_time(vehicles[j])))
        closest =
            std::min(closest, distance(position_at(vehicles[i], t), position_at(vehicles[j], t)));
  return closest;
}

SeparationCurve separation_over_time(const std::vector<FleetVehicle>& vehicles, int intervals) {
  SeparationCurve curve;
  if (vehicles.size() < 2) return curve;
  std::vector<double> arrivals;
  for (const auto& v : vehicles) arrivals.push_back(arrival_time(v));
  std::sort(arrivals.begin(), arrivals.end(), std::greater<>());
  const double end = arrivals[1];
  for (int n = 0; n <= intervals; ++n) {
    const double t = n == intervals ? end : end * n / intervals;
    curve.time.push_back(t);
    curve.distance.push_back(closest_pair_distance(vehicles, t));
  }
  return curve;
}

}  // namespace columba::cli
