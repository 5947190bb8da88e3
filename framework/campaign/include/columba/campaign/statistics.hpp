#pragma once
// The statistics of a campaign table: summaries of a sample, the two-sided Wilcoxon rank-sum
// test (normal approximation with tie and continuity corrections) and Holm's step-down
// correction for many comparisons.

#include <cstddef>
#include <vector>

namespace columba::campaign {

struct Summary {
  std::size_t count = 0;
  double mean = 0;
  double std = 0;  // sample standard deviation (n - 1); 0 for a single value
  double median = 0;
  double best = 0;   // smallest
  double worst = 0;  // largest
};

// The summary of a non-empty sample; infinite values take part (the mean of a sample with +inf
// is +inf), NaN is an Error.
Summary summarise(const std::vector<double>& values);

struct RankSumTest {
  double w = 0;  // the rank sum of the first sample (average ranks for ties)
  double z = 0;  // (W - E[W]) / sd, after the continuity correction; 0 when sd = 0
  double p = 1;  // two-sided
};

// Wilcoxon rank-sum (Mann-Whitney) test of x against y, two-sided, by the normal approximation:
//   E[W] = n1 (N + 1) / 2,  Var[W] = n1 n2 / 12 · ((N + 1) − Σ(t³ − t) / (N (N − 1))),
// t the sizes of the groups of tied values, N = n1 + n2, a continuity correction of 0.5 towards
// E[W], and p = erfc(|z| / √2). This is R's wilcox.test(x, y, exact = FALSE, correct = TRUE)
// and SciPy's mannwhitneyu(method = "asymptotic"). Both samples must be non-empty.
RankSumTest wilcoxon_rank_sum(const std::vector<double>& x, const std::vector<double>& y);

// Holm's adjusted p-values, in the order given: sort ascending, p_(i) · (m − i + 1) with i from 1,
// running maximum, capped at 1 (R's p.adjust(p, "holm")).
std::vector<double> holm(const std::vector<double>& p);

}  // namespace columba::campaign
