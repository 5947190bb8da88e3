// The formulas of docs/spec.md §1.2-1.4 one by one, against values worked out by hand.

#include "formulas.hpp"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <numbers>
#include <vector>

namespace columba::pio {
namespace {

TEST(PioFormulas, AdaptiveRAtStartMiddleAndEndOfMapCompass) {
  // τ(1) = −10 + 20/150 = −9.8667: R = 1/(1 + 100·e^9.8667) = 1/(1 + 100·19276.9).
  EXPECT_NEAR(adaptive_tau(1, 150), -9.866666666666667, 1e-15);
  EXPECT_NEAR(adaptive_r(1, 150, 1.0, 100.0), 5.18753e-7, 1e-11);
  // τ(Nc1/2) = 0: R = 1/(a + b).
  EXPECT_DOUBLE_EQ(adaptive_tau(75, 150), 0.0);
  EXPECT_DOUBLE_EQ(adaptive_r(75, 150, 1.0, 100.0), 1.0 / 101.0);
  EXPECT_DOUBLE_EQ(adaptive_r(75, 150, 2.0, 3.0), 1.0 / 5.0);
  // τ(Nc1) = 10: R = 1/(1 + 100·e^−10) = 1/1.0045400 = 0.995481.
  EXPECT_DOUBLE_EQ(adaptive_tau(150, 150), 10.0);
  EXPECT_NEAR(adaptive_r(150, 150, 1.0, 100.0), 0.9954805, 1e-7);
}

TEST(PioFormulas, ExpansionContractionFallsFromOneToOneMinusQ) {
  EXPECT_DOUBLE_EQ(expansion_contraction(0, 150, 0.5), 1.0);
  EXPECT_DOUBLE_EQ(expansion_contraction(75, 150, 0.5), 0.75);
  EXPECT_DOUBLE_EQ(expansion_contraction(150, 150, 0.5), 0.5);
  EXPECT_DOUBLE_EQ(expansion_contraction(30, 120, 0.8), 0.8);
}

TEST(PioFormulas, LogisticSequenceFromFixedSeed) {
  // u = 0.1 → 4·0.1·0.9 = 0.36 → 4·0.36·0.64 = 0.9216 → 4·0.9216·0.0784 = 0.28901376.
  const Population u = logistic_sequence(Vector::Constant(2, 0.1), 4, 4.0);
  ASSERT_EQ(u.rows(), 2);
  ASSERT_EQ(u.cols(), 4);
  const std::vector<double> expected = {0.1, 0.36, 0.9216, 0.28901376};
  for (Eigen::Index n = 0; n < 4; ++n) {
    EXPECT_NEAR(u(0, n), expected[static_cast<std::size_t>(n)], 1e-15) << "u_" << n + 1;
    EXPECT_EQ(u(1, n), u(0, n));
  }
  // μ = 2 converges to its fixed point 1 − 1/μ = 0.5.
  EXPECT_NEAR(logistic_sequence(Vector::Constant(1, 0.2), 60, 2.0)(0, 59), 0.5, 1e-12);
}

TEST(PioFormulas, ChaoticSeedRedrawsNearFixedPoints) {
  for (double u : {0.0, 0.0009, 0.2495, 0.2505, 0.5, 0.7509, 0.9991, 1.0})
    EXPECT_TRUE(near_fixed_point(u)) << u;
  for (double u : {0.0011, 0.1, 0.2488, 0.4, 0.7511, 0.9}) EXPECT_FALSE(near_fixed_point(u)) << u;

  // Component 0: 0.5004 is redrawn, 0.3 kept. Component 1: four near-misses, then 0.6.
  const std::vector<double> script = {0.5004, 0.3, 0.2495, 0.0005, 0.9995, 0.7509, 0.6};
  std::size_t next = 0;
  const Vector u1 = chaotic_seed(2, [&] { return script.at(next++); });
  EXPECT_EQ(next, script.size());
  EXPECT_EQ(u1[0], 0.3);
  EXPECT_EQ(u1[1], 0.6);
}

TEST(PioFormulas, GeometricScheduleFromThePaperSettings) {
  const std::vector<std::int64_t> expected = {150, 120, 96, 77, 62, 50, 40, 32,
                                              26,  21,  17, 14, 12, 10, 10, 10};
  std::vector<std::int64_t> schedule = {150};
  while (schedule.size() < expected.size())
    schedule.push_back(geometric_population(schedule.back(), 0.8, 10));
  EXPECT_EQ(schedule, expected);
}

TEST(PioFormulas, HalvingScheduleNeverBelowOne) {
  const std::vector<std::int64_t> expected = {150, 75, 38, 19, 10, 5, 3, 2, 1, 1};
  std::vector<std::int64_t> schedule = {150};
  while (schedule.size() < expected.size()) schedule.push_back(halving_population(schedule.back()));
  EXPECT_EQ(schedule, expected);
}

TEST(PioFormulas, PaperScheduleIsTheConstantOfEquation20) {
  EXPECT_EQ(paper_population(150, 0.8, 10), 110);
  EXPECT_EQ(paper_population(10, 0.7, 0), 7);  // 0.7·10 is 7.000000000000001 in binary
  EXPECT_EQ(ceil_product(7.2), 8);
}

TEST(PioFormulas, CompressionOnThePhaseClock) {
  // t_L = 1 of L = 50: 0.5 + 0.5·cos(π/50) = 0.99901; t_L = L: 0.5 + 0.5·cos(π) = 0.
  EXPECT_NEAR(compression_phase(151, 150, 200, 0.5), 0.9990134, 1e-7);
  EXPECT_NEAR(compression_phase(200, 150, 200, 0.5), 0.0, 1e-15);
  EXPECT_NEAR(compression_phase(175, 150, 200, 0.3), 0.3, 1e-15);  // cos(π/2) = 0
  EXPECT_NEAR(compression_phase(200, 150, 200, 0.8), 0.6, 1e-15);  // 2s − 1
}

TEST(PioFormulas, CompressionOnTheGlobalClock) {
  // t = 151 of Nc2 = 200: 0.5 + 0.5·cos(0.755π) = 0.5 − 0.5·0.71813 = 0.14094.
  EXPECT_NEAR(compression_global(151, 200, 0.5), 0.1409369, 1e-7);
  EXPECT_NEAR(compression_global(200, 200, 0.5), 0.0, 1e-15);
  EXPECT_NEAR(compression_global(100, 200, 0.4), 0.4, 1e-15);
}

TEST(PioFormulas, WeightedCenterWithInverseCosts) {
  // F = 1/(1+eps), 1/(1+eps), 1/(2+eps) ≈ 1, 1, 0.5: Xc = (0·1 + 1·1 + 3·0.5)/2.5 = 1.
  Population x(2, 3);
  x << 0.0, 1.0, 3.0,  //
      2.0, 2.0, 2.0;
  const Vector costs = Vector::Map(std::vector<double>{1.0, 1.0, 2.0}.data(), 3);
  const Vector weights = landmark_weights(costs);
  EXPECT_DOUBLE_EQ(weights[0], 1.0 / (1.0 + DBL_EPSILON));
  EXPECT_DOUBLE_EQ(weights[2], 1.0 / (2.0 + DBL_EPSILON));
  const Vector center = landmark_center(x, costs, CenterForm::weighted_mean);
  EXPECT_NEAR(center[0], 1.0, 1e-15);
  EXPECT_NEAR(center[1], 2.0, 1e-15);
  // The paper's Eq. (14) divides once more by N_p = 3.
  const Vector paper = landmark_center(x, costs, CenterForm::paper);
  EXPECT_NEAR(paper[0], 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(paper[1], 2.0 / 3.0, 1e-15);
}

TEST(PioFormulas, WeightedCenterWithNegativeCosts) {
  // f = −2, 0, 2 → g = f + 4 = 2, 4, 6 → F = 1/2, 1/4, 1/6 (the best weighs 1/|f_min|);
  // Xc = (0/2 + 6/4 + 12/6) / (11/12) = 3.5·12/11 = 42/11.
  Population x(1, 3);
  x << 0.0, 6.0, 12.0;
  const Vector costs = Vector::Map(std::vector<double>{-2.0, 0.0, 2.0}.data(), 3);
  const Vector weights = landmark_weights(costs);
  EXPECT_NEAR(weights[0], 0.5, 1e-15);
  EXPECT_NEAR(weights[1], 0.25, 1e-15);
  EXPECT_NEAR(weights[2], 1.0 / 6.0, 1e-15);
  EXPECT_NEAR(landmark_center(x, costs, CenterForm::weighted_mean)[0], 42.0 / 11.0, 1e-14);
}

TEST(PioFormulas, WeightedCenterOfInfiniteCosts) {
  Population x(1, 3);
  x << 1.0, 2.0, 6.0;
  const double inf = std::numeric_limits<double>::infinity();
  // An infinite cost weighs nothing...
  EXPECT_NEAR(landmark_center(x, Vector::Map(std::vector<double>{1.0, inf, 1.0}.data(), 3),
                              CenterForm::weighted_mean)[0],
              3.5, 1e-14);
  // ...and when nothing weighs anything the centre is the plain mean.
  EXPECT_DOUBLE_EQ(landmark_center(x, Vector::Constant(3, inf), CenterForm::weighted_mean)[0], 3.0);
}

}  // namespace
}  // namespace columba::pio
