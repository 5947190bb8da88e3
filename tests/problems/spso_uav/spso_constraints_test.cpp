// The constrained form of spso_uav: g <= 0 exactly where the benchmark's cost is finite, in both
// encodings and every height arithmetic; the cost it returns is evaluate()'s, bit for bit; f is
// the cost wherever that is finite and its finite continuation elsewhere; g measures the depth
// into a threat, below ground and off the grid.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "columba/evaluator.hpp"
#include "columba/random.hpp"
#include "spso_test_terrain.hpp"
#include "test_support.hpp"

namespace columba::spso::test {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The first 30 numbers of every line of an Octave reference file (the decision vector).
std::vector<Vector> reference_points(const char* file) {
  std::ifstream in(file);
  EXPECT_TRUE(in.good()) << file;
  std::vector<Vector> points;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    Vector x(30);
    std::string token;
    for (Eigen::Index i = 0; i < 30 && fields >> token; ++i) {
      x(i) = std::strtod(token.c_str(), nullptr);
    }
    points.push_back(x);
  }
  return points;
}

// Uniform over the box widened by 5 % on each side, so that some nodes fall off the grid or
// below ground.
std::vector<Vector> around_the_box(const Problem& problem, int count) {
  Random random(19);
  std::vector<Vector> points;
  for (int k = 0; k < count; ++k) {
    Vector x(problem.dimension());
    for (Eigen::Index i = 0; i < x.size(); ++i) {
      const double lower = problem.bounds().lower(i), upper = problem.bounds().upper(i);
      const double margin = 0.05 * (upper - lower);
      x(i) = random.uniform(lower - margin, upper + margin);
    }
    points.push_back(x);
  }
  return points;
}

// Ten nodes along the detour start → (200, 870) → (800, 870) → goal, which clears every threat,
// each moved by up to 30 in x and y, z in [90, 210]: both sides of the threats' and the grid's
// edges, and a few nodes below z = 100.
std::vector<Vector> near_a_detour(int count) {
  Random random(23);
  std::vector<Vector> points;
  for (int k = 0; k < count; ++k) {
    Vector x(30);
    for (int i = 0; i < 10; ++i) {
      const double s = (i + 1) / 11.0 * 1440.0;
      const double px = s < 770 ? 200.0 : s < 1370 ? 200.0 + (s - 770) : 800.0;
      const double py = s < 770 ? 100.0 + s : s < 1370 ? 870.0 : 870.0 - (s - 1370);
      x[i] = px + random.uniform(-30.0, 30.0);
      x[10 + i] = py + random.uniform(-30.0, 30.0);
      x[20 + i] = random.uniform(90.0, 210.0);
    }
    points.push_back(x);
  }
  return points;
}

TEST(SpsoConstraints, DeclaresItsConstrainedForm) {
  const auto problem = make_spso(nullptr);
  EXPECT_TRUE(problem->has_constraints());
  // 6 threats x 11 segments + 10 altitudes + 4 x 10 grid edges.
  EXPECT_EQ(problem->constraint_count(), 116);
  EXPECT_EQ(problem->constraint_tolerance(), 0.0);
  EXPECT_FALSE(problem->has_constraint_derivatives());
  EXPECT_EQ(make_spso({{"nodes", 4}})->constraint_count(), 6 * 5 + 5 * 4);
  EXPECT_EQ(make_spso({{"encoding", "spherical"}})->constraint_count(), 116);
}

struct Counts {
  int finite = 0;
  int infinite = 0;
};

// The one rule: g <= 0 ⇔ evaluate() finite ⇔ the evaluator's violation is 0; the cost returned
// is evaluate()'s bit for bit, and f equals it wherever it is finite.
void check_rule(const Problem& problem, const std::vector<Vector>& points, Counts& counts,
                const std::string& where) {
  Evaluator evaluator(problem, Budget{}, nullptr);
  for (std::size_t k = 0; k < points.size(); ++k) {
    const Vector& x = points[k];
    Vector g(problem.constraint_count());
    const ConstrainedValue value = problem.evaluate_constrained(x, g);
    const double cost = problem.evaluate(x);
    const bool within = (g.array() <= 0.0).all();
    ASSERT_EQ(within, std::isfinite(cost)) << where << " point " << k << ", max g " << g.maxCoeff();
    EXPECT_EQ(evaluator.violation(g) == 0.0, within) << where << " point " << k;
    EXPECT_EQ(value.cost, cost) << where << " point " << k;
    EXPECT_TRUE(std::isfinite(value.objective)) << where << " point " << k;
    if (within) {
      EXPECT_EQ(value.objective, cost) << where << " point " << k;
    }
    ++(within ? counts.finite : counts.infinite);
  }
}

TEST(SpsoConstraints, HoldExactlyWhereTheCostIsFinite) {
  for (const char* heights : {"single", "double", "octave_imread"}) {
    Counts counts;
    const auto cartesian = make_spso({{"heights", heights}});
    check_rule(*cartesian, around_the_box(*cartesian, 3000), counts, heights);
    check_rule(*cartesian, near_a_detour(3000), counts, heights);
    check_rule(*cartesian, reference_points(SPSO_OCTAVE_REFERENCE), counts, heights);
    const auto spherical = make_spso({{"heights", heights}, {"encoding", "spherical"}});
    check_rule(*spherical, around_the_box(*spherical, 3000), counts,
               std::string(heights) + " spherical");
    check_rule(*spherical, reference_points(SPSO_OCTAVE_SPHERICAL_REFERENCE), counts,
               std::string(heights) + " spherical");
    EXPECT_GT(counts.finite, 300) << heights;
    EXPECT_GT(counts.infinite, 300) << heights;
  }
}

// The grid's edges are where MATLAB's round() stops indexing it: x = 0.5 reads column 1, the
// double below 1045.5 column 1045, and 1045.5 itself column 1046, which does not exist.
TEST(SpsoConstraints, TheGridEdgesAreTheRoundingsEdges) {
  const auto problem = make_spso({{"nodes", 1}});
  const double last = std::nextafter(1045.5, 0.0);
  for (const double x : {0.5, std::nextafter(0.5, 0.0), last, 1045.5}) {
    const Vector point = nodes({x}, {450.0}, {150.0});
    Vector g(problem->constraint_count());
    problem->evaluate_constrained(point, g);
    EXPECT_EQ(std::isfinite(problem->evaluate(point)), (g.array() <= 0.0).all()) << x;
    EXPECT_EQ(g(13) <= 0.0, x >= 0.5) << x;
    EXPECT_EQ(g(14) <= 0.0, x <= last) << x;
  }
}

// One node at the centre of threat 1, (400, 500, R = 80): both segments pass through it.
TEST(SpsoConstraints, MeasureTheDepthIntoAThreatBelowGroundAndOffTheGrid) {
  const auto problem = make_spso({{"nodes", 1}});
  ASSERT_EQ(problem->constraint_count(), 6 * 2 + 5);
  Vector g(problem->constraint_count());
  problem->evaluate_constrained(nodes({400.0}, {500.0}, {150.0}), g);
  EXPECT_EQ(g(0), 81.0);  // threat 1, segment start → node
  EXPECT_EQ(g(1), 81.0);  // threat 1, segment node → goal
  EXPECT_EQ(g(12), -150.0);
  EXPECT_EQ(g(13), 0.5 - 400.0);
  EXPECT_EQ(g(14), 400.0 - std::nextafter(1045.5, 0.0));
  EXPECT_EQ(g(15), 0.5 - 500.0);
  EXPECT_EQ(g(16), 500.0 - std::nextafter(879.5, 0.0));

  const ConstrainedValue below = problem->evaluate_constrained(nodes({400.0}, {500.0}, {-5.0}), g);
  EXPECT_EQ(g(12), 5.0);
  EXPECT_TRUE(std::isfinite(below.objective));
  EXPECT_EQ(below.cost, kInf);

  const ConstrainedValue off = problem->evaluate_constrained(nodes({-10.0}, {500.0}, {150.0}), g);
  EXPECT_EQ(g(13), 10.5);
  EXPECT_TRUE(std::isfinite(off.objective));
  EXPECT_EQ(off.cost, kInf);
  // Off the grid, f is that of the node moved onto the grid's edge.
  Vector edge(problem->constraint_count());
  EXPECT_EQ(off.objective,
            problem->evaluate_constrained(nodes({0.5}, {500.0}, {150.0}), edge).objective);
}

// On flat ground (H = 10), the detour's top leg at y = 830.5 passes 80.5 from threat 6
// (650, 750, R = 80), inside R + 1: the benchmark's cost is +inf, f charges the danger zone's
// (R + 11) − d = 10.5 as it would at 81 or beyond, and g says the leg is 0.5 too close.
TEST(SpsoConstraints, TheObjectiveContinuesTheCostIntoAThreat) {
  const columba::test::TempDir dir("spso_constraints");
  write_terrain(dir / "flat.tif", 879, 1045, [](int, int) { return 10.0F; });
  const auto problem = make_spso({{"terrain", (dir / "flat.tif").string()}, {"nodes", 3}});
  const Vector x = nodes({200, 200, 800}, {485, 830.5, 830.5}, {150, 150, 150});
  Vector g(problem->constraint_count());
  const ConstrainedValue value = problem->evaluate_constrained(x, g);
  EXPECT_EQ(value.cost, kInf);
  EXPECT_EQ(problem->evaluate(x), kInf);
  // J1 = 385 + 345.5 + 600 + 30.5, J2 = 10.5, J3 = 0, J4 = two right angles.
  EXPECT_DOUBLE_EQ(value.objective, 5.0 * 1361.0 + 10.5 + 180.0);
  EXPECT_EQ(g.maxCoeff(), 0.5);
  EXPECT_EQ(g(5 * 4 + 2), 0.5);  // threat 6, segment 2 (the top leg)
  const nlohmann::json report = problem->report(x);
  EXPECT_EQ(report.at("objective").get<double>(), value.objective);
  EXPECT_EQ(report.at("violation").get<double>(), 0.5);
  EXPECT_FALSE(report.at("feasible").get<bool>());
}

}  // namespace
}  // namespace columba::spso::test
