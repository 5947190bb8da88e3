#include "python_problem.hpp"

#include <cmath>

#include "columba/error.hpp"
#include "convert.hpp"

namespace columba::python {

namespace {

std::string type_name(py::handle object) {
  return py::str(py::type::handle_of(object).attr("__name__"));
}

}  // namespace

// pygmo's rule: a UDP offers `method` when it has it, unless it also has has_<method>() and that
// returns False.
bool offers(const py::object& udp, const std::string& method) {
  if (!py::hasattr(udp, method.c_str())) return false;
  const std::string probe = "has_" + method;
  return !py::hasattr(udp, probe.c_str()) || udp.attr(probe.c_str())().cast<bool>();
}

namespace {

// get_nec(), get_nic(), get_nobj(), get_nix(): the method's count, or `absent` without one.
Eigen::Index count_of(const py::object& udp, const char* method, Eigen::Index absent,
                      const std::string& who) {
  if (!py::hasattr(udp, method)) return absent;
  const py::object value = udp.attr(method)();
  if (!py::isinstance<py::int_>(value) || value.cast<long long>() < 0)
    throw usage_error(who + ": " + method + "() must return an integer >= 0, got " +
                      std::string(py::repr(value)));
  return static_cast<Eigen::Index>(value.cast<long long>());
}

Bounds bounds_of(const py::object& udp, const std::string& who) {
  const py::object both = udp.attr("get_bounds")();
  if (!py::isinstance<py::sequence>(both) || py::len(both) != 2)
    throw usage_error(who + ": get_bounds() must return (lower, upper), got " +
                      std::string(py::repr(both)));
  const py::sequence pair = both.cast<py::sequence>();
  Bounds bounds{to_vector(pair[0], who + ": get_bounds() lower"),
                to_vector(pair[1], who + ": get_bounds() upper")};
  const Eigen::Index n = bounds.lower.size();
  if (n == 0 || bounds.upper.size() != n)
    throw usage_error(who + ": get_bounds() gives " + std::to_string(n) + " lower and " +
                      std::to_string(bounds.upper.size()) +
                      " upper bounds; give as many of each, at least one");
  for (Eigen::Index i = 0; i < n; ++i)
    if (!std::isfinite(bounds.lower[i]) || !std::isfinite(bounds.upper[i]) ||
        bounds.lower[i] > bounds.upper[i])
      throw usage_error(who + ": get_bounds() entry " + std::to_string(i) + " is [" +
                        std::to_string(bounds.lower[i]) + ", " + std::to_string(bounds.upper[i]) +
                        "]; Columba needs finite bounds with lower <= upper (a swarm draws its "
                        "points in them)");
  return bounds;
}

Vector tolerances_of(py::handle c_tol, Eigen::Index count, const std::string& who) {
  Vector tolerances = Vector::Zero(count);
  if (c_tol.is_none()) return tolerances;
  if (py::isinstance<py::float_>(c_tol) || py::isinstance<py::int_>(c_tol))
    tolerances.setConstant(c_tol.cast<double>());
  else
    tolerances = to_vector(c_tol, who + ": c_tol (one per constraint)", count);
  for (Eigen::Index i = 0; i < count; ++i)
    if (!(tolerances[i] >= 0.0) || !std::isfinite(tolerances[i]))
      throw usage_error(who + ": c_tol must be finite and >= 0, got " +
                        std::to_string(tolerances[i]));
  return tolerances;
}

std::vector<std::pair<Eigen::Index, Eigen::Index>> sparsity_of(const py::object& udp,
                                                               const FitnessLayout& layout,
                                                               Eigen::Index n,
                                                               const std::string& who) {
  std::vector<std::pair<Eigen::Index, Eigen::Index>> entries;
  if (!offers(udp, "gradient_sparsity")) return entries;
  for (py::handle entry : udp.attr("gradient_sparsity")()) {
    const auto pair = entry.cast<std::pair<long long, long long>>();
    if (pair.first < 0 || pair.first >= layout.size() || pair.second < 0 || pair.second >= n)
      throw usage_error(who + ": gradient_sparsity() entry (" + std::to_string(pair.first) + ", " +
                        std::to_string(pair.second) + ") lies outside the " +
                        std::to_string(layout.size()) + " x " + std::to_string(n) + " Jacobian");
    entries.emplace_back(pair.first, pair.second);
  }
  return entries;
}

// fitness()'s return value as a vector of `size` numbers; lists and tuples without numpy.
Vector fitness_values(const py::object& values, Eigen::Index size, const std::string& who) {
  if (PyList_Check(values.ptr()) || PyTuple_Check(values.ptr())) {
    const auto n = static_cast<Eigen::Index>(PySequence_Fast_GET_SIZE(values.ptr()));
    if (n == size) {
      Vector out(size);
      PyObject** items = PySequence_Fast_ITEMS(values.ptr());
      for (Eigen::Index i = 0; i < size; ++i) {
        out[i] = PyFloat_AsDouble(items[i]);
        if (out[i] == -1.0 && PyErr_Occurred()) throw py::error_already_set();
      }
      return out;
    }
  }
  return to_vector(values,
                   who + ": fitness() (the objective, then get_nec() equality and " +
                       "get_nic() inequality constraints)",
                   size);
}

}  // namespace

PythonProblem::PythonProblem(py::object udp, py::handle c_tol, double penalty)
    : udp_(std::move(udp)) {
  const std::string type = type_name(udp_);
  name_ = py::hasattr(udp_, "get_name") ? std::string(py::str(udp_.attr("get_name")())) : type;
  const std::string who = "problem '" + name_ + "'";
  for (const char* needed : {"fitness", "get_bounds"})
    if (!py::hasattr(udp_, needed))
      throw usage_error(who + ": a " + type + " is not a pygmo-style problem: it has no " + needed +
                        "() (a problem needs fitness(x) and get_bounds())");
  extra_info_ = py::hasattr(udp_, "get_extra_info")
                    ? std::string(py::str(udp_.attr("get_extra_info")()))
                    : name_;
  if (const auto nobj = count_of(udp_, "get_nobj", 1, who); nobj != 1)
    throw usage_error(who + ": get_nobj() is " + std::to_string(nobj) +
                      "; Columba minimises a single objective");
  if (const auto nix = count_of(udp_, "get_nix", 0, who); nix != 0)
    throw usage_error(who + ": get_nix() is " + std::to_string(nix) +
                      "; Columba's solvers take continuous variables only");
  bounds_ = bounds_of(udp_, who);
  const Eigen::Index nec = count_of(udp_, "get_nec", 0, who);
  const Eigen::Index nic = count_of(udp_, "get_nic", 0, who);
  if (!(penalty >= 0.0) || !std::isfinite(penalty))
    throw usage_error(who + ": penalty must be finite and >= 0, got " + std::to_string(penalty));
  layout_ = FitnessLayout(nec, nic, tolerances_of(c_tol, nec + nic, who), penalty);
  has_gradient_ = offers(udp_, "gradient");
  if (has_gradient_) gradient_sparsity_ = sparsity_of(udp_, layout_, dimension(), who);
}

PythonProblem::~PythonProblem() {
  // The object is released with the GIL held, whichever thread drops the last reference.
  if (!Py_IsInitialized()) {
    udp_.release();
    return;
  }
  const py::gil_scoped_acquire gil;
  udp_ = py::object();
}

template <class Call>
auto PythonProblem::call_python(Call&& call) const {
  if (errors_->pending()) throw PythonCallbackFailed();
  const py::gil_scoped_acquire gil;
  try {
    auto result = call();
    check_signals(*errors_);
    return result;
  } catch (const py::error_already_set& e) {
    errors_->keep(e);
    throw;
  }
}

Vector PythonProblem::fitness(ConstVectorRef x) const {
  return call_python([&] {
    return fitness_values(udp_.attr("fitness")(to_numpy(x)), layout_.size(),
                          "problem '" + name_ + "'");
  });
}

Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>
PythonProblem::fitness_jacobian(ConstVectorRef x) const {
  const Eigen::Index n = dimension(), rows = layout_.size();
  const auto expected =
      gradient_sparsity_.empty() ? rows * n : static_cast<Eigen::Index>(gradient_sparsity_.size());
  const Vector values = call_python([&] {
    return to_vector(udp_.attr("gradient")(to_numpy(x)),
                     "problem '" + name_ + "': gradient() (pygmo's layout)", expected);
  });
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> jacobian(rows, n);
  if (gradient_sparsity_.empty()) {
    jacobian = Eigen::Map<const decltype(jacobian)>(values.data(), rows, n);
  } else {
    jacobian.setZero();
    for (std::size_t k = 0; k < gradient_sparsity_.size(); ++k)
      jacobian(gradient_sparsity_[k].first, gradient_sparsity_[k].second) =
          values[static_cast<Eigen::Index>(k)];
  }
  return jacobian;
}

Eigen::MatrixXd PythonProblem::batch_fitness(Eigen::Ref<const Population> points) const {
  const Eigen::Index n = points.rows(), count = points.cols();
  const Vector values = call_python([&] {
    py::array_t<double> dvs(n * count);
    Eigen::Map<Population>(dvs.mutable_data(), n, count) = points;
    return to_vector(udp_.attr("batch_fitness")(dvs),
                     "problem '" + name_ + "': batch_fitness() (the fitness vectors end to end)",
                     layout_.size() * count);
  });
  return Eigen::Map<const Eigen::MatrixXd>(values.data(), layout_.size(), count);
}

double PythonProblem::evaluate(ConstVectorRef x) const { return layout_.cost(fitness(x)); }

double PythonProblem::evaluate_with_gradient(ConstVectorRef x, VectorRef gradient) const {
  const Vector values = fitness(x);
  const auto jacobian = fitness_jacobian(x);
  layout_.cost_gradient(values, jacobian.data(), dimension(), gradient);
  return layout_.cost(values);
}

ConstrainedValue PythonProblem::evaluate_constrained(ConstVectorRef x,
                                                     VectorRef constraints) const {
  const Vector values = fitness(x);
  layout_.constraints(values, constraints);
  return {values[0], layout_.cost(values)};
}

ConstrainedValue PythonProblem::evaluate_constrained_with_derivatives(ConstVectorRef x,
                                                                      VectorRef constraints,
                                                                      VectorRef objective_gradient,
                                                                      double* jacobian) const {
  const Vector values = fitness(x);
  const auto fitness_jac = fitness_jacobian(x);
  layout_.constraints(values, constraints);
  objective_gradient = fitness_jac.row(0).transpose();
  if (jacobian != nullptr)
    layout_.constraint_jacobian(values, fitness_jac.data(), dimension(), jacobian);
  return {values[0], layout_.cost(values)};
}

nlohmann::json PythonProblem::report(ConstVectorRef x) const { return layout_.report(fitness(x)); }

void PythonBatchProblem::evaluate_batch(Eigen::Ref<const Population> points,
                                        VectorRef costs) const {
  layout().batch_costs(batch_fitness(points), costs);
}

void PythonBatchProblem::evaluate_constrained_batch(Eigen::Ref<const Population> points,
                                                    VectorRef objectives, VectorRef costs,
                                                    Eigen::Ref<Eigen::MatrixXd> constraints) const {
  layout().batch_constrained(batch_fitness(points), objectives, costs, constraints);
}

std::shared_ptr<PythonProblem> make_python_problem(py::object udp, py::handle c_tol,
                                                   double penalty) {
  if (offers(udp, "batch_fitness"))
    return std::make_shared<PythonBatchProblem>(std::move(udp), c_tol, penalty);
  return std::make_shared<PythonProblem>(std::move(udp), c_tol, penalty);
}

}  // namespace columba::python
