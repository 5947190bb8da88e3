// CEC 2006 g09 (Liang et al. 2006; Hock & Schittkowski's problem 100): a polynomial of degree 6
// in 7 variables under 4 polynomial constraints,
//
//   f(x) = (x1 − 10)² + 5 (x2 − 12)² + x3⁴ + 3 (x4 − 11)² + 10 x5⁶ + 7 x6² + x7⁴
//          − 4 x6 x7 − 10 x6 − 8 x7
//   g1 = −127 + 2 x1² + 3 x2⁴ + x3 + 4 x4² + 5 x5
//   g2 = −282 + 7 x1 + 3 x2 + 10 x3² + x4 − x5
//   g3 = −196 + 23 x1 + x2² + 6 x6² − 8 x7
//   g4 = 4 x1² + x2² − 3 x1 x2 + 2 x3² + 5 x6 − 11 x7
//
// on −10 <= x_i <= 10. f* = 680.630057374402 at x* = (2.33049935147405174, 1.95137236847114592,
// −0.477541399510615805, 4.36572624923625874, −0.624486959100388983, 1.03813099410962173,
// 1.5942266780671519), g1 and g4 active.

#include <cmath>

#include "components.hpp"
#include "constrained_problem.hpp"

namespace columba::constrained {
namespace {

double square(double t) { return t * t; }

struct G09 {
  static constexpr const char* name = "cec2006_g09";
  static constexpr int n = 7;
  static constexpr int m = 4;
  static constexpr std::array<double, n> lower{-10, -10, -10, -10, -10, -10, -10};
  static constexpr std::array<double, n> upper{10, 10, 10, 10, 10, 10, 10};
  static constexpr double best_cost = 680.630057374402;
  static constexpr std::array<double, n> best_x{
      2.33049935147405174,   1.95137236847114592, -0.477541399510615805, 4.36572624923625874,
      -0.624486959100388983, 1.03813099410962173, 1.5942266780671519};

  static double objective(const X<n>& x) {
    return square(x(0) - 10.0) + 5.0 * square(x(1) - 12.0) + square(square(x(2))) +
           3.0 * square(x(3) - 11.0) + 10.0 * std::pow(x(4), 6) + 7.0 * square(x(5)) +
           square(square(x(6))) - 4.0 * x(5) * x(6) - 10.0 * x(5) - 8.0 * x(6);
  }
  static void objective_gradient(const X<n>& x, X<n>& df) {
    df << 2.0 * (x(0) - 10.0), 10.0 * (x(1) - 12.0), 4.0 * std::pow(x(2), 3), 6.0 * (x(3) - 11.0),
        60.0 * std::pow(x(4), 5), 14.0 * x(5) - 4.0 * x(6) - 10.0,
        4.0 * std::pow(x(6), 3) - 4.0 * x(5) - 8.0;
  }
  static void constraints(const X<n>& x, G<m>& g) {
    g << -127.0 + 2.0 * square(x(0)) + 3.0 * square(square(x(1))) + x(2) + 4.0 * square(x(3)) +
             5.0 * x(4),
        -282.0 + 7.0 * x(0) + 3.0 * x(1) + 10.0 * square(x(2)) + x(3) - x(4),
        -196.0 + 23.0 * x(0) + square(x(1)) + 6.0 * square(x(5)) - 8.0 * x(6),
        4.0 * square(x(0)) + square(x(1)) - 3.0 * x(0) * x(1) + 2.0 * square(x(2)) + 5.0 * x(5) -
            11.0 * x(6);
  }
  static void jacobian(const X<n>& x, Jacobian<m, n>& j) {
    j << 4.0 * x(0), 12.0 * std::pow(x(1), 3), 1, 8.0 * x(3), 5, 0, 0,  //
        7, 3, 20.0 * x(2), 1, -1, 0, 0,                                 //
        23, 2.0 * x(1), 0, 0, 0, 12.0 * x(5), -8,                       //
        8.0 * x(0) - 3.0 * x(1), 2.0 * x(1) - 3.0 * x(0), 4.0 * x(2), 0, 0, 5, -11;
  }
};

}  // namespace

Component cec2006_g09() {
  return constrained_component<G09>(
      "CEC 2006 g09: polynomial, 7 variables, 4 nonlinear constraints, f* = 680.630");
}

}  // namespace columba::constrained
