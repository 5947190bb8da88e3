#include "path.hpp"

#include "fast_math.hpp"

namespace columba::uav {

namespace {

// Up to this many waypoints, ranks by counting beat insertion sort: W² branch-free comparisons
// vectorise, where insertion sort mispredicts a branch on almost every step of a random vector.
constexpr int kMaxCountingSort = 64;

// Stable: waypoint i goes after every j with u_j < u_i, and after equal u_j with j < i.
COLUMBA_UAV_VECTOR_CLONES
void sort_by_counting(const double* __restrict u, int count, int* __restrict order) {
  for (int i = 0; i < count; ++i) {
    const double ui = u[i];
    long rank = 0;
    for (int j = 0; j < i; ++j) rank += u[j] <= ui;
    for (int j = i + 1; j < count; ++j) rank += u[j] < ui;
    order[rank] = i;
  }
}

// Stable too: an element moves only past strictly larger ones.
void sort_by_insertion(const double* u, int count, int* order) {
  for (int i = 0; i < count; ++i) {
    int j = i;
    while (j > 0 && u[order[j - 1]] > u[i]) {
      order[j] = order[j - 1];
      --j;
    }
    order[j] = i;
  }
}

void sort_by_along_track(const double* u, int count, int* order) {
  if (count <= kMaxCountingSort) {
    sort_by_counting(u, count, order);
  } else {
    sort_by_insertion(u, count, order);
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
