// The decision vector → path transform: frame orientation, the stable sort, the check points.

#include "path.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "bundled_maps.hpp"
#include "cost.hpp"
#include "uav_test_util.hpp"

namespace columba::uav {
namespace {

TEST(Path, NormalIsAlongTrackTurnedPlus90Degrees) {
  auto s = test::small_scenario();
  s["start"] = {0, 0, 2};
  s["goal"] = {0, 10, 2};  // ê = north, so n̂ = west
  s["threats"] = nlohmann::json::array();
  const Model m = test::model_of(s);
  EXPECT_DOUBLE_EQ(m.ex, 0);
  EXPECT_DOUBLE_EQ(m.ey, 1);
  EXPECT_DOUBLE_EQ(m.nx, -1);
  EXPECT_DOUBLE_EQ(m.ny, 0);
  double x = 0, y = 0;
  frame_to_world(m, 2, 3, x, y);
  EXPECT_DOUBLE_EQ(x, -3);
  EXPECT_DOUBLE_EQ(y, 2);
}

TEST(Path, FrameOfMap1PointsAtTheGoal) {
  const Model m = test::bundled_model("map1");
  EXPECT_NEAR(m.track_length, std::hypot(72.0, 85.0), 1e-12);
  double x = 0, y = 0;
  frame_to_world(m, m.track_length, 0, x, y);
  EXPECT_NEAR(x, 90, 1e-12);
  EXPECT_NEAR(y, 105, 1e-12);
  EXPECT_NEAR(m.ex * m.ny - m.ey * m.nx, 1, 1e-15);  // right-handed: n̂ is to the left
  double u = 0, v = 0;
  frame_to_world(m, 17, -4, x, y);
  world_to_frame(m, x, y, u, v);
  EXPECT_NEAR(u, 17, 1e-12);
  EXPECT_NEAR(v, -4, 1e-12);
}

TEST(Path, WaypointsAreVisitedInIncreasingUAndTiesKeepIndexOrder) {
  auto s = test::small_scenario();
  s["waypoints"] = 4;
  s["threats"] = nlohmann::json::array();
  const Model m = test::model_of(s);
  // u = (3, 1, 3, 2); v tells the waypoints apart.
  const double x[12] = {3, 1, 3, 2, 0.1, 0.2, 0.3, 0.4, 1, 1, 1, 1};
  Workspace& ws = thread_workspace(m);
  place_vertices(m, x, ws);
  EXPECT_EQ(ws.order[0], 1);
  EXPECT_EQ(ws.order[1], 3);
  EXPECT_EQ(ws.order[2], 0);
  EXPECT_EQ(ws.order[3], 2);
  const double expected_y[6] = {0, 0.2, 0.4, 0.1, 0.3, 0};
  for (int j = 0; j < 6; ++j) EXPECT_DOUBLE_EQ(ws.y[j], expected_y[j]) << j;
}

// Both sorts (counting up to 64 waypoints, insertion beyond) agree with std::stable_sort, ties
// included.
TEST(Path, SortMatchesStableSortAtEverySize) {
  std::mt19937_64 engine(17);
  std::uniform_int_distribution<int> coarse(0, 9);  // many ties
  for (int w : {1, 2, 7, 40, 64, 65, 100}) {
    auto s = test::small_scenario();
    s["waypoints"] = w;
    const Model m = test::model_of(s);
    std::vector<double> x(static_cast<std::size_t>(3 * w), 1.0);
    for (int i = 0; i < w; ++i) x[static_cast<std::size_t>(i)] = coarse(engine);
    std::vector<int> expected(static_cast<std::size_t>(w));
    std::iota(expected.begin(), expected.end(), 0);
    std::stable_sort(expected.begin(), expected.end(), [&x](int a, int b) { return x[a] < x[b]; });
    Workspace& ws = thread_workspace(m);
    place_vertices(m, x.data(), ws);
    EXPECT_TRUE(std::equal(expected.begin(), expected.end(), ws.order.begin())) << "W = " << w;
  }
}

// Inputs that send each sort down a different branch: random (insertion hands over to merging),
// many ties, nearly sorted (insertion finishes alone), reversed.
std::vector<double> along_track_input(int kind, int w, std::mt19937_64& engine) {
  std::vector<double> u(static_cast<std::size_t>(w));
  std::uniform_real_distribution<double> uniform(0, 100);
  std::uniform_int_distribution<int> coarse(0, 9);
  for (int i = 0; i < w; ++i) {
    const auto k = static_cast<std::size_t>(i);
    switch (kind) {
      case 0:
        u[k] = uniform(engine);
        break;
      case 1:
        u[k] = coarse(engine);
        break;
      case 2:
        u[k] = i + 3 * uniform(engine) / 100;
        break;  // each within 3 places of its own
      default:
        u[k] = w - i;
        break;
    }
  }
  return u;
}

// Every method (counting, insertion handing over to merging, merging alone) gives the order of
// std::stable_sort, ties included, on each kind of input and at sizes around every threshold.
TEST(Path, EverySortMethodMatchesStableSort) {
  std::mt19937_64 engine(29);
  for (int w : {1, 2, 15, 16, 17, 33, 64, 65, 100, 1000, 4099}) {
    for (int kind = 0; kind < 4; ++kind) {
      const std::vector<double> u = along_track_input(kind, w, engine);
      std::vector<int> expected(u.size());
      std::iota(expected.begin(), expected.end(), 0);
      std::stable_sort(expected.begin(), expected.end(),
                       [&u](int a, int b) { return u[a] < u[b]; });
      for (SortMethod method : {SortMethod::automatic, SortMethod::counting,
                                SortMethod::insertion_or_merge, SortMethod::merge}) {
        if (method == SortMethod::counting && w > 1000) continue;  // W² comparisons
        std::vector<int> order(u.size(), -1), scratch(u.size(), -1);
        sort_along_track(u.data(), w, order.data(), scratch.data(), method);
        EXPECT_EQ(order, expected)
            << "W = " << w << ", input kind " << kind << ", method " << static_cast<int>(method);
      }
    }
  }
}

// The cost of a random vector (W = 2000: insertion gives up, merging sorts) equals, bit for bit,
// the cost of the same waypoints listed in path order (insertion sort alone, no move) and of a
// vector with a few waypoints out of place (insertion sort alone).
TEST(Path, CostIsTheSameWhicheverSortRuns) {
  const Model m = build_model(parse_scenario(bundled_map("map3"), "map3"), 2000);
  std::mt19937_64 engine(31);
  const Vector random = test::random_point(m, engine);
  const int w = m.waypoints;
  std::vector<int> order(static_cast<std::size_t>(w));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&random](int a, int b) { return random[a] < random[b]; });
  Vector sorted(random.size()), nearly(random.size());
  for (int i = 0; i < w; ++i) {
    for (int c = 0; c < 3; ++c)
      sorted[c * w + i] = random[c * w + order[static_cast<std::size_t>(i)]];
  }
  nearly = sorted;
  for (int i = 0; i + 1 < w; i += 50) {  // swap neighbours: the same path, other indices
    for (int c = 0; c < 3; ++c) std::swap(nearly[c * w + i], nearly[c * w + i + 1]);
  }
  const double reference = cost(m, random.data());
  EXPECT_EQ(cost(m, sorted.data()), reference);
  EXPECT_EQ(cost(m, nearly.data()), reference);
}

TEST(Path, CheckPointsAreVerticesThenFiveSamplesPerSegment) {
  auto s = test::small_scenario();
  s["waypoints"] = 2;
  const Model m = test::model_of(s);
  ASSERT_EQ(m.check_count(), 6 * 2 + 7);
  // Waypoints (4, 1, 3) and (7, -1, 5).
  const double x[6] = {7, 4, -1, 1, 5, 3};
  Workspace& ws = thread_workspace(m);
  forward(m, x, ws, false);
  const double vx[4] = {0, 4, 7, 10}, vy[4] = {0, 1, -1, 0}, vz[4] = {2, 3, 5, 2};
  for (int j = 0; j < 4; ++j) {
    EXPECT_DOUBLE_EQ(ws.x[j], vx[j]);
    EXPECT_DOUBLE_EQ(ws.y[j], vy[j]);
    EXPECT_DOUBLE_EQ(ws.z[j], vz[j]);
  }
  const double fractions[5] = {0.1, 0.3, 0.5, 0.7, 0.9};
  for (int i = 1; i <= 3; ++i) {
    for (int k = 0; k < 5; ++k) {
      const int j = 4 + 5 * (i - 1) + k;
      const double f = fractions[k];
      EXPECT_NEAR(ws.x[j], vx[i - 1] + f * (vx[i] - vx[i - 1]), 1e-14) << j;
      EXPECT_NEAR(ws.y[j], vy[i - 1] + f * (vy[i] - vy[i - 1]), 1e-14) << j;
      EXPECT_NEAR(ws.z[j], vz[i - 1] + f * (vz[i] - vz[i - 1]), 1e-14) << j;
    }
  }
}

}  // namespace
}  // namespace columba::uav
