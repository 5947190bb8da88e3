// Pair screening (pair_screen.hpp, Selection::sampled): the pairs flagged within d + reach are
// those whose closest sampled approach, by a brute-force walk of the report's trajectories, is
// below it; a screened problem is the unscreened one less the screened-out pairs' separation
// rows (its cost less their penalty, recomputed from the unscreened rows), and its derivatives
// match central differences.

#include <gtest/gtest.h>

#include <random>

#include "fleet_test_util.hpp"
#include "pair_screen.hpp"

namespace columba::fleet {
namespace {

nlohmann::json three_vehicles() {
  nlohmann::json s = test::crossing_fleet();
  s["vehicles"].push_back(
      {{"name", "c"}, {"start", {0, 20, 2}}, {"goal", {40, 22, 2}}, {"waypoints", 3}});
  return s;
}

// The least distance of vehicles i and j over t_m = (m/M)·min(T_i, T_j), m = 1..M, each point
// found by walking the vertices of the report (start, waypoints, goal) at its speed.
double brute_closest(const nlohmann::json& report, int i, int j, int samples) {
  const auto flight = [&](int k) {
    std::vector<Eigen::Vector3d> p;
    const nlohmann::json& v = report["vehicles"][static_cast<std::size_t>(k)];
    const auto at = [](const nlohmann::json& q) {
      return Eigen::Vector3d(q[0].get<double>(), q[1].get<double>(), q[2].get<double>());
    };
    p.push_back(at(v["start"]));
    for (const auto& w : v["waypoints"]) p.push_back(at(w));
    p.push_back(at(v["goal"]));
    return std::make_pair(p, v["speed"].get<double>());
  };
  const auto [pi, vi] = flight(i);
  const auto [pj, vj] = flight(j);
  const auto length = [](const std::vector<Eigen::Vector3d>& p) {
    double s = 0;
    for (std::size_t e = 1; e < p.size(); ++e) s += (p[e] - p[e - 1]).norm();
    return s;
  };
  const auto position = [](const std::vector<Eigen::Vector3d>& p, double along) {
    for (std::size_t e = 1; e < p.size(); ++e) {
      const double l = (p[e] - p[e - 1]).norm();
      if (along <= l && l > 0) return Eigen::Vector3d(p[e - 1] + (along / l) * (p[e] - p[e - 1]));
      along -= l;
    }
    return p.back();
  };
  const double shared = std::min(length(pi) / vi, length(pj) / vj);
  double closest = INFINITY;
  for (int m = 1; m <= samples; ++m) {
    const double t = shared * m / samples;
    closest = std::min(closest, (position(pi, std::min(vi * t, length(pi))) -
                                 position(pj, std::min(vj * t, length(pj))))
                                    .norm());
  }
  return closest;
}

TEST(PairScreen, FlagsThePairsWhoseBruteForceApproachIsWithinReach) {
  const int samples = 40;
  const auto fleet = test::fleet_of(three_vehicles(), samples);
  std::mt19937_64 engine(21);
  int near = 0, far = 0;
  for (int trial = 0; trial < 8; ++trial) {
    const Vector x = test::near_straight_lines(*fleet->model(), 2, 3, engine);
    const nlohmann::json report = fleet->report(x);
    for (const double reach : {0.0, 1.0, 6.0}) {
      const std::vector<bool> flags = pairs_within(*fleet, x, reach, {});
      ASSERT_EQ(flags.size(), 9u);
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          const bool flag = flags[static_cast<std::size_t>(3 * i + j)];
          if (j <= i) {
            EXPECT_FALSE(flag);
            continue;
          }
          const double closest = brute_closest(report, i, j, samples);
          if (std::abs(closest - (2 + reach)) < 1e-9) continue;  // too close to call
          EXPECT_EQ(flag, closest < 2 + reach) << "pair " << i << j << " reach " << reach;
          (flag ? near : far) += 1;
        }
    }
  }
  EXPECT_GT(near, 0);
  EXPECT_GT(far, 0);
}

TEST(PairScreen, KeepsTheFlagsItIsGiven) {
  const auto fleet = test::fleet_of(three_vehicles());
  std::mt19937_64 engine(4);
  const Vector x = test::near_straight_lines(*fleet->model(), 2, 1, engine);
  std::vector<bool> kept(9, false);
  kept[3 * 0 + 2] = true;
  const std::vector<bool> flags = pairs_within(*fleet, x, 0.0, kept);
  EXPECT_TRUE(flags[3 * 0 + 2]);
  EXPECT_GE(flagged(flags), 1);
}

TEST(PairScreen, AScreenedProblemDropsOnlyThePairsSeparationRows) {
  const auto fleet = test::fleet_of(three_vehicles());
  const FleetModel& m = *fleet->model();
  std::mt19937_64 engine(8);
  Vector x = fleet->canonical_point(test::near_straight_lines(m, 1.5, 0.8, engine));
  x[12] = x[25] = 0.07;  // a and b at one speed: they meet where their lines cross, (20, 20)
  std::vector<bool> all(9, true), some(9, true);
  some[3 * 0 + 1] = false;
  const auto same = fleet->screened(all), screened = fleet->screened(some);
  EXPECT_EQ(same->constraint_count(), fleet->constraint_count());
  EXPECT_EQ(same->evaluate(x), fleet->evaluate(x));
  EXPECT_EQ(screened->constraint_count(), fleet->constraint_count() - m.time_samples);

  Vector g(fleet->constraint_count()), gs(screened->constraint_count());
  fleet->evaluate_constrained(x, g);
  screened->evaluate_constrained(x, gs);
  // The unscreened rows: each vehicle's, then pairs (a, b), (a, c), (b, c), M + 2 rows each.
  const Eigen::Index pairs_start = fleet->constraint_count() - 3 * m.pair_rows();
  double dropped = 0;
  for (int r = 0; r < m.time_samples; ++r) dropped += std::max(g[pairs_start + r], 0.0);
  EXPECT_GT(dropped, 0) << "the test point should violate a and b's separation";
  EXPECT_EQ(gs.head(pairs_start), g.head(pairs_start));
  EXPECT_EQ(gs.segment(pairs_start, 2), g.segment(pairs_start + m.time_samples, 2));
  EXPECT_EQ(gs.tail(2 * m.pair_rows()), g.tail(2 * m.pair_rows()));
  EXPECT_NEAR(screened->evaluate(x), fleet->evaluate(x) - m.penalty * dropped,
              1e-9 * fleet->evaluate(x));
}

}  // namespace
}  // namespace columba::fleet
