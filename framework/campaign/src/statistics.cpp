#include "columba/campaign/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "columba/error.hpp"

namespace columba::campaign {

namespace {

double median_of_sorted(const std::vector<double>& sorted) {
  const std::size_t n = sorted.size();
  return n % 2 == 1 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
}

// Average ranks (1-based) of `values`, and Σ(t³ − t) over the groups of ties.
std::vector<double> average_ranks(const std::vector<double>& values, double& tie_sum) {
  std::vector<std::size_t> order(values.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](auto a, auto b) { return values[a] < values[b]; });
  std::vector<double> ranks(values.size());
  tie_sum = 0;
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j + 1 < order.size() && values[order[j + 1]] == values[order[i]]) ++j;
    const double rank = 0.5 * static_cast<double>(i + j) + 1.0;
    for (std::size_t k = i; k <= j; ++k) ranks[order[k]] = rank;
    const double t = static_cast<double>(j - i + 1);
    tie_sum += t * t * t - t;
    i = j + 1;
  }
  return ranks;
}

void check_no_nan(const std::vector<double>& values, const char* what) {
  for (const double v : values)
    if (std::isnan(v)) throw Error(std::string(what) + ": a sample holds NaN");
}

}  // namespace

Summary summarise(const std::vector<double>& values) {
  if (values.empty()) throw Error("summarise: empty sample");
  check_no_nan(values, "summarise");
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  Summary s;
  s.count = values.size();
  s.mean = std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(s.count);
  if (s.count > 1 && std::isfinite(s.mean)) {
    double squares = 0;
    for (const double v : values) squares += (v - s.mean) * (v - s.mean);
    s.std = std::sqrt(squares / static_cast<double>(s.count - 1));
  } else if (s.count > 1) {
    s.std = std::numeric_limits<double>::quiet_NaN();
  }
  s.median = median_of_sorted(sorted);
  s.best = sorted.front();
  s.worst = sorted.back();
  return s;
}

RankSumTest wilcoxon_rank_sum(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.empty() || y.empty()) throw Error("wilcoxon_rank_sum: empty sample");
  check_no_nan(x, "wilcoxon_rank_sum");
  check_no_nan(y, "wilcoxon_rank_sum");
  std::vector<double> all = x;
  all.insert(all.end(), y.begin(), y.end());
  double tie_sum = 0;
  const std::vector<double> ranks = average_ranks(all, tie_sum);
  const double n1 = static_cast<double>(x.size()), n2 = static_cast<double>(y.size());
  const double n = n1 + n2;
  RankSumTest test;
  test.w =
      std::accumulate(ranks.begin(), ranks.begin() + static_cast<std::ptrdiff_t>(x.size()), 0.0);
  const double mean = n1 * (n + 1) / 2;
  const double variance = n1 * n2 / 12 * ((n + 1) - tie_sum / (n * (n - 1)));
  if (variance <= 0) return test;  // every value tied: no evidence either way
  const double deviation = test.w - mean;
  const double corrected = std::copysign(std::max(0.0, std::abs(deviation) - 0.5), deviation);
  test.z = corrected / std::sqrt(variance);
  test.p = std::min(1.0, std::erfc(std::abs(test.z) / std::sqrt(2.0)));
  return test;
}

std::vector<double> holm(const std::vector<double>& p) {
  const std::size_t m = p.size();
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return p[a] < p[b]; });
  std::vector<double> adjusted(m);
  double running = 0;
  for (std::size_t i = 0; i < m; ++i) {
    running = std::max(running, std::min(1.0, static_cast<double>(m - i) * p[order[i]]));
    adjusted[order[i]] = running;
  }
  return adjusted;
}

}  // namespace columba::campaign
