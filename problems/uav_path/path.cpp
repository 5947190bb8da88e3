#include "path.hpp"

namespace columba::uav {

namespace {

// Insertion sort of waypoint indices by u: stable (an element moves only past strictly larger
// ones), allocation-free and the fastest choice for the few dozen waypoints of a path.
void sort_by_along_track(const double* u, int count, int* order) {
  for (int i = 0; i < count; ++i) {
    int j = i;
    while (j > 0 && u[order[j - 1]] > u[i]) {
      order[j] = order[j - 1];
      --j;
    }
    order[j] = i;
  }
}

}  // namespace

void frame_to_world(const Model& m, double u, double v, double& x, double& y) {
  x = m.start.x + u * m.ex + v * m.nx;
  y = m.start.y + u * m.ey + v * m.ny;
}

void world_to_frame(const Model& m, double x, double y, double& u, double& v) {
  const double dx = x - m.start.x, dy = y - m.start.y;
  u = dx * m.ex + dy * m.ey;
  v = dx * m.nx + dy * m.ny;
}

void place_vertices(const Model& m, const double* decision, Workspace& ws) {
  const int w = m.waypoints;
  sort_by_along_track(decision, w, ws.order.data());
  ws.x[0] = m.start.x;
  ws.y[0] = m.start.y;
  ws.z[0] = m.start.z;
  for (int j = 1; j <= w; ++j) {
    const int q = ws.order[static_cast<std::size_t>(j - 1)];
    frame_to_world(m, decision[q], decision[w + q], ws.x[j], ws.y[j]);
    ws.z[j] = decision[2 * w + q];
  }
  ws.x[w + 1] = m.goal.x;
  ws.y[w + 1] = m.goal.y;
  ws.z[w + 1] = m.goal.z;
}

}  // namespace columba::uav
