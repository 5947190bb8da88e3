#pragma once
// The problem as IPOPT's TNLP: every call goes through the run's evaluator, so it is counted,
// budgeted and checked like any other evaluation.
//
// Two forms. With a constrained form (and its derivatives): minimise f(x) subject to
// g(x) + margin <= 0 and the bounds, with the Jacobian sparse in the problem's own structure
// (Problem::constraint_jacobian_structure(), dense by default). Without one: the cost and its
// gradient under the bounds alone (m = 0).
//
// With a DifferenceHessian (the problem's Hessian structure, or dense), IPOPT gets the Hessian of
// its Lagrangian σ·f + Σ λ_i·(g_i + margin) from differences of ∇f + Jᵀλ; without one it runs
// its limited-memory quasi-Newton approximation. The difference points are evaluations like any
// other: counted, budgeted, and kept when one is the best feasible point.
//
// One evaluation per point: the first call at a new x evaluates f, g, ∇f and the Jacobian's
// values together and the other callbacks at that x are served from the cache. IPOPT asks for the
// derivatives at nearly every point it evaluates (its line search accepts the first trial step
// on most iterations), so evaluating them apart would count most points twice.
//
// Nothing is thrown through IPOPT. The first exception (the problem's, or the evaluator's checks)
// is stored, the callback returns false and intermediate_callback() stops IPOPT at its next
// iteration; solve() rethrows it. A spent budget or an observer's request stops IPOPT the same
// way. Each IPOPT iteration is one trace row (Context::end_iteration).

#include <coin/IpTNLP.hpp>
#include <exception>
#include <memory>
#include <vector>

#include "columba/context.hpp"
#include "columba/problem.hpp"
#include "difference_hessian.hpp"

namespace columba::ipopt {

class ProblemNlp final : public Ipopt::TNLP {
 public:
  // constrained: the constrained form; otherwise the cost with its gradient. margin tightens
  // every g_i to g_i + margin <= 0. start is the point IPOPT starts from (inside the bounds).
  // hessian: null for IPOPT's limited-memory approximation.
  ProblemNlp(const Problem& problem, Context& context, bool constrained, double margin,
             Vector start, std::unique_ptr<DifferenceHessian> hessian);

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override;
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                          Ipopt::Number* z_L, Ipopt::Number* z_U, Ipopt::Index m, bool init_lambda,
                          Ipopt::Number* lambda) override;
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
              Ipopt::Number& obj_value) override;
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
                   Ipopt::Number* grad_f) override;
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
              Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
                  Ipopt::Index nele_jac, Ipopt::Index* iRow, Ipopt::Index* jCol,
                  Ipopt::Number* values) override;
  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number obj_factor,
              Ipopt::Index m, const Ipopt::Number* lambda, bool new_lambda, Ipopt::Index nele_hess,
              Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) override;
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index m,
                         const Ipopt::Number* g, const Ipopt::Number* lambda,
                         Ipopt::Number obj_value, const Ipopt::IpoptData* ip_data,
                         Ipopt::IpoptCalculatedQuantities* ip_cq) override;
  bool intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iter, Ipopt::Number obj_value,
                             Ipopt::Number inf_pr, Ipopt::Number inf_du, Ipopt::Number mu,
                             Ipopt::Number d_norm, Ipopt::Number regularization_size,
                             Ipopt::Number alpha_du, Ipopt::Number alpha_pr, Ipopt::Index ls_trials,
                             const Ipopt::IpoptData* ip_data,
                             Ipopt::IpoptCalculatedQuantities* ip_cq) override;

  // True when this adapter stopped IPOPT (a budget, an observer or an exception).
  bool interrupted() const { return interrupted_; }
  void rethrow_if_failed() const {
    if (error_) std::rethrow_exception(error_);
  }

 private:
  // f, g, ∇f and the Jacobian's values at one point.
  struct Evaluation {
    Vector g, gradient, values;
    double f = 0.0;
  };

  // Evaluates at x unless the cache holds it; false when the budget refused the evaluation or
  // it failed (the adapter then stops IPOPT).
  bool evaluate_at(Ipopt::Index n, const Ipopt::Number* x, bool new_x);
  // One evaluation into `into`, with evaluate_at()'s refusals.
  bool evaluate_into(ConstVectorRef point, Evaluation& into);
  // σ·∇f + Jᵀλ of an evaluation.
  void lagrangian_gradient(const Evaluation& at, double sigma, const Ipopt::Number* lambda,
                           Vector& out) const;

  const Problem& problem_;
  Context& context_;
  bool constrained_;
  double margin_;
  Vector start_;
  std::vector<Ipopt::Index> rows_, columns_;  // the Jacobian's structure, as IPOPT reads it
  std::unique_ptr<DifferenceHessian> hessian_;
  std::exception_ptr error_;
  bool interrupted_ = false;

  bool cached_ = false;
  Vector x_;
  Evaluation at_x_, perturbed_;
};

}  // namespace columba::ipopt
