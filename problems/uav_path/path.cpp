#include "path.hpp"

#include <algorithm>
#include <utility>

#include "columba/vector_math.hpp"

namespace columba::uav {

namespace {

// Up to this many waypoints, ranks by counting beat insertion sort: W² branch-free comparisons
// vectorise, where insertion sort mispredicts a branch on almost every step of a random vector.
constexpr int kMaxCountingSort = 64;
// Beyond, insertion sort is linear on nearly sorted u (a swarm late in a run) but quadratic on
// random u; it gives up after this many moves per waypoint and leaves the rest to a merge sort.
constexpr long kInsertionMovesPerWaypoint = 8;
// The merge sort's first pass sorts runs of this length by insertion.
constexpr int kMergeRun = 16;

// Stable: waypoint i goes after every j with u_j < u_i, and after equal u_j with j < i.
COLUMBA_VECTOR_CLONES
void sort_by_counting(const double* __restrict u, int count, int* __restrict order) {
  for (int i = 0; i < count; ++i) {
    const double ui = u[i];
    long rank = 0;
    for (int j = 0; j < i; ++j) rank += u[j] <= ui;
    for (int j = i + 1; j < count; ++j) rank += u[j] < ui;
    order[rank] = i;
  }
}

// Insertion sort of the indices order[begin..end) by u, moving at most max_moves entries; false
// (order[begin..end) then a permutation of its input) when that was not enough. Stable: an entry
// moves only past strictly larger ones.
bool insert_sorted(const double* u, int* order, int begin, int end, long max_moves) {
  long moves = 0;
  for (int i = begin + 1; i < end; ++i) {
    const int q = order[i];
    int j = i;
    while (j > begin && u[order[j - 1]] > u[q]) {
      order[j] = order[j - 1];
      --j;
    }
    order[j] = q;
    moves += i - j;
    if (moves > max_moves) return false;
  }
  return true;
}

// Merges the sorted runs from[begin..mid) and from[mid..end) into to[begin..end); on equal u the
// left run's entry comes first, which keeps the sort stable.
void merge_runs(const double* u, const int* from, int* to, int begin, int mid, int end) {
  int a = begin, b = mid, out = begin;
  while (a < mid && b < end) {  // branch-free: which run gives the next entry is a coin toss
    const int left = from[a], right = from[b];
    const bool take_right = u[right] < u[left];
    to[out++] = take_right ? right : left;
    b += take_right;
    a += !take_right;
  }
  while (a < mid) to[out++] = from[a++];
  while (b < end) to[out++] = from[b++];
}

// Bottom-up merge sort of the identity permutation, O(W log W) whatever the input, ping-ponging
// between order and scratch (W entries each) so that it allocates nothing.
void sort_by_merging(const double* u, int count, int* order, int* scratch) {
  for (int i = 0; i < count; ++i) order[i] = i;
  for (int begin = 0; begin < count; begin += kMergeRun) {
    insert_sorted(u, order, begin, std::min(begin + kMergeRun, count), kMergeRun * kMergeRun);
  }
  int* from = order;
  int* to = scratch;
  for (int width = kMergeRun; width < count; width *= 2) {
    for (int begin = 0; begin < count; begin += 2 * width) {
      const int mid = std::min(begin + width, count), end = std::min(begin + 2 * width, count);
      merge_runs(u, from, to, begin, mid, end);
    }
    std::swap(from, to);
  }
  if (from != order) std::copy_n(from, count, order);
}

void sort_by_insertion_or_merging(const double* u, int count, int* order, int* scratch) {
  for (int i = 0; i < count; ++i) order[i] = i;
  if (!insert_sorted(u, order, 0, count, kInsertionMovesPerWaypoint * count)) {
    sort_by_merging(u, count, order, scratch);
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

void sort_along_track(const double* u, int count, int* order, int* scratch, SortMethod method) {
  if (method == SortMethod::automatic) {
    method = count <= kMaxCountingSort ? SortMethod::counting : SortMethod::insertion_or_merge;
  }
  switch (method) {
    case SortMethod::counting:
      sort_by_counting(u, count, order);
      break;
    case SortMethod::insertion_or_merge:
      sort_by_insertion_or_merging(u, count, order, scratch);
      break;
    case SortMethod::merge:
      sort_by_merging(u, count, order, scratch);
      break;
    case SortMethod::automatic:  // resolved above
      break;
  }
}

void place_vertices(const Model& m, const double* decision, Workspace& ws) {
  const int w = m.waypoints;
  sort_along_track(decision, w, ws.order.data(), ws.order_scratch.data());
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
