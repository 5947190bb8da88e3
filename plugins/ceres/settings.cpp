#include "settings.hpp"

namespace columba::ceres_plugin {

const char* to_string(Method method) {
  switch (method) {
    case Method::lm:
      return "lm";
    case Method::dogleg:
      return "dogleg";
    case Method::lbfgs:
      return "lbfgs";
    case Method::bfgs:
      return "bfgs";
    case Method::ncg:
      break;
  }
  return "ncg";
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

}  // namespace columba::ceres_plugin
