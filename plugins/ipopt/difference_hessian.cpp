#include "difference_hessian.hpp"

#include <cmath>
#include <limits>

namespace columba::ipopt {
namespace {

std::vector<JacobianEntry> dense_lower_triangle(Eigen::Index n) {
  std::vector<JacobianEntry> lower;
  lower.reserve(static_cast<std::size_t>(n * (n + 1) / 2));
  for (Eigen::Index row = 0; row < n; ++row)
    for (Eigen::Index column = 0; column <= row; ++column) lower.push_back({row, column});
  return lower;
}

// The rows each column touches, in both triangles and on the diagonal.
std::vector<std::vector<Eigen::Index>> rows_of_columns(const std::vector<JacobianEntry>& lower,
                                                       Eigen::Index n) {
  std::vector<std::vector<Eigen::Index>> rows(static_cast<std::size_t>(n));
  for (Eigen::Index j = 0; j < n; ++j) rows[static_cast<std::size_t>(j)].push_back(j);
  for (const JacobianEntry& e : lower) {
    if (e.row == e.column) continue;
    rows[static_cast<std::size_t>(e.column)].push_back(e.row);
    rows[static_cast<std::size_t>(e.row)].push_back(e.column);
  }
  return rows;
}

// Greedy distance-2 colouring: column j takes the first group holding no column that shares a
// row with j.
std::vector<int> colour_columns(const std::vector<JacobianEntry>& lower, Eigen::Index n) {
  const auto rows = rows_of_columns(lower, n);  // symmetric: also the columns of each row
  std::vector<int> group(static_cast<std::size_t>(n), -1);
  std::vector<Eigen::Index> taken_by;  // per group, the last column that ruled it out
  for (Eigen::Index j = 0; j < n; ++j) {
    for (const Eigen::Index i : rows[static_cast<std::size_t>(j)])
      for (const Eigen::Index k : rows[static_cast<std::size_t>(i)]) {
        const int g = group[static_cast<std::size_t>(k)];
        if (g >= 0) taken_by[static_cast<std::size_t>(g)] = j;
      }
    int g = 0;
    while (g < static_cast<int>(taken_by.size()) && taken_by[static_cast<std::size_t>(g)] == j) ++g;
    if (g == static_cast<int>(taken_by.size())) taken_by.push_back(-1);
    group[static_cast<std::size_t>(j)] = g;
  }
  return group;
}

double step(double x, double upper) {
  const double h = std::sqrt(std::numeric_limits<double>::epsilon()) * std::max(1.0, std::abs(x));
  return x + h <= upper ? h : -h;
}

}  // namespace

DifferenceHessian::DifferenceHessian(std::vector<JacobianEntry> lower, Eigen::Index n)
    : entries_(lower.empty() ? dense_lower_triangle(n) : std::move(lower)) {
  if (entries_.size() == static_cast<std::size_t>(n * (n + 1) / 2)) {
    group_of_.resize(static_cast<std::size_t>(n));
    for (Eigen::Index j = 0; j < n; ++j)
      group_of_[static_cast<std::size_t>(j)] = static_cast<int>(j);
  } else {
    group_of_ = colour_columns(entries_, n);  // a dense structure needs no colouring
  }
  for (Eigen::Index j = 0; j < n; ++j) {
    const auto g = static_cast<std::size_t>(group_of_[static_cast<std::size_t>(j)]);
    if (g >= members_.size()) members_.resize(g + 1);
    members_[g].push_back(j);
  }
}

bool DifferenceHessian::evaluate(const Vector& x, const Vector& gradient_at_x, const Bounds& bounds,
                                 const Gradient& gradient, double* values) const {
  const Eigen::Index n = x.size();
  Vector h(n);
  for (Eigen::Index j = 0; j < n; ++j) h[j] = step(x[j], bounds.upper[j]);
  // differences.col(g): ∇L(x + δ_g) − ∇L(x), δ_g the steps of group g's columns.
  Eigen::MatrixXd differences(n, group_count());
  Vector point = x, perturbed(n);
  for (int g = 0; g < group_count(); ++g) {
    for (const Eigen::Index j : members_[static_cast<std::size_t>(g)]) point[j] = x[j] + h[j];
    if (!gradient(point, perturbed)) return false;
    differences.col(g) = perturbed - gradient_at_x;
    for (const Eigen::Index j : members_[static_cast<std::size_t>(g)]) point[j] = x[j];
  }
  for (std::size_t k = 0; k < entries_.size(); ++k) {
    const Eigen::Index i = entries_[k].row, j = entries_[k].column;
    const double by_column = differences(i, group_of_[static_cast<std::size_t>(j)]) / h[j];
    const double by_row = differences(j, group_of_[static_cast<std::size_t>(i)]) / h[i];
    values[k] = 0.5 * (by_column + by_row);
  }
  return true;
}

}  // namespace columba::ipopt
