// The random engine: the platform-independent stream of a seed, the ranges of every draw, and
// seed derivation (stable, and sensitive to every label and the index).

#include "columba/random.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <set>
#include <vector>

namespace columba {
namespace {

TEST(Random, IsTheStandardMersenneTwister64) {
  // The C++ standard's check value: the 10000th output of mt19937_64 seeded with 5489.
  Random random(5489);
  std::uint64_t value = 0;
  for (int i = 0; i < 10000; ++i) value = random.bits();
  EXPECT_EQ(value, 9981545732273789042ULL);
  EXPECT_EQ(random.seed(), 5489u);
}

TEST(Random, UniformIsTheTop53BitsOfTheEngine) {
  Random a(42), b(42);
  for (int i = 0; i < 100; ++i)
    EXPECT_EQ(a.uniform(), static_cast<double>(b.bits() >> 11) * 0x1.0p-53);
}

TEST(Random, SameSeedSameStreamOtherSeedOtherStream) {
  Random a(7), b(7), c(8);
  int differences = 0;
  for (int i = 0; i < 1000; ++i) {
    const double x = a.uniform();
    EXPECT_EQ(x, b.uniform());
    differences += x != c.uniform();
  }
  EXPECT_EQ(differences, 1000);
}

TEST(Random, UniformStaysInTheHalfOpenUnitInterval) {
  Random random(1);
  double sum = 0.0;
  const int n = 1000000;
  for (int i = 0; i < n; ++i) {
    const double u = random.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
  }
  EXPECT_NEAR(sum / n, 0.5, 0.002);
}

TEST(Random, UniformPositiveIsNeverZeroAndAtMostOne) {
  Random random(2);
  for (int i = 0; i < 1000000; ++i) {
    const double m = random.uniform_positive();
    ASSERT_GT(m, 0.0);
    ASSERT_LE(m, 1.0);
    ASSERT_TRUE(std::isfinite(std::log(1.0 / m)));
  }
}

TEST(Random, UniformOnAnIntervalStaysInside) {
  Random random(3);
  for (int i = 0; i < 100000; ++i) {
    const double x = random.uniform(-5.12, 5.12);
    ASSERT_GE(x, -5.12);
    ASSERT_LT(x, 5.12);
  }
}

TEST(Random, SignIsPlusOrMinusOneWithEqualOdds) {
  Random random(4);
  int plus = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const int s = random.sign();
    ASSERT_TRUE(s == 1 || s == -1);
    plus += s == 1;
  }
  EXPECT_NEAR(static_cast<double>(plus) / n, 0.5, 0.01);
}

TEST(Random, IndexIsUniformOverItsRange) {
  Random random(5);
  std::vector<int> counts(7, 0);
  const int n = 70000;
  for (int i = 0; i < n; ++i) {
    const std::uint64_t k = random.index(7);
    ASSERT_LT(k, 7u);
    ++counts[k];
  }
  for (const int c : counts) EXPECT_NEAR(c, n / 7, 500);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(random.index(1), 0u);
  const std::uint64_t big = (1ULL << 63) + 1;  // rejection matters most here
  for (int i = 0; i < 100; ++i) EXPECT_LT(random.index(big), big);
}

TEST(Random, NormalHasZeroMeanAndUnitVariance) {
  Random random(6);
  const int n = 200000;
  double sum = 0.0, squares = 0.0;
  for (int i = 0; i < n; ++i) {
    const double z = random.normal();
    ASSERT_TRUE(std::isfinite(z));
    sum += z;
    squares += z * z;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(squares / n, 1.0, 0.02);
}

TEST(Mix64, IsSplitmix64) {
  // splitmix64's first two outputs from state 0 (the reference implementation's values).
  EXPECT_EQ(mix64(0), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(mix64(0x9e3779b97f4a7c15ULL), 0x6e789e6aa1b965f4ULL);
}

TEST(DeriveSeed, IsStable) {
  EXPECT_EQ(derive_seed(1, {"sphere", "pso"}, 3), derive_seed(1, {"sphere", "pso"}, 3));
  EXPECT_EQ(derive_seed(1, {}, 0), derive_seed(1, {}, 0));
}

TEST(DeriveSeed, DependsOnTheMasterEveryLabelTheirOrderAndTheIndex) {
  const std::uint64_t base = derive_seed(1, {"sphere", "pso"}, 0);
  EXPECT_NE(base, derive_seed(2, {"sphere", "pso"}, 0));
  EXPECT_NE(base, derive_seed(1, {"sphere", "pio"}, 0));
  EXPECT_NE(base, derive_seed(1, {"rastrigin", "pso"}, 0));
  EXPECT_NE(base, derive_seed(1, {"pso", "sphere"}, 0));
  EXPECT_NE(base, derive_seed(1, {"spherepso"}, 0));
  EXPECT_NE(base, derive_seed(1, {"sphere"}, 0));
  EXPECT_NE(base, derive_seed(1, {"sphere", "pso"}, 1));
  EXPECT_NE(base, std::uint64_t{1});
}

TEST(DeriveSeed, RunIndicesGiveDistinctSeeds) {
  std::set<std::uint64_t> seeds;
  for (std::uint64_t run = 0; run < 10000; ++run)
    seeds.insert(derive_seed(42, {"uav", "aoqpio"}, run));
  EXPECT_EQ(seeds.size(), 10000u);
}

}  // namespace
}  // namespace columba
