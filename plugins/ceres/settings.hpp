#pragma once
// The five Ceres methods and their options. Kept free of Ceres' headers: plugin.cpp declares the
// options from here, and only the two solver files translate them into Ceres' own structs.
//
//   ceres:lm, ceres:dogleg      trust-region least squares (::ceres::Solve) on the problem's
//                               residuals, bounds set on the parameter block
//   ceres:lbfgs, ceres:bfgs,    line search (::ceres::GradientProblemSolver) on the cost and
//   ceres:ncg                   gradient; unbounded, the result is projected into the bounds

#include <string>
#include <vector>

#include "columba/options.hpp"

namespace columba::ceres {

enum class Method { lm, dogleg, lbfgs, bfgs, ncg };

// The methods, one row each: the component's name after "ceres:" and its one-line summary.
struct MethodInfo {
  Method method;
  std::string name;
  std::string summary;
};
const std::vector<MethodInfo>& methods();

const std::string& to_string(Method method);  // "lm", ..., from methods()
bool is_least_squares(Method method);

struct Settings {
  Method method = Method::lm;
  // Shared (Ceres' Solver::Options fields of the same names).
  int max_iterations = 100;           // max_num_iterations
  double function_tolerance = 1e-6;   // stop when |dcost| / cost falls below this
  double gradient_tolerance = 1e-10;  // stop when the (projected) gradient's max-norm does
  double parameter_tolerance = 1e-8;  // stop when |dx| / (|x| + tol) does
  bool verbose = false;               // Ceres' per-iteration progress on stdout
  // Least squares only.
  std::string linear_solver = "dense_qr";  // the problem is one dense parameter block
  int num_threads = 1;  // Jacobian evaluation threads; the run's evaluator owns parallelism
  // ceres:dogleg only.
  std::string dogleg_type = "traditional";
};

OptionSet options(Method method);
Settings read_settings(Method method, const Options& options);

}  // namespace columba::ceres
