// CEC 2006 g10 (Liang et al. 2006; Hock & Schittkowski's problem 106, a heat exchanger design):
// a linear objective in 8 variables under 3 linear and 3 bilinear constraints,
//
//   f(x) = x1 + x2 + x3
//   g1 = −1 + 0.0025 (x4 + x6)
//   g2 = −1 + 0.0025 (x5 + x7 − x4)
//   g3 = −1 + 0.01 (x8 − x5)
//   g4 = −x1 x6 + 833.33252 x4 + 100 x1 − 83333.333
//   g5 = −x2 x7 + 1250 x5 + x2 x4 − 1250 x4
//   g6 = −x3 x8 + 1250000 + x3 x5 − 2500 x5
//
// on 100 <= x1 <= 10000, 1000 <= x2, x3 <= 10000, 10 <= x4..x8 <= 1000. f* = 7049.24802052867 at
// x* = (579.306685017979589, 1359.97067807935605, 5109.97065743133317, 182.01769963061534,
// 295.601173702746792, 217.982300369384632, 286.41652592786852, 395.601173702746735), every
// constraint active. g4..g6 are of order 1e5 to 1e7 where g1..g3 are of order 1: the scaling
// is the report's and is part of what makes the problem hard, so it is kept.

#include "components.hpp"
#include "constrained_problem.hpp"

namespace columba::constrained {
namespace {

struct G10 {
  static constexpr const char* name = "cec2006_g10";
  static constexpr int n = 8;
  static constexpr int m = 6;
  static constexpr std::array<double, n> lower{100, 1000, 1000, 10, 10, 10, 10, 10};
  static constexpr std::array<double, n> upper{10000, 10000, 10000, 1000, 1000, 1000, 1000, 1000};
  static constexpr double best_cost = 7049.24802052867;
  static constexpr std::array<double, n> best_x{
      579.306685017979589, 1359.97067807935605, 5109.97065743133317, 182.01769963061534,
      295.601173702746792, 217.982300369384632, 286.41652592786852,  395.601173702746735};

  static double objective(const X<n>& x) { return x(0) + x(1) + x(2); }
  static void objective_gradient(const X<n>&, X<n>& df) { df << 1, 1, 1, 0, 0, 0, 0, 0; }
  static void constraints(const X<n>& x, G<m>& g) {
    g << -1.0 + 0.0025 * (x(3) + x(5)), -1.0 + 0.0025 * (x(4) + x(6) - x(3)),
        -1.0 + 0.01 * (x(7) - x(4)), -x(0) * x(5) + 833.33252 * x(3) + 100.0 * x(0) - 83333.333,
        -x(1) * x(6) + 1250.0 * x(4) + x(1) * x(3) - 1250.0 * x(3),
        -x(2) * x(7) + 1250000.0 + x(2) * x(4) - 2500.0 * x(4);
  }
  static void jacobian(const X<n>& x, Jacobian<m, n>& j) {
    j.setZero();
    j(0, 3) = j(0, 5) = 0.0025;
    j(1, 3) = -0.0025;
    j(1, 4) = j(1, 6) = 0.0025;
    j(2, 4) = -0.01;
    j(2, 7) = 0.01;
    j(3, 0) = 100.0 - x(5);
    j(3, 3) = 833.33252;
    j(3, 5) = -x(0);
    j(4, 1) = x(3) - x(6);
    j(4, 3) = x(1) - 1250.0;
    j(4, 4) = 1250.0;
    j(4, 6) = -x(1);
    j(5, 2) = x(4) - x(7);
    j(5, 4) = x(2) - 2500.0;
    j(5, 7) = -x(2);
  }
};

}  // namespace

Component cec2006_g10() {
  return constrained_component<G10>(
      "CEC 2006 g10: linear, 8 variables, 3 linear and 3 bilinear constraints, f* = 7049.248");
}

}  // namespace columba::constrained
