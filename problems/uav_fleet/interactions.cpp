#include "interactions.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace columba::fleet {

namespace {

// Separation is floored like a threat distance (uav::kMinThreatDistance), so the row is smooth
// wherever it has a gradient.
constexpr double kMinSeparation = uav::kMinThreatDistance;

struct Adjoints {
  double length = 0, speed = 0;  // ∂row/∂S and ∂row/∂v of one vehicle
};

void apply(const uav::Model& model, const Trajectory& t, VertexAdjoint& vertices, const Adjoints& a,
           double* grad) {
  if (grad == nullptr) return;
  add_length_adjoint(model, t, a.length, vertices);
  add_to_block(model, t, vertices, grad);
  grad[model.dimension()] += a.speed;
}

double separation_row(const FleetModel& m, const std::vector<Trajectory>& traj, VehiclePair pair,
                      int r, double weight, double* grad_i, double* grad_j, PairScratch& scratch) {
  const Trajectory& ti = traj[static_cast<std::size_t>(pair.i)];
  const Trajectory& tj = traj[static_cast<std::size_t>(pair.j)];
  const bool i_first = ti.arrival <= tj.arrival;
  const Trajectory& ta = i_first ? ti : tj;
  const Trajectory& tb = i_first ? tj : ti;
  const double tau = static_cast<double>(r + 1) / m.time_samples;
  const double time = tau * ta.arrival;
  const double b_along = tb.speed * time;
  const bool b_landed = b_along >= tb.length;
  const PathPoint pa = point_at(ta, tau * ta.length);
  const PathPoint pb = point_at(tb, b_landed ? tb.length : b_along);
  const PathPoint& pi = i_first ? pa : pb;
  const PathPoint& pj = i_first ? pb : pa;
  const double ox = pi.x - pj.x, oy = pi.y - pj.y, oz = pi.z - pj.z;
  const double distance = std::sqrt(ox * ox + oy * oy + oz * oz);
  const double row = m.separation - std::max(distance, kMinSeparation);
  if ((grad_i == nullptr && grad_j == nullptr) || weight == 0 || !(distance > kMinSeparation))
    return row;
  const uav::Model& mi = m.vehicles[static_cast<std::size_t>(pair.i)];
  const uav::Model& mj = m.vehicles[static_cast<std::size_t>(pair.j)];
  scratch.first.reset(mi);
  scratch.second.reset(mj);
  const double w = weight / distance;
  const double along_i = add_point_adjoint(mi, ti, pi, -w * ox, -w * oy, -w * oz, scratch.first);
  const double along_j = add_point_adjoint(mj, tj, pj, w * ox, w * oy, w * oz, scratch.second);
  const double along_a = i_first ? along_i : along_j, along_b = i_first ? along_j : along_i;
  Adjoints a{tau * along_a, 0.0}, b;
  if (b_landed) {
    b.length = along_b;
  } else {
    b.speed = along_b * time;
    const double time_adjoint = along_b * tb.speed;
    a.length += time_adjoint * tau / ta.speed;
    a.speed -= time_adjoint * time / ta.speed;
  }
  apply(mi, ti, scratch.first, i_first ? a : b, grad_i);
  apply(mj, tj, scratch.second, i_first ? b : a, grad_j);
  return row;
}

// sign = +1: T_i − T_j − s; −1: T_j − T_i − s. ∂T/∂S = 1/v, ∂T/∂v = −T/v.
double arrival_row(const FleetModel& m, const std::vector<Trajectory>& traj, VehiclePair pair,
                   double sign, double weight, double* grad_i, double* grad_j,
                   PairScratch& scratch) {
  const Trajectory& ti = traj[static_cast<std::size_t>(pair.i)];
  const Trajectory& tj = traj[static_cast<std::size_t>(pair.j)];
  const double row = sign * (ti.arrival - tj.arrival) - m.tolerance;
  if (weight == 0) return row;
  const auto vehicle = [&](int k, const Trajectory& t, double s, double* grad, VertexAdjoint& v) {
    if (grad == nullptr) return;
    v.reset(m.vehicles[static_cast<std::size_t>(k)]);
    apply(m.vehicles[static_cast<std::size_t>(k)], t, v,
          {s * weight / t.speed, -s * weight * t.arrival / t.speed}, grad);
  };
  vehicle(pair.i, ti, sign, grad_i, scratch.first);
  vehicle(pair.j, tj, -sign, grad_j, scratch.second);
  return row;
}

}  // namespace

double pair_row(const FleetModel& m, const std::vector<Trajectory>& trajectories, VehiclePair pair,
                int r, double weight, double* grad_i, double* grad_j, PairScratch& scratch) {
  if (r < m.time_samples)
    return separation_row(m, trajectories, pair, r, weight, grad_i, grad_j, scratch);
  const double sign = r == m.time_samples ? 1.0 : -1.0;
  return arrival_row(m, trajectories, pair, sign, weight, grad_i, grad_j, scratch);
}

double closest_approach(const FleetModel& m, const std::vector<Trajectory>& trajectories,
                        VehiclePair pair) {
  PairScratch unused;
  double row = -std::numeric_limits<double>::infinity();
  for (int r = 0; r < m.time_samples; ++r)
    row = std::max(row, separation_row(m, trajectories, pair, r, 0.0, nullptr, nullptr, unused));
  return m.separation - row;
}

}  // namespace columba::fleet
