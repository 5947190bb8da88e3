// Costs computed by hand on terrains written by the test, one quirk of MyCost.m at a time.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "spso_test_terrain.hpp"
#include "test_support.hpp"

namespace columba::spso::test {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double degrees(double y, double x) { return std::atan2(y, x) * 180.0 / std::numbers::pi; }

class SpsoCost : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new columba::test::TempDir("spso_cost");
    // The benchmark's grid size, so its start, goal and bounds fit.
    write_terrain(flat(), 879, 1045, [](int, int) { return 10.0F; });
    // H(row, column) = 1000·row + column − 50000: each cell tells where it was read, and the
    // rows below 50 are negative, so the benchmark sets them to 0.
    write_terrain(indexed(), 879, 1045,
                  [](int r, int c) { return static_cast<float>(1000 * r + c - 50000); });
  }
  static void TearDownTestSuite() { delete dir_; }
  static std::filesystem::path flat() { return *dir_ / "flat.tif"; }
  static std::filesystem::path indexed() { return *dir_ / "indexed.tif"; }

  static nlohmann::json report(const std::filesystem::path& terrain, int n, const Vector& x,
                               const std::string& heights = "single") {
    const auto problem =
        make_spso({{"terrain", terrain.string()}, {"nodes", n}, {"heights", heights}});
    const nlohmann::json r = problem->report(x);
    const double cost = problem->evaluate(x);
    if (std::isfinite(cost)) {
      EXPECT_EQ(r.at("cost").get<double>(), cost);
    }
    return r;
  }

 private:
  static columba::test::TempDir* dir_;
};

columba::test::TempDir* SpsoCost::dir_ = nullptr;

TEST_F(SpsoCost, TheStraightPathCrossesThreatsAndCostsInfinity) {
  const auto problem = make_spso(nullptr);
  Vector x(30);
  for (int i = 0; i < 10; ++i) {
    const double t = (i + 1) / 11.0;
    x[i] = 200.0 + 600.0 * t;
    x[10 + i] = 100.0 + 700.0 * t;
    x[20 + i] = 150.0;
  }
  EXPECT_EQ(problem->evaluate(x), kInf);
  const nlohmann::json r = problem->report(x);
  EXPECT_FALSE(r.at("feasible").get<bool>());
  EXPECT_TRUE(r.at("threat_cost").is_null());  // +inf
  EXPECT_TRUE(r.at("cost").is_null());
  EXPECT_EQ(r.at("altitude_cost").get<double>(), 0.0);
}

// Up x = 200 to y = 870, east to x = 800, down to the goal: clear of every danger zone, two
// right-angle turns, level over flat ground.
TEST_F(SpsoCost, ADetourOverFlatGround) {
  const nlohmann::json r =
      report(flat(), 3, nodes({200, 200, 800}, {485, 870, 870}, {150, 150, 150}));
  EXPECT_EQ(r.at("length_cost").get<double>(), 385.0 + 385.0 + 600.0 + 70.0);
  EXPECT_EQ(r.at("threat_cost").get<double>(), 0.0);
  EXPECT_EQ(r.at("altitude_cost").get<double>(), 0.0);
  // atan2d(y, 0) is 90 only to the last bit: (180 / pi) · (pi / 2) in doubles.
  EXPECT_DOUBLE_EQ(r.at("smoothness_cost").get<double>(), 90.0 + 90.0);
  EXPECT_DOUBLE_EQ(r.at("cost").get<double>(), 5.0 * 1440.0 + 180.0);
  EXPECT_TRUE(r.at("feasible").get<bool>());
  EXPECT_EQ(r.at("path").size(), 5u);
  EXPECT_EQ(r.at("path")[0], nlohmann::json::array({200.0, 100.0, 160.0}));
  EXPECT_EQ(r.at("path")[4], nlohmann::json::array({800.0, 800.0, 160.0}));
}

// The top leg at y = 835 passes 85 from threat (650, 750, R = 80): inside R + 11, outside R + 1.
TEST_F(SpsoCost, TheDangerZoneCostsItsDepth) {
  const nlohmann::json danger =
      report(flat(), 3, nodes({200, 200, 800}, {485, 835, 835}, {150, 150, 150}));
  EXPECT_EQ(danger.at("threat_cost").get<double>(), 91.0 - 85.0);
  EXPECT_DOUBLE_EQ(danger.at("cost").get<double>(), 5.0 * (385 + 350 + 600 + 35) + 6.0 + 180.0);
  const nlohmann::json collision =
      report(flat(), 3, nodes({200, 200, 800}, {485, 830.5, 830.5}, {150, 150, 150}));
  EXPECT_TRUE(collision.at("threat_cost").is_null());
  EXPECT_FALSE(collision.at("feasible").get<bool>());
}

// Node 2 climbs 40 straight up from node 1. Its climb angle is paired with the run of the nearest
// segment with a horizontal extent (385), so neither neighbour sees a 90-degree climb.
TEST_F(SpsoCost, AVerticalSegmentBorrowsItsNeighboursRun) {
  const nlohmann::json r =
      report(flat(), 4, nodes({200, 200, 200, 800}, {485, 485, 870, 870}, {150, 190, 150, 150}));
  EXPECT_DOUBLE_EQ(r.at("length_cost").get<double>(),
                   385.0 + 40.0 + std::sqrt(385.0 * 385.0 + 40.0 * 40.0) + 600.0 + 70.0);
  EXPECT_EQ(r.at("altitude_cost").get<double>(), 40.0);
  EXPECT_DOUBLE_EQ(r.at("smoothness_cost").get<double>(), 180.0);
}

// Node 1 rises 40 above the start without moving: no earlier segment has a horizontal run, so
// the zero one stays and its climb angle is 90 degrees against the next segment's -2.97.
TEST_F(SpsoCost, AVerticalFirstSegmentClimbsAtNinetyDegrees) {
  const nlohmann::json r =
      report(flat(), 3, nodes({200, 200, 800}, {100, 870, 870}, {190, 150, 150}));
  EXPECT_NEAR(r.at("smoothness_cost").get<double>(), 90.0 + 90.0 + 90.0 + degrees(40.0, 770.0),
              1e-12);
  EXPECT_DOUBLE_EQ(r.at("length_cost").get<double>(),
                   40.0 + std::sqrt(770.0 * 770.0 + 40.0 * 40.0) + 600.0 + 70.0);
}

TEST_F(SpsoCost, CellsAreFoundByRoundingHalfAwayFromZero) {
  const nlohmann::json r =
      report(indexed(), 3, nodes({200.5, 200.49, 10.0}, {100.5, 100.49, 10.0}, {150, 150, 150}));
  const nlohmann::json& path = r.at("path");
  EXPECT_EQ(path[0][2].get<double>(), 150.0 + 100000 + 200 - 50000);  // start: H(100, 200)
  EXPECT_EQ(path[1][2].get<double>(), 150.0 + 101000 + 201 - 50000);  // H(101, 201)
  EXPECT_EQ(path[2][2].get<double>(), 150.0 + 100000 + 200 - 50000);  // H(100, 200)
  EXPECT_EQ(path[3][2].get<double>(), 150.0);                         // H(10, 10) < 0 is set to 0
}

// H is single precision, so MATLAB adds z + H in single: 150.3 + 51201 is not 51351.3.
TEST_F(SpsoCost, HeightsAreAddedInSinglePrecision) {
  const Vector x = nodes({201}, {101}, {150.3});
  const double single = report(indexed(), 1, x).at("path")[1][2].get<double>();
  EXPECT_EQ(single, static_cast<double>(150.3F + 51201.0F));
  EXPECT_NE(single, 150.3 + 51201.0);
  EXPECT_EQ(report(indexed(), 1, x, "double").at("path")[1][2].get<double>(), 150.3 + 51201.0);
}

// Unmodified Octave reads the float TIFF as uint16 65535 everywhere: every altitude saturates,
// so the path is flat and J1 is the horizontal length.
TEST_F(SpsoCost, OctaveImreadFlattensEveryAltitude) {
  const nlohmann::json r = report(
      indexed(), 3, nodes({200, 200, 800}, {485, 870, 870}, {120, 150, 200}), "octave_imread");
  for (const auto& vertex : r.at("path")) EXPECT_EQ(vertex[2].get<double>(), 65535.0);
  EXPECT_EQ(r.at("length_cost").get<double>(), 1440.0);
}

// Start -> (800, 100) -> goal keeps clear of every threat, so only the node decides.
TEST_F(SpsoCost, NodesBelowGroundOrOffTheGridCostInfinity) {
  const auto problem = make_spso({{"terrain", flat().string()}, {"nodes", 1}});
  EXPECT_DOUBLE_EQ(problem->evaluate(nodes({800}, {100}, {150})), 5.0 * (600.0 + 700.0) + 90.0);
  EXPECT_EQ(problem->evaluate(nodes({800}, {100}, {-1})), kInf);
  EXPECT_EQ(problem->evaluate(nodes({0.4}, {100}, {150})), kInf);
  EXPECT_EQ(problem->evaluate(nodes({1045.5}, {100}, {150})), kInf);
  EXPECT_TRUE(std::isfinite(problem->evaluate(nodes({1045.49}, {100}, {150}))));
  const nlohmann::json r = problem->report(nodes({800}, {879.5}, {150}));
  EXPECT_FALSE(r.at("feasible").get<bool>());
  EXPECT_NE(r.at("outside_terrain").get<std::string>().find("node 1"), std::string::npos);
}

}  // namespace
}  // namespace columba::spso::test
