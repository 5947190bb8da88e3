#include "nlp.hpp"

#include <algorithm>
#include <limits>
#include <string>

#include "columba/error.hpp"

namespace columba::ipopt {

namespace {

// IPOPT reads bounds at or beyond ±1e19 (its nlp_lower_bound_inf / nlp_upper_bound_inf) as none.
constexpr double kNoBound = 1e19;

}  // namespace

ProblemNlp::ProblemNlp(const Problem& problem, Context& context, bool constrained, double margin,
                       Vector start, std::unique_ptr<DifferenceHessian> hessian)
    : problem_(problem),
      context_(context),
      constrained_(constrained),
      margin_(margin),
      start_(std::move(start)),
      hessian_(std::move(hessian)) {
  const auto n = problem.dimension();
  at_x_.gradient.resize(n);
  perturbed_.gradient.resize(n);
  if (!constrained_) return;
  const std::vector<JacobianEntry> structure = problem.constraint_jacobian_structure();
  check_jacobian_structure(problem, structure);
  if (structure.size() > static_cast<std::size_t>(std::numeric_limits<Ipopt::Index>::max()))
    throw Error("problem '" + problem.name() + "': " + std::to_string(structure.size()) +
                " Jacobian entries are more than IPOPT can index");
  rows_.reserve(structure.size());
  columns_.reserve(structure.size());
  for (const JacobianEntry& entry : structure) {
    rows_.push_back(static_cast<Ipopt::Index>(entry.row));
    columns_.push_back(static_cast<Ipopt::Index>(entry.column));
  }
  for (Evaluation* e : {&at_x_, &perturbed_}) {
    e->g.resize(problem.constraint_count());
    e->values.resize(static_cast<Eigen::Index>(structure.size()));
  }
}

bool ProblemNlp::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                              Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) {
  n = static_cast<Ipopt::Index>(problem_.dimension());
  m = constrained_ ? static_cast<Ipopt::Index>(problem_.constraint_count()) : 0;
  nnz_jac_g = static_cast<Ipopt::Index>(rows_.size());
  nnz_h_lag = hessian_ ? static_cast<Ipopt::Index>(hessian_->entries().size()) : 0;
  index_style = C_STYLE;
  return true;
}

bool ProblemNlp::get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u,
                                 Ipopt::Index m, Ipopt::Number* g_l, Ipopt::Number* g_u) {
  const Bounds& bounds = problem_.bounds();
  std::copy_n(bounds.lower.data(), n, x_l);
  std::copy_n(bounds.upper.data(), n, x_u);
  std::fill_n(g_l, m, -kNoBound);
  std::fill_n(g_u, m, -margin_);
  // A row without Jacobian entries is a constant that no step can move (uav_path's rows at the
  // fixed start and goal): bounding it could only make IPOPT's problem infeasible.
  std::vector<bool> moves(static_cast<std::size_t>(m), false);
  for (const Ipopt::Index row : rows_) moves[static_cast<std::size_t>(row)] = true;
  for (Ipopt::Index i = 0; i < m; ++i)
    if (!moves[static_cast<std::size_t>(i)]) g_u[i] = kNoBound;
  return true;
}

bool ProblemNlp::get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool,
                                    Ipopt::Number*, Ipopt::Number*, Ipopt::Index, bool,
                                    Ipopt::Number*) {
  if (init_x) std::copy_n(start_.data(), n, x);
  return true;
}

bool ProblemNlp::evaluate_at(Ipopt::Index n, const Ipopt::Number* x, bool new_x) {
  const Eigen::Map<const Vector> point(x, n);
  // new_x is IPOPT's hint; the comparison also serves a point IPOPT calls new but has seen.
  if (cached_ && (!new_x || point == x_)) return true;
  cached_ = false;
  if (!evaluate_into(point, at_x_)) return false;
  x_ = point;
  cached_ = true;
  return true;
}

bool ProblemNlp::evaluate_into(ConstVectorRef point, Evaluation& into) {
  if (interrupted_) return false;
  Evaluator& evaluator = context_.evaluator();
  if (evaluator.exhausted()) {
    interrupted_ = true;
    return false;
  }
  try {
    into.f = constrained_ ? evaluator
                                .evaluate_constrained_with_sparse_jacobian(
                                    point, into.g, into.gradient, into.values)
                                .objective
                          : evaluator.evaluate_with_gradient(point, into.gradient);
  } catch (...) {
    error_ = std::current_exception();
    interrupted_ = true;
    return false;
  }
  return true;
}

void ProblemNlp::lagrangian_gradient(const Evaluation& at, double sigma,
                                     const Ipopt::Number* lambda, Vector& out) const {
  out = sigma * at.gradient;
  for (std::size_t k = 0; k < rows_.size(); ++k)
    out[columns_[k]] += lambda[rows_[k]] * at.values[static_cast<Eigen::Index>(k)];
}

bool ProblemNlp::eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
                        Ipopt::Number& obj_value) {
  if (!evaluate_at(n, x, new_x)) return false;
  obj_value = at_x_.f;
  return true;
}

bool ProblemNlp::eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
                             Ipopt::Number* grad_f) {
  if (!evaluate_at(n, x, new_x)) return false;
  std::copy_n(at_x_.gradient.data(), n, grad_f);
  return true;
}

bool ProblemNlp::eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
                        Ipopt::Number* g) {
  if (m == 0) return true;
  if (!evaluate_at(n, x, new_x)) return false;
  std::copy_n(at_x_.g.data(), m, g);
  return true;
}

bool ProblemNlp::eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index,
                            Ipopt::Index nele_jac, Ipopt::Index* iRow, Ipopt::Index* jCol,
                            Ipopt::Number* values) {
  if (values == nullptr) {
    std::copy_n(rows_.data(), nele_jac, iRow);
    std::copy_n(columns_.data(), nele_jac, jCol);
    return true;
  }
  if (nele_jac == 0) return true;
  if (!evaluate_at(n, x, new_x)) return false;
  std::copy_n(at_x_.values.data(), nele_jac, values);
  return true;
}

bool ProblemNlp::eval_h(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
                        Ipopt::Number obj_factor, Ipopt::Index, const Ipopt::Number* lambda, bool,
                        Ipopt::Index nele_hess, Ipopt::Index* iRow, Ipopt::Index* jCol,
                        Ipopt::Number* values) {
  if (!hessian_) return false;
  if (values == nullptr) {
    for (Ipopt::Index k = 0; k < nele_hess; ++k) {
      const JacobianEntry& e = hessian_->entries()[static_cast<std::size_t>(k)];
      iRow[k] = static_cast<Ipopt::Index>(e.row);
      jCol[k] = static_cast<Ipopt::Index>(e.column);
    }
    return true;
  }
  if (!evaluate_at(n, x, new_x)) return false;
  Vector base;
  lagrangian_gradient(at_x_, obj_factor, lambda, base);
  const auto gradient = [&](const Vector& point, Vector& out) {
    if (!evaluate_into(point, perturbed_)) return false;
    lagrangian_gradient(perturbed_, obj_factor, lambda, out);
    return true;
  };
  return hessian_->evaluate(x_, base, problem_.bounds(), gradient, values);
}

// The answer is the evaluator's best point (Context::finish), which is IPOPT's final point
// whenever that is the best feasible one it evaluated.
void ProblemNlp::finalize_solution(Ipopt::SolverReturn, Ipopt::Index, const Ipopt::Number*,
                                   const Ipopt::Number*, const Ipopt::Number*, Ipopt::Index,
                                   const Ipopt::Number*, const Ipopt::Number*, Ipopt::Number,
                                   const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) {}

bool ProblemNlp::intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index, Ipopt::Number,
                                       Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                                       Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Index,
                                       const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) {
  if (interrupted_) return false;
  context_.end_iteration();
  if (!context_.next_iteration_allowed() || context_.evaluator().exhausted()) {
    interrupted_ = true;
    return false;
  }
  return true;
}

}  // namespace columba::ipopt
