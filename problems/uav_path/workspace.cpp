#include "workspace.hpp"

namespace columba::uav {

namespace {

template <class T>
void grow(std::vector<T>& v, int size) {
  if (static_cast<int>(v.size()) < size) v.resize(static_cast<std::size_t>(size));
}

}  // namespace

void Workspace::fit(const Model& m) {
  grow(order, m.waypoints);
  grow(order_scratch, m.waypoints);
  for (auto* v :
       {&x, &y, &z, &ground, &ground_dx, &ground_dy, &threat_hinge, &adj_x, &adj_y, &adj_z}) {
    grow(*v, m.check_count());
  }
  for (auto* v : {&seg_dx, &seg_dy, &seg_dz, &seg_len}) grow(*v, m.segment_count());
  for (auto* v : {&piece_z, &piece_dx, &piece_dy}) grow(*v, m.terrain->pieces() * m.check_count());
  for (auto* v : {&peak_t, &peak_gap, &peak_gx, &peak_gy, &peak_gz}) grow(*v, m.peak_count());
  grow(threat_density, m.sample_count());
  grow(sample_len, m.sample_count());
}

Workspace& thread_workspace(const Model& model) {
  thread_local Workspace workspace;
  workspace.fit(model);
  return workspace;
}

}  // namespace columba::uav
