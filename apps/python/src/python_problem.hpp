#pragma once
// A problem written in Python, in pygmo's user-defined-problem protocol, so that a pygmo user's
// class runs unchanged: fitness(x) -> [f] or [f, c_eq..., c_ineq...], get_bounds(), and
// optionally get_nec(), get_nic(), gradient(x) (pygmo's layout: dense, or at the entries of
// gradient_sparsity()), batch_fitness(dvs) (points and fitness vectors flattened end to end),
// get_name(), get_extra_info(). The constraints become the framework's constrained form
// (fitness_layout.hpp).
//
// Every call into Python holds the GIL, so that the thread pool's threads take turns: the
// results of a run are those of one thread, bit for bit. A problem with batch_fitness
// (PythonBatchProblem) gets one call per population from the evaluator. The first exception a
// call raises (KeyboardInterrupt included: signals are checked after every call) is kept in
// errors() and the run unwinds without calling Python again (errors.hpp).

#include <pybind11/pybind11.h>

#include <memory>
#include <string>

#include "columba/batch_form.hpp"
#include "columba/problem.hpp"
#include "errors.hpp"
#include "fitness_layout.hpp"

namespace columba::python {

namespace py = pybind11;

class PythonProblem : public Problem {
 public:
  // Reads the class's shape once (the GIL held). c_tol: None, a number or one per constraint.
  // A class that is not a pygmo problem (no fitness or get_bounds), has several objectives or
  // integer variables, or gives bad bounds is a usage error naming what is wrong.
  PythonProblem(py::object udp, py::handle c_tol, double penalty);
  ~PythonProblem() override;

  std::string name() const override { return name_; }
  std::string extra_info() const override { return extra_info_; }
  const Bounds& bounds() const override { return bounds_; }
  double evaluate(ConstVectorRef x) const override;

  bool has_gradient() const override { return has_gradient_; }
  double evaluate_with_gradient(ConstVectorRef x, VectorRef gradient) const override;

  bool has_constraints() const override { return layout_.constrained(); }
  Eigen::Index constraint_count() const override { return layout_.constraint_count(); }
  ConstrainedValue evaluate_constrained(ConstVectorRef x, VectorRef constraints) const override;
  bool has_constraint_derivatives() const override { return has_gradient_ && has_constraints(); }
  ConstrainedValue evaluate_constrained_with_derivatives(ConstVectorRef x, VectorRef constraints,
                                                         VectorRef objective_gradient,
                                                         double* jacobian) const override;

  // {"cost", "fitness"} and, for a constrained problem, "feasible".
  nlohmann::json report(ConstVectorRef x) const override;

  const FitnessLayout& layout() const { return layout_; }
  const std::shared_ptr<PendingPythonError>& errors() const { return errors_; }
  const py::object& udp() const { return udp_; }

 protected:
  // The fitness vectors of the columns of points (size() x N), from one batch_fitness() call.
  Eigen::MatrixXd batch_fitness(Eigen::Ref<const Population> points) const;

 private:
  Vector fitness(ConstVectorRef x) const;
  // pygmo's gradient at x as the dense size() x n Jacobian of the fitness, row-major.
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> fitness_jacobian(
      ConstVectorRef x) const;
  // Calls `call` with the GIL held, keeping what it raises (and a pending signal) in errors_.
  template <class Call>
  auto call_python(Call&& call) const;

  py::object udp_;
  std::string name_;
  std::string extra_info_;
  Bounds bounds_;
  FitnessLayout layout_;
  bool has_gradient_ = false;
  std::vector<std::pair<Eigen::Index, Eigen::Index>> gradient_sparsity_;  // empty: dense
  std::shared_ptr<PendingPythonError> errors_ = std::make_shared<PendingPythonError>();
};

// A Python problem with batch_fitness: one call per population.
class PythonBatchProblem final : public PythonProblem, public BatchForm {
 public:
  using PythonProblem::PythonProblem;

  void evaluate_batch(Eigen::Ref<const Population> points, VectorRef costs) const override;
  void evaluate_constrained_batch(Eigen::Ref<const Population> points, VectorRef objectives,
                                  VectorRef costs,
                                  Eigen::Ref<Eigen::MatrixXd> constraints) const override;
};

// Whether a pygmo-style object offers `method` (gradient, gradient_sparsity, batch_fitness):
// it has it, and has_<method>(), where it has one, returns True (pygmo's rule).
bool offers(const py::object& udp, const std::string& method);

// The Python problem for a pygmo-style object: a PythonBatchProblem when it offers
// batch_fitness.
std::shared_ptr<PythonProblem> make_python_problem(py::object udp, py::handle c_tol,
                                                   double penalty);

}  // namespace columba::python
