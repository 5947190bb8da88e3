#include "report.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "cost.hpp"
#include "workspace.hpp"

namespace columba::uav {

namespace {

constexpr double kDegrees = 180.0 / std::numbers::pi;

nlohmann::json vertex(const Workspace& ws, int j) { return {ws.x[j], ws.y[j], ws.z[j]}; }

double min_clearance(const Model& m, const Workspace& ws) {
  double lowest = std::numeric_limits<double>::infinity();
  for (int j = 0; j < m.check_count(); ++j) lowest = std::min(lowest, ws.z[j] - ws.ground[j]);
  // A terrain peak's gap is z_g + clearance − z (segment_peaks.hpp).
  for (int p = 0; p < m.peak_count(); p += m.peaks_per_segment())
    lowest = std::min(lowest, m.clearance - ws.peak_gap[p]);
  return lowest;
}

double max_climb_deg(const Model& m, const Workspace& ws) {
  double steepest = 0;
  for (int i = 0; i < m.segment_count(); ++i) {
    const double horizontal = std::hypot(ws.seg_dx[i], ws.seg_dy[i]);
    steepest = std::max(steepest, std::atan2(std::abs(ws.seg_dz[i]), horizontal));
  }
  return steepest * kDegrees;
}

// The turns at P_1..P_W: the angle between the horizontal directions of the segments before and
// after each vertex, skipping a vertex next to a segment of zero horizontal length.
struct Turns {
  double sharpest = 0;  // degrees
  double mean = 0;      // degrees, over the vertices not skipped; 0 when all are
};

Turns turns(const Model& m, const Workspace& ws) {
  Turns t;
  double sum = 0;
  int counted = 0;
  for (int i = 1; i < m.segment_count(); ++i) {  // the turn at P_i, between segments i and i+1
    const double ax = ws.seg_dx[i - 1], ay = ws.seg_dy[i - 1];
    const double bx = ws.seg_dx[i], by = ws.seg_dy[i];
    if ((ax == 0 && ay == 0) || (bx == 0 && by == 0)) continue;
    const double angle = std::atan2(std::abs(ax * by - ay * bx), ax * bx + ay * by);
    t.sharpest = std::max(t.sharpest, angle * kDegrees);
    sum += angle;
    ++counted;
  }
  if (counted > 0) t.mean = sum / counted * kDegrees;
  return t;
}

}  // namespace

nlohmann::json report(const Model& m, const double* decision) {
  Workspace& ws = thread_workspace(m);
  const CostTerms terms = forward(m, decision, ws, false);
  nlohmann::json waypoints = nlohmann::json::array();
  for (int j = 1; j <= m.waypoints; ++j) waypoints.push_back(vertex(ws, j));
  nlohmann::json ground = nlohmann::json::array();
  for (int j = 0; j < m.vertex_count(); ++j) ground.push_back(m.terrain->height(ws.x[j], ws.y[j]));
  double path_length = 0;
  const Turns turn = turns(m, ws);
  for (int i = 0; i < m.segment_count(); ++i) path_length += ws.seg_len[i];
  return {
      {"start", vertex(ws, 0)},
      {"goal", vertex(ws, m.waypoints + 1)},
      {"waypoints", std::move(waypoints)},
      {"ground", std::move(ground)},
      {"cost", terms.total},
      {"length_cost", terms.length},
      {"threat_cost", terms.threat},
      {"altitude_cost", terms.altitude},
      {"violation", terms.violation},
      {"feasible", terms.violation == 0},
      {"path_length", path_length},
      {"min_clearance", min_clearance(m, ws)},
      {"max_climb_deg", max_climb_deg(m, ws)},
      {"max_turn_deg", turn.sharpest},
      {"mean_turn_deg", turn.mean},
  };
}

}  // namespace columba::uav
