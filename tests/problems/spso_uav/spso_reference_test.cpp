// The bundled benchmark against the benchmark's own code: MyCost.m run by GNU Octave on points
// chosen to exercise every branch (octave_reference.txt says how).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "spso_test_terrain.hpp"

namespace columba::spso::test {
namespace {

struct ReferencePoint {
  Vector x;
  std::vector<double> single;         // cost, J1..J4 with the float32 grid
  std::vector<double> octave_imread;  // cost, J1..J4 with Octave's imread grid
};

// The numbers of every line of a reference file, comments skipped.
std::vector<std::vector<double>> load_lines(const char* file) {
  std::ifstream in(file);
  EXPECT_TRUE(in.good()) << file;
  std::vector<std::vector<double>> lines;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::vector<double> v;
    std::string token;
    // strtod, unlike operator>>, reads Octave's "Inf".
    while (fields >> token) v.push_back(std::strtod(token.c_str(), nullptr));
    lines.push_back(std::move(v));
  }
  return lines;
}

std::vector<ReferencePoint> load_reference() {
  std::vector<ReferencePoint> points;
  for (const auto& v : load_lines(SPSO_OCTAVE_REFERENCE)) {
    EXPECT_EQ(v.size(), 40u);
    if (v.size() != 40u) continue;
    points.push_back({Eigen::Map<const Vector>(v.data(), 30),
                      {v.begin() + 30, v.begin() + 35},
                      {v.begin() + 35, v.end()}});
  }
  return points;
}

// Within 1e-12 relative, or both infinite.
void expect_same(double ours, double octave, const std::string& what) {
  if (std::isinf(octave)) {
    EXPECT_EQ(ours, octave) << what;
  } else {
    EXPECT_NEAR(ours, octave, 1e-12 * std::abs(octave)) << what;
  }
}

double term(const nlohmann::json& report, const char* key) {
  const auto& v = report.at(key);
  return v.is_null() ? std::numeric_limits<double>::infinity() : v.get<double>();
}

void check(const std::string& heights, std::vector<double> ReferencePoint::*expected) {
  const auto points = load_reference();
  ASSERT_GE(points.size(), 15u);
  const auto problem = make_spso({{"heights", heights}});
  int finite = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto& p = points[i];
    const auto& e = p.*expected;
    const std::string where = heights + " point " + std::to_string(i);
    expect_same(problem->evaluate(p.x), e[0], where + " cost");
    const nlohmann::json r = problem->report(p.x);
    expect_same(term(r, "length_cost"), e[1], where + " J1");
    expect_same(term(r, "threat_cost"), e[2], where + " J2");
    expect_same(term(r, "altitude_cost"), e[3], where + " J3");
    expect_same(term(r, "smoothness_cost"), e[4], where + " J4");
    finite += std::isfinite(e[0]) ? 1 : 0;
  }
  EXPECT_GE(finite, 10);
}

TEST(SpsoReference, MatchesOctaveOnTheFloatGrid) { check("single", &ReferencePoint::single); }

TEST(SpsoReference, MatchesUnmodifiedOctave) {
  check("octave_imread", &ReferencePoint::octave_imread);
}

// The benchmark's own search space: SphericalToCart.m, then MyCost.m.
TEST(SpsoReference, MatchesOctaveInTheSphericalEncoding) {
  const auto lines = load_lines(SPSO_OCTAVE_SPHERICAL_REFERENCE);
  ASSERT_GE(lines.size(), 15u);
  const auto problem = make_spso({{"encoding", "spherical"}});
  int finite = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    ASSERT_EQ(lines[i].size(), 31u);
    const Vector x = Eigen::Map<const Vector>(lines[i].data(), 30);
    expect_same(problem->evaluate(x), lines[i][30], "spherical point " + std::to_string(i));
    finite += std::isfinite(lines[i][30]) ? 1 : 0;
  }
  EXPECT_GE(finite, 10);
}

}  // namespace
}  // namespace columba::spso::test
