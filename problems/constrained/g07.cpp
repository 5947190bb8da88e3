// CEC 2006 g07 (Liang et al. 2006; Hock & Schittkowski's problem 113): a convex quadratic in 10
// variables under 3 linear and 5 quadratic constraints,
//
//   f(x) = x1² + x2² + x1 x2 − 14 x1 − 16 x2 + (x3 − 10)² + 4 (x4 − 5)² + (x5 − 3)²
//          + 2 (x6 − 1)² + 5 x7² + 7 (x8 − 11)² + 2 (x9 − 10)² + (x10 − 7)² + 45
//   g1 = −105 + 4 x1 + 5 x2 − 3 x7 + 9 x8
//   g2 = 10 x1 − 8 x2 − 17 x7 + 2 x8
//   g3 = −8 x1 + 2 x2 + 5 x9 − 2 x10 − 12
//   g4 = 3 (x1 − 2)² + 4 (x2 − 3)² + 2 x3² − 7 x4 − 120
//   g5 = 5 x1² + 8 x2 + (x3 − 6)² − 2 x4 − 40
//   g6 = x1² + 2 (x2 − 2)² − 2 x1 x2 + 14 x5 − 6 x6
//   g7 = 0.5 (x1 − 8)² + 2 (x2 − 4)² + 3 x5² − x6 − 30
//   g8 = −3 x1 + 6 x2 + 12 (x9 − 8)² − 7 x10
//
// on −10 <= x_i <= 10. f* = 24.30620906818 at x* = (2.17199634142692, 2.3636830416034,
// 8.77392573913157, 5.09598443745173, 0.990654756560493, 1.43057392853463, 1.32164415364306,
// 9.82872576524495, 8.2800915887356, 8.3759266477347), g1 to g6 active.

#include "components.hpp"
#include "constrained_problem.hpp"

namespace columba::constrained {
namespace {

double square(double t) { return t * t; }

struct G07 {
  static constexpr const char* name = "cec2006_g07";
  static constexpr int n = 10;
  static constexpr int m = 8;
  static constexpr std::array<double, n> lower{-10, -10, -10, -10, -10, -10, -10, -10, -10, -10};
  static constexpr std::array<double, n> upper{10, 10, 10, 10, 10, 10, 10, 10, 10, 10};
  static constexpr double best_cost = 24.30620906818;
  static constexpr std::array<double, n> best_x{
      2.17199634142692, 2.3636830416034,  8.77392573913157, 5.09598443745173, 0.990654756560493,
      1.43057392853463, 1.32164415364306, 9.82872576524495, 8.2800915887356,  8.3759266477347};

  static double objective(const X<n>& x) {
    return square(x(0)) + square(x(1)) + x(0) * x(1) - 14.0 * x(0) - 16.0 * x(1) +
           square(x(2) - 10.0) + 4.0 * square(x(3) - 5.0) + square(x(4) - 3.0) +
           2.0 * square(x(5) - 1.0) + 5.0 * square(x(6)) + 7.0 * square(x(7) - 11.0) +
           2.0 * square(x(8) - 10.0) + square(x(9) - 7.0) + 45.0;
  }
  static void objective_gradient(const X<n>& x, X<n>& df) {
    df << 2.0 * x(0) + x(1) - 14.0, 2.0 * x(1) + x(0) - 16.0, 2.0 * (x(2) - 10.0),
        8.0 * (x(3) - 5.0), 2.0 * (x(4) - 3.0), 4.0 * (x(5) - 1.0), 10.0 * x(6),
        14.0 * (x(7) - 11.0), 4.0 * (x(8) - 10.0), 2.0 * (x(9) - 7.0);
  }
  static void constraints(const X<n>& x, G<m>& g) {
    g << -105.0 + 4.0 * x(0) + 5.0 * x(1) - 3.0 * x(6) + 9.0 * x(7),
        10.0 * x(0) - 8.0 * x(1) - 17.0 * x(6) + 2.0 * x(7),
        -8.0 * x(0) + 2.0 * x(1) + 5.0 * x(8) - 2.0 * x(9) - 12.0,
        3.0 * square(x(0) - 2.0) + 4.0 * square(x(1) - 3.0) + 2.0 * square(x(2)) - 7.0 * x(3) -
            120.0,
        5.0 * square(x(0)) + 8.0 * x(1) + square(x(2) - 6.0) - 2.0 * x(3) - 40.0,
        square(x(0)) + 2.0 * square(x(1) - 2.0) - 2.0 * x(0) * x(1) + 14.0 * x(4) - 6.0 * x(5),
        0.5 * square(x(0) - 8.0) + 2.0 * square(x(1) - 4.0) + 3.0 * square(x(4)) - x(5) - 30.0,
        -3.0 * x(0) + 6.0 * x(1) + 12.0 * square(x(8) - 8.0) - 7.0 * x(9);
  }
  static void jacobian(const X<n>& x, Jacobian<m, n>& j) {
    j.setZero();
    j.row(0) << 4, 5, 0, 0, 0, 0, -3, 9, 0, 0;
    j.row(1) << 10, -8, 0, 0, 0, 0, -17, 2, 0, 0;
    j.row(2) << -8, 2, 0, 0, 0, 0, 0, 0, 5, -2;
    j.row(3).head<4>() << 6.0 * (x(0) - 2.0), 8.0 * (x(1) - 3.0), 4.0 * x(2), -7.0;
    j.row(4).head<4>() << 10.0 * x(0), 8.0, 2.0 * (x(2) - 6.0), -2.0;
    j.row(5).head<6>() << 2.0 * x(0) - 2.0 * x(1), 4.0 * (x(1) - 2.0) - 2.0 * x(0), 0, 0, 14, -6;
    j.row(6).head<6>() << x(0) - 8.0, 4.0 * (x(1) - 4.0), 0, 0, 6.0 * x(4), -1;
    j.row(7) << -3, 6, 0, 0, 0, 0, 0, 0, 24.0 * (x(8) - 8.0), -7;
  }
};

}  // namespace

Component cec2006_g07() {
  return constrained_component<G07>(
      "CEC 2006 g07: convex quadratic, 10 variables, 8 constraints, f* = 24.306");
}

}  // namespace columba::constrained
