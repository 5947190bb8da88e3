#pragma once
// pygmo's fitness vector [f, c_eq_1..c_eq_nec, c_ineq_1..c_ineq_nic] (equalities c_eq = 0,
// inequalities c_ineq <= 0, each met within its c_tol as pygmo's problem.feasibility_f has it) as
// the framework's constrained form: one constraint g_i <= 0 per entry after f,
//
//   g_i = |c_eq_i| - c_tol_i  (an equality)      g_i = c_ineq_i - c_tol_i  (an inequality),
//
// feasible exactly when pygmo calls the point feasible, and the cost every solver sees as the
// bundled constrained problems have it: the exact L1 penalty f + penalty * sum max(0, g_i). An
// unconstrained problem's cost is f, bit for bit. With pygmo's default c_tol of 0 an equality
// holds only where c_eq is exactly 0, which a swarm's random points never are: every point then
// pays the penalty, so a swarm needs c_tol > 0 (1e-6, say) on equality constraints, or a
// constrained refiner after it.

#include <nlohmann/json.hpp>

#include "columba/types.hpp"

namespace columba::python {

class FitnessLayout {
 public:
  FitnessLayout() = default;
  // c_tol: one tolerance per constraint (nec + nic of them), in the fitness' order.
  FitnessLayout(Eigen::Index nec, Eigen::Index nic, Vector c_tol, double penalty);

  Eigen::Index size() const { return 1 + nec_ + nic_; }
  Eigen::Index constraint_count() const { return nec_ + nic_; }
  bool constrained() const { return constraint_count() > 0; }

  // g from a fitness vector (size constraint_count()).
  void constraints(ConstVectorRef fitness, VectorRef g) const;
  double cost(ConstVectorRef fitness) const;
  // From a fitness vector and its Jacobian (size() x n, row-major, pygmo's dense gradient): the
  // Jacobian of g (constraint_count() x n, row-major) and the gradient of the cost, which on a
  // kink (g_i = 0) takes the side where g_i does not count.
  void constraint_jacobian(ConstVectorRef fitness, const double* fitness_jacobian, Eigen::Index n,
                           double* g_jacobian) const;
  void cost_gradient(ConstVectorRef fitness, const double* fitness_jacobian, Eigen::Index n,
                     VectorRef gradient) const;

  // A batch's fitness vectors (size() x N, one column per point) as costs, or as objectives,
  // costs and constraints (constraint_count() x N): what a batch form writes.
  void batch_costs(const Eigen::MatrixXd& fitness, VectorRef costs) const;
  void batch_constrained(const Eigen::MatrixXd& fitness, VectorRef objectives, VectorRef costs,
                         Eigen::Ref<Eigen::MatrixXd> constraints) const;

  // A point's report from its fitness: {"cost", "fitness"} and, when constrained, "feasible".
  nlohmann::json report(ConstVectorRef fitness) const;
  // Whether a point is feasible (every g_i <= 0; always, unconstrained).
  bool feasible(ConstVectorRef fitness) const;

  // {"nec": .., "nic": .., "c_tol": [..], "penalty": ..}, for run records.
  nlohmann::json to_json() const;

 private:
  double g(ConstVectorRef fitness, Eigen::Index i) const;
  double g_slope(ConstVectorRef fitness, Eigen::Index i) const;  // dg_i / dc_i: 1 or sign(c_eq)

  Eigen::Index nec_ = 0;
  Eigen::Index nic_ = 0;
  Vector c_tol_;
  double penalty_ = 0.0;
};

}  // namespace columba::python
