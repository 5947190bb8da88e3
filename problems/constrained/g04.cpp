// CEC 2006 g04 (Liang et al. 2006; Himmelblau's problem 11): a quadratic objective in 5 variables
// with three quadratic quantities u, v, w each held in a band, 6 constraints:
//
//   f(x) = 5.3578547 x3² + 0.8356891 x1 x5 + 37.293239 x1 − 40792.141
//   u = 85.334407 + 0.0056858 x2 x5 + 0.0006262 x1 x4 − 0.0022053 x3 x5,   0 <= u <= 92
//   v = 80.51249 + 0.0071317 x2 x5 + 0.0029955 x1 x2 + 0.0021813 x3²,     90 <= v <= 110
//   w = 9.300961 + 0.0047026 x3 x5 + 0.0012547 x1 x3 + 0.0019085 x3 x4,   20 <= w <= 25
//   g1 = u − 92, g2 = −u, g3 = v − 110, g4 = 90 − v, g5 = w − 25, g6 = 20 − w
//
// on 78 <= x1 <= 102, 33 <= x2 <= 45, 27 <= x3, x4, x5 <= 45. f* = −30665.53867178332 at
// x* = (78, 33, 29.9952560256815985, 45, 36.7758129057882073), g1 and g6 active; x1, x2 and x4
// sit on their bounds.

#include "components.hpp"
#include "constrained_problem.hpp"

namespace columba::constrained {
namespace {

struct G04 {
  static constexpr const char* name = "cec2006_g04";
  static constexpr int n = 5;
  static constexpr int m = 6;
  static constexpr std::array<double, n> lower{78, 33, 27, 27, 27};
  static constexpr std::array<double, n> upper{102, 45, 45, 45, 45};
  static constexpr double best_cost = -30665.53867178332;
  static constexpr std::array<double, n> best_x{78, 33, 29.9952560256815985, 45,
                                                36.7758129057882073};

  static double u(const X<n>& x) {
    return 85.334407 + 0.0056858 * x(1) * x(4) + 0.0006262 * x(0) * x(3) - 0.0022053 * x(2) * x(4);
  }
  static double v(const X<n>& x) {
    return 80.51249 + 0.0071317 * x(1) * x(4) + 0.0029955 * x(0) * x(1) + 0.0021813 * x(2) * x(2);
  }
  static double w(const X<n>& x) {
    return 9.300961 + 0.0047026 * x(2) * x(4) + 0.0012547 * x(0) * x(2) + 0.0019085 * x(2) * x(3);
  }
  static X<n> u_gradient(const X<n>& x) {
    return {0.0006262 * x(3), 0.0056858 * x(4), -0.0022053 * x(4), 0.0006262 * x(0),
            0.0056858 * x(1) - 0.0022053 * x(2)};
  }
  static X<n> v_gradient(const X<n>& x) {
    return {0.0029955 * x(1), 0.0071317 * x(4) + 0.0029955 * x(0), 2.0 * 0.0021813 * x(2), 0.0,
            0.0071317 * x(1)};
  }
  static X<n> w_gradient(const X<n>& x) {
    return {0.0012547 * x(2), 0.0, 0.0047026 * x(4) + 0.0012547 * x(0) + 0.0019085 * x(3),
            0.0019085 * x(2), 0.0047026 * x(2)};
  }

  static double objective(const X<n>& x) {
    return 5.3578547 * x(2) * x(2) + 0.8356891 * x(0) * x(4) + 37.293239 * x(0) - 40792.141;
  }
  static void objective_gradient(const X<n>& x, X<n>& df) {
    df << 0.8356891 * x(4) + 37.293239, 0.0, 2.0 * 5.3578547 * x(2), 0.0, 0.8356891 * x(0);
  }
  static void constraints(const X<n>& x, G<m>& g) {
    g << u(x) - 92.0, -u(x), v(x) - 110.0, 90.0 - v(x), w(x) - 25.0, 20.0 - w(x);
  }
  static void jacobian(const X<n>& x, Jacobian<m, n>& j) {
    j.row(0) = u_gradient(x);
    j.row(1) = -u_gradient(x);
    j.row(2) = v_gradient(x);
    j.row(3) = -v_gradient(x);
    j.row(4) = w_gradient(x);
    j.row(5) = -w_gradient(x);
  }
};

}  // namespace

Component cec2006_g04() {
  return constrained_component<G04>(
      "CEC 2006 g04: quadratic, 5 variables, 6 quadratic constraints, f* = -30665.539");
}

}  // namespace columba::constrained
