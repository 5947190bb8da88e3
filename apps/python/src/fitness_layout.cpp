#include "fitness_layout.hpp"

#include <cmath>
#include <utility>
#include <vector>

namespace columba::python {

FitnessLayout::FitnessLayout(Eigen::Index nec, Eigen::Index nic, Vector c_tol, double penalty)
    : nec_(nec), nic_(nic), c_tol_(std::move(c_tol)), penalty_(penalty) {}

double FitnessLayout::g(ConstVectorRef fitness, Eigen::Index i) const {
  const double c = fitness[1 + i];
  return (i < nec_ ? std::abs(c) : c) - c_tol_[i];
}

double FitnessLayout::g_slope(ConstVectorRef fitness, Eigen::Index i) const {
  if (i >= nec_) return 1.0;
  return fitness[1 + i] < 0.0 ? -1.0 : 1.0;
}

void FitnessLayout::constraints(ConstVectorRef fitness, VectorRef out) const {
  for (Eigen::Index i = 0; i < constraint_count(); ++i) out[i] = g(fitness, i);
}

double FitnessLayout::cost(ConstVectorRef fitness) const {
  if (!constrained()) return fitness[0];
  double violation = 0.0;
  for (Eigen::Index i = 0; i < constraint_count(); ++i) violation += std::max(0.0, g(fitness, i));
  return fitness[0] + penalty_ * violation;
}

void FitnessLayout::constraint_jacobian(ConstVectorRef fitness, const double* fitness_jacobian,
                                        Eigen::Index n, double* g_jacobian) const {
  for (Eigen::Index i = 0; i < constraint_count(); ++i) {
    const double slope = g_slope(fitness, i);
    for (Eigen::Index j = 0; j < n; ++j)
      g_jacobian[i * n + j] = slope * fitness_jacobian[(1 + i) * n + j];
  }
}

void FitnessLayout::cost_gradient(ConstVectorRef fitness, const double* fitness_jacobian,
                                  Eigen::Index n, VectorRef gradient) const {
  for (Eigen::Index j = 0; j < n; ++j) gradient[j] = fitness_jacobian[j];
  for (Eigen::Index i = 0; i < constraint_count(); ++i) {
    if (g(fitness, i) <= 0.0) continue;
    const double weight = penalty_ * g_slope(fitness, i);
    for (Eigen::Index j = 0; j < n; ++j) gradient[j] += weight * fitness_jacobian[(1 + i) * n + j];
  }
}

void FitnessLayout::batch_costs(const Eigen::MatrixXd& fitness, VectorRef costs) const {
  for (Eigen::Index j = 0; j < fitness.cols(); ++j) costs[j] = cost(fitness.col(j));
}

void FitnessLayout::batch_constrained(const Eigen::MatrixXd& fitness, VectorRef objectives,
                                      VectorRef costs,
                                      Eigen::Ref<Eigen::MatrixXd> constraint_values) const {
  for (Eigen::Index j = 0; j < fitness.cols(); ++j) {
    objectives[j] = fitness(0, j);
    costs[j] = cost(fitness.col(j));
    constraints(fitness.col(j), constraint_values.col(j));
  }
}

bool FitnessLayout::feasible(ConstVectorRef fitness) const {
  for (Eigen::Index i = 0; i < constraint_count(); ++i)
    if (g(fitness, i) > 0.0) return false;
  return true;
}

nlohmann::json FitnessLayout::report(ConstVectorRef fitness) const {
  nlohmann::json out = {{"cost", cost(fitness)},
                        {"fitness", std::vector<double>(fitness.begin(), fitness.end())}};
  if (constrained()) out["feasible"] = feasible(fitness);
  return out;
}

nlohmann::json FitnessLayout::to_json() const {
  nlohmann::json tolerances = nlohmann::json::array();
  for (Eigen::Index i = 0; i < c_tol_.size(); ++i) tolerances.push_back(c_tol_[i]);
  return {{"nec", nec_}, {"nic", nic_}, {"c_tol", tolerances}, {"penalty", penalty_}};
}

}  // namespace columba::python
