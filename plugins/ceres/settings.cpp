#include "settings.hpp"

#include <algorithm>

namespace columba::ceres {

const std::vector<MethodInfo>& methods() {
  static const std::vector<MethodInfo> all{
      {Method::lm, "lm", "Ceres Levenberg-Marquardt on the least-squares form, bounded"},
      {Method::dogleg, "dogleg", "Ceres dogleg trust region on the least-squares form, bounded"},
      {Method::lbfgs, "lbfgs", "Ceres L-BFGS line search on cost and gradient, result projected"},
      {Method::bfgs, "bfgs", "Ceres BFGS line search on cost and gradient, result projected"},
      {Method::ncg, "ncg",
       "Ceres nonlinear conjugate gradients on cost and gradient, result projected"},
  };
  return all;
}

const std::string& to_string(Method method) {
  const auto& all = methods();
  return std::find_if(all.begin(), all.end(),
                      [method](const MethodInfo& m) { return m.method == method; })
      ->name;
}

bool is_least_squares(Method method) { return method == Method::lm || method == Method::dogleg; }

OptionSet options(Method method) {
  const Settings defaults;
  OptionSet set;
  set.integer("max_iterations", defaults.max_iterations, 1, 1e7,
              "at most this many Ceres iterations")
      .real("function_tolerance", defaults.function_tolerance, 0.0, std::nullopt,
            "stop when an iteration changes the cost by less than this fraction of it")
      .real("gradient_tolerance", defaults.gradient_tolerance, 0.0, std::nullopt,
            "stop when the gradient's max-norm falls below this")
      .real("parameter_tolerance", defaults.parameter_tolerance, 0.0, std::nullopt,
            "stop when a step changes x by less than this fraction of |x|")
      .boolean("verbose", defaults.verbose, "print Ceres' per-iteration progress on stdout");
  if (is_least_squares(method)) {
    set.choice("linear_solver", defaults.linear_solver,
               {"dense_qr", "dense_normal_cholesky", "sparse_normal_cholesky", "cgnr"},
               "solver of the trust-region subproblem")
        .integer("num_threads", defaults.num_threads, 1, 64,
                 "threads Ceres may use (the evaluator already parallelises populations)");
  }
  if (method == Method::dogleg)
    set.choice("dogleg_type", defaults.dogleg_type, {"traditional", "subspace"},
               "Powell's dogleg or its two-dimensional subspace variant");
  return set;
}

Settings read_settings(Method method, const Options& options) {
  Settings s;
  s.method = method;
  s.max_iterations = static_cast<int>(options.integer("max_iterations"));
  s.function_tolerance = options.real("function_tolerance");
  s.gradient_tolerance = options.real("gradient_tolerance");
  s.parameter_tolerance = options.real("parameter_tolerance");
  s.verbose = options.boolean("verbose");
  if (is_least_squares(method)) {
    s.linear_solver = options.text("linear_solver");
    s.num_threads = static_cast<int>(options.integer("num_threads"));
  }
  if (method == Method::dogleg) s.dogleg_type = options.text("dogleg_type");
  return s;
}

}  // namespace columba::ceres
