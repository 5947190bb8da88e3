// The random engine: its stream checked against an independent xoshiro256++ and an independent
// jump, block draws against scalar ones, the ranges and moments of every draw, substreams, and
// seed derivation (stable, and sensitive to every label and the index).

#include "columba/random.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <set>
#include <vector>

namespace columba {
namespace {

// --- An independent xoshiro256++: the reference C code of Blackman & Vigna, transcribed. ---

struct Xoshiro {
  std::array<std::uint64_t, 4> s;

  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t next() {
    const std::uint64_t result = rotl(s[0] + s[3], 23) + s[0];
    const std::uint64_t t = s[1] << 17;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = rotl(s[3], 45);
    return result;
  }
};

// The state splitmix64 expands a seed into (its reference generator, not columba's).
Xoshiro seeded(std::uint64_t seed) {
  Xoshiro x{};
  for (auto& word : x.s) {
    std::uint64_t z = (seed += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    word = z ^ (z >> 31);
  }
  return x;
}

// --- 2^128 steps of the generator's linear engine, by squaring its matrix over GF(2): a route to
// the jump that shares nothing with the published jump polynomial Random uses. ---

using Bits256 = std::array<std::uint64_t, 4>;
using Matrix256 = std::array<Bits256, 256>;  // column j: the image of basis state e_j

Bits256 product(const Matrix256& m, const Bits256& v) {
  Bits256 out{};
  for (int j = 0; j < 256; ++j)
    if ((v[j / 64] >> (j % 64)) & 1U)
      for (int w = 0; w < 4; ++w) out[w] ^= m[j][w];
  return out;
}

Matrix256 engine_matrix() {
  Matrix256 m{};
  for (int j = 0; j < 256; ++j) {
    Xoshiro x{};
    x.s[j / 64] = 1ULL << (j % 64);
    x.next();  // the output is not part of the state update
    m[j] = x.s;
  }
  return m;
}

Matrix256 square(const Matrix256& m) {
  Matrix256 out{};
  for (int j = 0; j < 256; ++j) out[j] = product(m, m[j]);
  return out;
}

TEST(Random, LaneZeroIsXoshiro256PlusPlusSeededBySplitmix64) {
  for (const std::uint64_t seed : {0ULL, 1ULL, 5489ULL, 0xdeadbeefcafef00dULL}) {
    Random random(seed);
    Xoshiro reference = seeded(seed);
    for (int step = 0; step < 1000; ++step) {
      const std::uint64_t lane0 = random.bits();
      for (int k = 1; k < Random::kLanes; ++k) random.bits();
      ASSERT_EQ(lane0, reference.next()) << "seed " << seed << ", step " << step;
    }
    EXPECT_EQ(random.seed(), seed);
  }
}

TEST(Random, EachLaneIsThePreviousOneJumpedBy2To128Steps) {
  Matrix256 power = engine_matrix();
  for (int i = 0; i < 128; ++i) power = square(power);  // T^(2^128)
  Random random(2019);
  std::vector<Xoshiro> lanes{seeded(2019)};
  for (int k = 1; k < Random::kLanes; ++k) lanes.push_back(Xoshiro{product(power, lanes.back().s)});
  for (int step = 0; step < 200; ++step)
    for (int k = 0; k < Random::kLanes; ++k)
      ASSERT_EQ(random.bits(), lanes[static_cast<std::size_t>(k)].next())
          << "lane " << k << ", step " << step;
}

TEST(Random, UniformIsTheTop52BitsOfAWord) {
  Random a(42), b(42);
  for (int i = 0; i < 100; ++i)
    EXPECT_EQ(a.uniform(), static_cast<double>(b.bits() >> 12) * 0x1.0p-52);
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

// Block draws of every size, between scalar draws of every kind, take the same words in the same
// order as scalar draws alone.
TEST(Random, BlockDrawsGiveTheScalarDrawsBitForBit) {
  Random block(11), scalar(11);
  for (const std::size_t n : {0, 1, 2, 3, 5, 63, 64, 65, 127, 300, 1000, 4097}) {
    std::vector<double> out(n);
    block.uniform(out);
    for (const double x : out) ASSERT_EQ(x, scalar.uniform()) << n;
    block.uniform_positive(out);
    for (const double x : out) ASSERT_EQ(x, scalar.uniform_positive()) << n;
    block.uniform(out, -3.0, 7.5);
    for (const double x : out) ASSERT_EQ(x, scalar.uniform(-3.0, 7.5)) << n;
    block.normal(out);
    for (const double x : out) ASSERT_EQ(x, scalar.normal()) << n;
    block.signs(out);
    for (const double x : out) ASSERT_EQ(x, scalar.sign()) << n;
    std::vector<double> signs(n);
    block.uniform_with_signs(out, signs);
    for (std::size_t j = 0; j < n; ++j) {
      const std::uint64_t word = scalar.bits();
      ASSERT_EQ(out[j], Random::to_unit(word)) << n;
      ASSERT_EQ(signs[j], ((word >> Random::kSpareBit) & 1U) != 0 ? 1.0 : -1.0) << n;
    }
    ASSERT_EQ(block.sign(), scalar.sign());
    ASSERT_EQ(block.index(n + 1), scalar.index(n + 1));
    ASSERT_EQ(block.bits(), scalar.bits());
  }
}

TEST(Random, SubstreamsDependOnTheItemNotOnWhatWasDrawn) {
  Random a(3), b(3);
  for (int i = 0; i < 777; ++i) b.bits();
  Random a5 = a.substream(5), b5 = b.substream(5), a6 = a.substream(6);
  int equal_to_parent = 0, equal_to_sibling = 0;
  for (int i = 0; i < 1000; ++i) {
    const std::uint64_t x = a5.bits();
    ASSERT_EQ(x, b5.bits());
    equal_to_sibling += x == a6.bits();
    equal_to_parent += x == a.bits();
  }
  EXPECT_EQ(equal_to_sibling, 0);
  EXPECT_EQ(equal_to_parent, 0);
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

// The sign taken from a spare bit of the uniform's word is fair and independent of the uniform:
// its mean is 0 in each quarter of [0, 1) (4 standard errors: 4 / sqrt(n / 4)).
TEST(Random, SignsFromTheUniformsWordsAreFairInEveryQuarter) {
  Random random(6);
  const std::size_t n = 400000;
  std::vector<double> u(n), sign(n);
  random.uniform_with_signs(u, sign);
  double sum[4] = {}, count[4] = {};
  for (std::size_t j = 0; j < n; ++j) {
    ASSERT_TRUE(sign[j] == 1.0 || sign[j] == -1.0);
    const auto quarter = static_cast<std::size_t>(4 * u[j]);
    sum[quarter] += sign[j];
    ++count[quarter];
  }
  for (int q = 0; q < 4; ++q) EXPECT_NEAR(sum[q] / count[q], 0.0, 4 / std::sqrt(n / 4.0)) << q;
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

// The block form, on more draws: the first four moments of N(0, 1) (0, 1, 0, 3) and the share
// beyond 3 sigma (0.27 %), each within about five standard errors.
TEST(Random, NormalBlocksHaveTheMomentsAndTailsOfTheStandardNormal) {
  Random random(8);
  std::vector<double> z(1000000);
  random.normal(z);
  double m1 = 0, m2 = 0, m3 = 0, m4 = 0;
  int beyond_three = 0;
  for (const double x : z) {
    m1 += x;
    m2 += x * x;
    m3 += x * x * x;
    m4 += x * x * x * x;
    beyond_three += std::abs(x) > 3.0;
  }
  const double n = static_cast<double>(z.size());
  EXPECT_NEAR(m1 / n, 0.0, 0.005);
  EXPECT_NEAR(m2 / n, 1.0, 0.007);
  EXPECT_NEAR(m3 / n, 0.0, 0.012);
  EXPECT_NEAR(m4 / n, 3.0, 0.05);
  EXPECT_NEAR(beyond_three / n, 0.0026998, 0.00026);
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
