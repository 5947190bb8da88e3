// CEC 2006 g06 (Liang et al. 2006, after Floudas & Pardalos 1987): a cubic objective in 2
// variables whose feasible region is a thin crescent between two circles:
//
//   f(x) = (x1 − 10)³ + (x2 − 20)³
//   g1 = −(x1 − 5)² − (x2 − 5)² + 100       (outside the circle of radius 10 about (5, 5))
//   g2 = (x1 − 6)² + (x2 − 5)² − 82.81      (inside the circle of radius 9.1 about (6, 5))
//
// on 13 <= x1 <= 100, 0 <= x2 <= 100. f* = −6961.81387558015 at
// x* = (14.09500000000000064, 0.8429607892154795668), the crescent's tip, both constraints
// active. The feasible region is about 0.007 % of the box: a test of reaching feasibility.

#include <cmath>

#include "components.hpp"
#include "constrained_problem.hpp"

namespace columba::constrained {
namespace {

struct G06 {
  static constexpr const char* name = "cec2006_g06";
  static constexpr int n = 2;
  static constexpr int m = 2;
  static constexpr std::array<double, n> lower{13, 0};
  static constexpr std::array<double, n> upper{100, 100};
  static constexpr double best_cost = -6961.81387558015;
  static constexpr std::array<double, n> best_x{14.09500000000000064, 0.8429607892154795668};

  static double objective(const X<n>& x) {
    return std::pow(x(0) - 10.0, 3) + std::pow(x(1) - 20.0, 3);
  }
  static void objective_gradient(const X<n>& x, X<n>& df) {
    df << 3.0 * (x(0) - 10.0) * (x(0) - 10.0), 3.0 * (x(1) - 20.0) * (x(1) - 20.0);
  }
  static void constraints(const X<n>& x, G<m>& g) {
    const double a = x(0) - 5.0, b = x(0) - 6.0, c = x(1) - 5.0;
    g << -a * a - c * c + 100.0, b * b + c * c - 82.81;
  }
  static void jacobian(const X<n>& x, Jacobian<m, n>& j) {
    j << -2.0 * (x(0) - 5.0), -2.0 * (x(1) - 5.0), 2.0 * (x(0) - 6.0), 2.0 * (x(1) - 5.0);
  }
};

}  // namespace

Component cec2006_g06() {
  return constrained_component<G06>(
      "CEC 2006 g06: cubic, 2 variables, a crescent-shaped feasible region, f* = -6961.814");
}

}  // namespace columba::constrained
