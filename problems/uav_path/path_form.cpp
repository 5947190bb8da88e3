#include "path_form.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "path.hpp"
#include "segment_peaks.hpp"
#include "workspace.hpp"

namespace columba::uav {

namespace {

Bounds strip_box(const Model& m) {
  Bounds box{Vector::Constant(3, std::numeric_limits<double>::infinity()),
             Vector::Constant(3, -std::numeric_limits<double>::infinity())};
  const double w = m.scenario.half_width;
  for (const double u : {0.0, m.track_length}) {
    for (const double v : {-w, w}) {
      double x = 0, y = 0;
      frame_to_world(m, u, v, x, y);
      box.lower.head<2>() = box.lower.head<2>().cwiseMin(Eigen::Vector2d(x, y));
      box.upper.head<2>() = box.upper.head<2>().cwiseMax(Eigen::Vector2d(x, y));
    }
  }
  box.lower[2] = m.scenario.z_min;
  box.upper[2] = m.scenario.z_max;
  return box;
}

Vector point(const Point3& p) { return Eigen::Vector3d(p.x, p.y, p.z); }

// μ times the violation at (x, y, z): the terrain hinge plus every threat hinge.
double point_penalty(const Model& m, double x, double y, double z, double ground) {
  double violation = std::max(ground + m.clearance - z, 0.0);
  for (int k = 0; k < m.threat_count(); ++k) {
    const double d2 = std::max(
        (x - m.threat_x[k]) * (x - m.threat_x[k]) + (y - m.threat_y[k]) * (y - m.threat_y[k]),
        kMinThreatDistanceSquared);
    violation += std::max(m.threat_radius[k] - std::sqrt(d2), 0.0);
  }
  return m.penalty * violation;
}

}  // namespace

UavPathForm::UavPathForm(const Model& model) : model_(model), workspace_(strip_box(model)) {}

Vector UavPathForm::start() const { return point(model_.start); }
Vector UavPathForm::goal() const { return point(model_.goal); }

bool UavPathForm::valid(ConstVectorRef p, double* clearance) const {
  const Model& m = model_;
  double u = 0, v = 0;
  world_to_frame(m, p[0], p[1], u, v);
  const bool encodable = u >= 0 && u <= m.track_length && std::abs(v) <= m.scenario.half_width &&
                         p[2] >= m.scenario.z_min && p[2] <= m.scenario.z_max;
  double margin = p[2] - m.terrain->height(p[0], p[1]) - m.clearance;
  for (int k = 0; k < m.threat_count(); ++k)
    margin = std::min(margin,
                      std::hypot(p[0] - m.threat_x[k], p[1] - m.threat_y[k]) - m.threat_radius[k]);
  if (clearance != nullptr) *clearance = margin;
  return encodable && margin >= 0;
}

std::vector<Vector> UavPathForm::decision_to_waypoints(ConstVectorRef x) const {
  Workspace& ws = thread_workspace(model_);
  place_vertices(model_, x.data(), ws);
  std::vector<Vector> waypoints;
  for (int j = 1; j <= model_.waypoints; ++j)
    waypoints.push_back(Eigen::Vector3d(ws.x[j], ws.y[j], ws.z[j]));
  return waypoints;
}

Vector UavPathForm::waypoints_to_decision(const std::vector<Vector>& waypoints) const {
  const int w = model_.waypoints;
  Vector x(3 * w);
  for (int i = 0; i < w; ++i) {
    const Vector& p = waypoints[static_cast<std::size_t>(i)];
    world_to_frame(model_, p[0], p[1], x[i], x[w + i]);
    x[2 * w + i] = p[2];
  }
  return x;
}

double UavPathForm::vertex_cost(ConstVectorRef p) const {
  return point_penalty(model_, p[0], p[1], p[2], model_.terrain->height(p[0], p[1]));
}

double UavPathForm::segment_cost(ConstVectorRef a, ConstVectorRef b) const {
  const Model& m = model_;
  const double dx = b[0] - a[0], dy = b[1] - a[1], dz = b[2] - a[2];
  const double len = std::sqrt(dx * dx + dy * dy + dz * dz);
  std::array<double, kSamplesPerSegment> x{}, y{}, z{}, ground{};
  for (int k = 0; k < kSamplesPerSegment; ++k) {
    const double s = kSampleFractions[static_cast<std::size_t>(k)];
    x[k] = a[0] + s * dx;
    y[k] = a[1] + s * dy;
    z[k] = a[2] + s * dz;
  }
  m.terrain->heights(x.size(), x.data(), y.data(), ground.data(), nullptr, nullptr);
  double density = 0, penalty = 0;
  for (int k = 0; k < kSamplesPerSegment; ++k) {
    for (int t = 0; t < m.threat_count(); ++t) {
      const double d2 = std::max((x[k] - m.threat_x[t]) * (x[k] - m.threat_x[t]) +
                                     (y[k] - m.threat_y[t]) * (y[k] - m.threat_y[t]),
                                 kMinThreatDistanceSquared);
      density += m.threat_level[t] / (d2 * d2);
    }
    penalty += point_penalty(m, x[k], y[k], z[k], ground[k]);
  }
  penalty += m.penalty * segment_peak_violation(m, a.data(), b.data());
  return m.c_length * len * len + m.c_threat * len / kSamplesPerSegment * density +
         m.c_altitude * (a[2] + b[2]) / 2 + penalty;
}

void keep_visiting_order(VectorRef decision, int waypoints) {
  constexpr double kTieTolerance = 1e-6;  // km
  for (int i = 1; i < waypoints; ++i)
    if (decision[i] < decision[i - 1] && decision[i] >= decision[i - 1] - kTieTolerance)
      decision[i] = decision[i - 1];
}

}  // namespace columba::uav
