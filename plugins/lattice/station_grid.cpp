#include "station_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "columba/error.hpp"

namespace columba::lattice {

namespace {

Vector horizontal(Vector v, int dimension) {
  if (dimension == 3) v[2] = 0;
  return v;
}

}  // namespace

StationGrid::StationGrid(const PathForm& form)
    : form_(form),
      stations_(form.waypoint_count()),
      dimension_(static_cast<int>(form.start().size())),
      start_(form.start()),
      goal_(form.goal()) {
  if (dimension_ != 2 && dimension_ != 3)
    throw usage_error("the lattice plans in 2-D or 3-D workspaces; this one has " +
                      std::to_string(dimension_) + " coordinates");
  track_ = horizontal(goal_ - start_, dimension_);
  const double length = track_.norm();
  if (!(length > 0)) throw usage_error("the lattice needs start and goal apart horizontally");
  along_ = track_ / length;
  normal_ = Vector::Zero(dimension_);
  normal_[0] = -along_[1];
  normal_[1] = along_[0];
  spacing_ = length / (stations_ + 1);
  // The lateral extent: the workspace box's corners seen across the track.
  const Bounds& box = form.workspace();
  lateral_min_ = std::numeric_limits<double>::infinity();
  lateral_max_ = -lateral_min_;
  for (const double x : {box.lower[0], box.upper[0]}) {
    for (const double y : {box.lower[1], box.upper[1]}) {
      const double lateral = normal_[0] * (x - start_[0]) + normal_[1] * (y - start_[1]);
      lateral_min_ = std::min(lateral_min_, lateral);
      lateral_max_ = std::max(lateral_max_, lateral);
    }
  }
  if (has_altitude()) {
    altitude_min_ = box.lower[2];
    altitude_max_ = box.upper[2];
  }
}

double StationGrid::lateral_of(const Vector& p) const { return normal_.dot(p - start_); }

Vector StationGrid::point(double station, double lateral, double altitude) const {
  Vector p(dimension_);
  place(station, lateral, altitude, p);
  return p;
}

void StationGrid::place(double station, double lateral, double altitude, Vector& p) const {
  const double t = station / (stations_ + 1);
  for (int i = 0; i < dimension_; ++i) p[i] = start_[i] + t * track_[i] + lateral * normal_[i];
  if (has_altitude()) p[2] = altitude;
}

std::vector<Node> StationGrid::nodes(int station, double lateral0, double dl, int lateral_count,
                                     double altitude0, double dz, int altitude_count) const {
  std::vector<Node> valid, all;
  for (int i = 0; i < lateral_count; ++i) {
    const double lateral = lateral0 + i * dl;
    if (lateral < lateral_min_ - 1e-12 || lateral > lateral_max_ + 1e-12) continue;
    for (int k = 0; k < (has_altitude() ? altitude_count : 1); ++k) {
      const double altitude = has_altitude() ? altitude0 + k * dz : 0.0;
      if (has_altitude() && (altitude < altitude_min_ - 1e-12 || altitude > altitude_max_ + 1e-12))
        continue;
      Node node{lateral, altitude, point(station, lateral, altitude)};
      if (form_.valid(node.point, nullptr)) valid.push_back(node);
      all.push_back(std::move(node));
    }
  }
  return valid.empty() ? all : valid;
}

}  // namespace columba::lattice
