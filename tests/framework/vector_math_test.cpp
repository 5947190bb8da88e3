// columba/vector_math.hpp against libm and long double: log within 1 ulp over the whole normal
// range and at the reduction's edges, sin and cos of a turn fraction within 2.5e-16 absolute,
// with the identities that pin the octant logic (exact values at the octant boundaries), and
// sin and cos of a real within 2 ulp of glibc, the one-polynomial forms equal to the pair.

#include "columba/vector_math.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <vector>

#include "columba/random.hpp"

namespace columba::math {
namespace {

// Distance in units in the last place between two finite doubles of the same sign.
std::int64_t ulps(double a, double b) {
  const auto ia = std::bit_cast<std::int64_t>(a), ib = std::bit_cast<std::int64_t>(b);
  return ia > ib ? ia - ib : ib - ia;
}

TEST(LogPositive, IsWithinOneUlpOfLibmOverTheNormalRange) {
  Random random(1);
  std::int64_t worst = 0;
  for (int i = 0; i < 1000000; ++i) {
    // Random bit patterns of positive normal numbers: every exponent alike.
    const std::uint64_t exponent = 1 + random.index(2046);
    const double x = std::bit_cast<double>((exponent << 52) | (random.bits() >> 12));
    const double expected = std::log(x);
    if (expected == 0.0) continue;
    worst = std::max(worst, ulps(log_positive(x), expected));
  }
  EXPECT_LE(worst, 1);
}

TEST(LogPositive, IsWithinOneUlpOnTheUnitIntervalTheSwarmsDrawFrom) {
  Random random(2);
  for (int i = 0; i < 1000000; ++i) {
    const double m = random.uniform_positive();
    if (m == 1.0) continue;
    ASSERT_LE(ulps(log_positive(m), std::log(m)), 1) << m;
  }
}

TEST(LogPositive, EdgesOfTheReduction) {
  EXPECT_EQ(log_positive(1.0), 0.0);
  EXPECT_EQ(log_positive(2.0), std::numbers::ln2);
  EXPECT_EQ(log_positive(0.5), -std::numbers::ln2);
  for (const double x :
       {std::numbers::sqrt2, std::nextafter(std::numbers::sqrt2, 0.0),
        std::nextafter(std::numbers::sqrt2, 2.0), std::nextafter(1.0, 0.0),
        std::nextafter(1.0, 2.0), DBL_MIN, DBL_MAX, 0x1.0p-52, 1e-300, 1e300, std::numbers::e})
    EXPECT_LE(ulps(log_positive(x), std::log(x)), 1) << x;
}

TEST(SinCosTurn, MatchesLongDoubleWithin2Point5eMinus16) {
  Random random(3);
  const long double two_pi = 6.283185307179586476925286766559L;
  double worst = 0.0;
  auto check = [&](double u) {
    double s = 0, c = 0;
    sin_cos_turn(u, s, c);
    const long double angle = two_pi * static_cast<long double>(u);
    worst = std::max(worst, static_cast<double>(std::abs(s - std::sin(angle))));
    worst = std::max(worst, static_cast<double>(std::abs(c - std::cos(angle))));
  };
  for (int i = 0; i < 1000000; ++i) check(random.uniform());
  for (int k = 0; k < 8; ++k) {  // either side of every octant boundary
    const double edge = k / 8.0;
    check(edge);
    if (k > 0) check(std::nextafter(edge, 0.0));
    check(std::nextafter(edge, 1.0));
  }
  check(std::nextafter(1.0, 0.0));
  EXPECT_LE(worst, 2.5e-16);
}

TEST(SinCosTurn, IsExactAtTheQuarterTurns) {
  const double expected[4][2] = {{0, 1}, {1, 0}, {0, -1}, {-1, 0}};
  for (int q = 0; q < 4; ++q) {
    double s = 0, c = 0;
    sin_cos_turn(q / 4.0, s, c);
    EXPECT_EQ(s, expected[q][0]) << q;
    EXPECT_EQ(c, expected[q][1]) << q;
  }
}

TEST(FloorSmall, IsFloorAtAndAroundIntegers) {
  for (double x = 0.0; x < 9.0; x += 0.25) EXPECT_EQ(floor_small(x), std::floor(x)) << x;
  for (double x : {0.5, 1.5, 2.5, 3.5, 4.4999999999999991, std::nextafter(8.0, 0.0)})
    EXPECT_EQ(floor_small(x), std::floor(x)) << x;
}

TEST(SinCos, IsWithinTwoUlpOfGlibcUpTo1000) {
  std::mt19937_64 engine(3);
  std::uniform_real_distribution<double> draw(-1000, 1000);
  for (int i = 0; i < 200000; ++i) {
    const double x = draw(engine);
    const SinCos sc = sin_cos(x);
    const double s = std::sin(x), c = std::cos(x);
    EXPECT_LE(std::abs(sc.sin - s), 2 * (std::nextafter(std::abs(s), 2.0) - std::abs(s))) << x;
    EXPECT_LE(std::abs(sc.cos - c), 2 * (std::nextafter(std::abs(c), 2.0) - std::abs(c))) << x;
  }
  EXPECT_EQ(sin_cos(0.0).sin, 0.0);
  EXPECT_EQ(sin_cos(0.0).cos, 1.0);
}

TEST(SinCos, IsWithin2Point3eMinus16OfGlibcUpTo1e6) {
  std::mt19937_64 engine(5);
  std::uniform_real_distribution<double> draw(-1e6, 1e6);
  double worst = 0.0;
  for (int i = 0; i < 200000; ++i) {
    const double x = draw(engine);
    const SinCos sc = sin_cos(x);
    worst = std::max({worst, std::abs(sc.sin - std::sin(x)), std::abs(sc.cos - std::cos(x))});
  }
  EXPECT_LE(worst, 2.3e-16);
}

// The one-polynomial forms give sin_cos's values bit for bit, in every quadrant and at the
// quadrant boundaries.
TEST(SinCos, SinAndCosAloneEqualSinCos) {
  std::mt19937_64 engine(4);
  std::uniform_real_distribution<double> draw(-1000, 1000);
  std::vector<double> xs{0.0,
                         -0.0,
                         1e-300,
                         0.7853981633974483,
                         1.5707963267948966,
                         3.141592653589793,
                         -4.71238898038469,
                         1e6};
  for (int i = 0; i < 200000; ++i) xs.push_back(draw(engine));
  for (const double x : xs) {
    EXPECT_EQ(fast_sin(x), sin_cos(x).sin) << x;
    EXPECT_EQ(fast_cos(x), sin_cos(x).cos) << x;
  }
}

}  // namespace
}  // namespace columba::math
