// The statistics of `columba table` against values worked out by hand (formulas in
// apps/columba/statistics.hpp) and against published examples.

#include "columba/campaign/statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "columba/error.hpp"

namespace columba::campaign {
namespace {

TEST(Summary, MeanSampleStdMedianBestWorst) {
  // {3, 1, 4, 1, 5}: mean 14/5 = 2.8; squared deviations 0.04 + 3.24 + 1.44 + 3.24 + 4.84 = 12.8,
  // / (5 - 1) = 3.2, std = sqrt(3.2); sorted 1 1 3 4 5, median 3.
  const Summary s = summarise({3, 1, 4, 1, 5});
  EXPECT_EQ(s.count, 5u);
  EXPECT_DOUBLE_EQ(s.mean, 2.8);
  EXPECT_DOUBLE_EQ(s.std, std::sqrt(3.2));
  EXPECT_DOUBLE_EQ(s.median, 3);
  EXPECT_DOUBLE_EQ(s.best, 1);
  EXPECT_DOUBLE_EQ(s.worst, 5);
  EXPECT_DOUBLE_EQ(summarise({4, 1, 2, 3}).median, 2.5);
  EXPECT_DOUBLE_EQ(summarise({7}).std, 0);
  EXPECT_THROW(summarise({}), Error);
  EXPECT_THROW(summarise({1, std::nan("")}), Error);
}

TEST(Wilcoxon, SeparatedSamplesWithoutTies) {
  // x = 1..4, y = 5..8: W = 1+2+3+4 = 10, E[W] = 4·9/2 = 18, Var = 4·4/12·9 = 12,
  // z = (10 - 18 + 0.5)/sqrt(12) = -2.1650635, p = erfc(2.1650635/sqrt 2) = 0.0303828
  // (R: wilcox.test(1:4, 5:8, exact = FALSE)$p.value = 0.03038282).
  const RankSumTest t = wilcoxon_rank_sum({1, 2, 3, 4}, {5, 6, 7, 8});
  EXPECT_DOUBLE_EQ(t.w, 10);
  EXPECT_NEAR(t.z, -2.165063509461097, 1e-12);
  EXPECT_NEAR(t.p, 0.03038282197657751, 1e-12);
  // The test is symmetric: swapping the samples flips z, not p.
  const RankSumTest swapped = wilcoxon_rank_sum({5, 6, 7, 8}, {1, 2, 3, 4});
  EXPECT_DOUBLE_EQ(swapped.w, 26);
  EXPECT_NEAR(swapped.z, -t.z, 1e-12);
  EXPECT_NEAR(swapped.p, t.p, 1e-12);
}

TEST(Wilcoxon, TiesUseAverageRanksAndTheTieCorrection) {
  // x = {1, 2, 2, 3}, y = {2, 3, 4, 5, 5}; pooled and sorted: 1 2 2 2 3 3 4 5 5 (N = 9).
  // Average ranks: 1 -> 1; the three 2s share ranks 2,3,4 -> 3; the two 3s share 5,6 -> 5.5;
  // 4 -> 7; the two 5s share 8,9 -> 8.5. W = 1 + 3 + 3 + 5.5 = 12.5; E[W] = 4·10/2 = 20.
  // Ties: Σ(t³ - t) = (27 - 3) + (8 - 2) + (8 - 2) = 36.
  // Var = 4·5/12 · (10 - 36/(9·8)) = 1.6666667 · 9.5 = 15.833333, sd = 3.9791121.
  // z = (12.5 - 20 + 0.5)/3.9791121 = -1.7591864, p = erfc(1.7591864/sqrt 2) = 0.0785459.
  const RankSumTest t = wilcoxon_rank_sum({1, 2, 2, 3}, {2, 3, 4, 5, 5});
  EXPECT_DOUBLE_EQ(t.w, 12.5);
  EXPECT_NEAR(t.z, -1.759186414825121, 1e-12);
  EXPECT_NEAR(t.p, 0.0785458509511907, 1e-12);
}

TEST(Wilcoxon, HollanderWolfeExampleOfRsDocumentation) {
  // R's ?wilcox.test (Hollander & Wolfe, 1973, p. 69): W (= U) = 35 there, so our rank sum is
  // 35 + n1(n1 + 1)/2 = 90. Normal approximation: E[U] = 25, Var = 10·5·16/12 = 66.667,
  // z = (10 - 0.5)/8.1649658 = 1.1635076, two-sided p = 0.2446236.
  const std::vector<double> x{0.80, 0.83, 1.89, 1.04, 1.45, 1.38, 1.91, 1.64, 0.73, 1.46};
  const std::vector<double> y{1.15, 0.88, 0.90, 0.74, 1.21};
  const RankSumTest t = wilcoxon_rank_sum(x, y);
  EXPECT_DOUBLE_EQ(t.w, 90);
  EXPECT_NEAR(t.z, 1.1635076278220096, 1e-12);
  EXPECT_NEAR(t.p, 0.24462360512698333, 1e-12);
}

TEST(Wilcoxon, AllTiedAndInfiniteValues) {
  EXPECT_DOUBLE_EQ(wilcoxon_rank_sum({2, 2}, {2, 2, 2}).p, 1.0);
  // Infinite costs (runs that found nothing finite) rank last and tie with each other.
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_DOUBLE_EQ(wilcoxon_rank_sum({1, 2, 3, 4}, {inf, inf, inf, inf}).p,
                   wilcoxon_rank_sum({1, 2, 3, 4}, {9, 9, 9, 9}).p);
  EXPECT_THROW(wilcoxon_rank_sum({}, {1}), Error);
}

TEST(Holm, MatchesRsPAdjust) {
  // p.adjust(c(0.01, 0.04, 0.03, 0.005), "holm") = 0.03 0.06 0.06 0.02: sorted 0.005, 0.01, 0.03,
  // 0.04 times 4, 3, 2, 1 = 0.02, 0.03, 0.06, 0.04; running maximum 0.02, 0.03, 0.06, 0.06.
  const auto adjusted = holm({0.01, 0.04, 0.03, 0.005});
  ASSERT_EQ(adjusted.size(), 4u);
  EXPECT_NEAR(adjusted[0], 0.03, 1e-15);
  EXPECT_NEAR(adjusted[1], 0.06, 1e-15);
  EXPECT_NEAR(adjusted[2], 0.06, 1e-15);
  EXPECT_NEAR(adjusted[3], 0.02, 1e-15);
  EXPECT_DOUBLE_EQ(holm({0.5, 0.6})[1], 1.0);  // capped at 1
  EXPECT_TRUE(holm({}).empty());
}

}  // namespace
}  // namespace columba::campaign
