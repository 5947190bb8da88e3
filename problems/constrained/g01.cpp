// CEC 2006 g01 (Liang et al. 2006, after Floudas & Pardalos 1987): a concave quadratic objective
// over nine linear constraints in 13 variables,
//
//   f(x) = 5 Σ_{i=1..4} x_i − 5 Σ_{i=1..4} x_i² − Σ_{i=5..13} x_i
//   g1 = 2x1 + 2x2 + x10 + x11 − 10    g4 = −8x1 + x10    g7 = −2x4 − x5 + x10
//   g2 = 2x1 + 2x3 + x10 + x12 − 10    g5 = −8x2 + x11    g8 = −2x6 − x7 + x11
//   g3 = 2x2 + 2x3 + x11 + x12 − 10    g6 = −8x3 + x12    g9 = −2x8 − x9 + x12
//
// on 0 <= x_i <= 1 (i = 1..9, 13), 0 <= x_i <= 100 (i = 10, 11, 12). f* = −15 at
// x* = (1, 1, 1, 1, 1, 1, 1, 1, 1, 3, 3, 3, 1), g1, g2, g3, g7, g8, g9 active. The concave
// objective puts the optimum at a vertex, which a penalty-blind local method rarely finds.

#include <initializer_list>
#include <utility>

#include "components.hpp"
#include "constrained_problem.hpp"

namespace columba::constrained {
namespace {

struct G01 {
  static constexpr const char* name = "cec2006_g01";
  static constexpr int n = 13;
  static constexpr int m = 9;
  static constexpr std::array<double, n> lower{0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  static constexpr std::array<double, n> upper{1, 1, 1, 1, 1, 1, 1, 1, 1, 100, 100, 100, 1};
  static constexpr double best_cost = -15.0;
  static constexpr std::array<double, n> best_x{1, 1, 1, 1, 1, 1, 1, 1, 1, 3, 3, 3, 1};

  // The constraints are linear, g = A x − b: A is also their Jacobian.
  static Jacobian<m, n> coefficients() {
    Jacobian<m, n> a = Jacobian<m, n>::Zero();
    const auto row = [&a](int i, std::initializer_list<std::pair<int, double>> terms) {
      for (const auto& [k, c] : terms) a(i, k - 1) = c;
    };
    row(0, {{1, 2}, {2, 2}, {10, 1}, {11, 1}});
    row(1, {{1, 2}, {3, 2}, {10, 1}, {12, 1}});
    row(2, {{2, 2}, {3, 2}, {11, 1}, {12, 1}});
    row(3, {{1, -8}, {10, 1}});
    row(4, {{2, -8}, {11, 1}});
    row(5, {{3, -8}, {12, 1}});
    row(6, {{4, -2}, {5, -1}, {10, 1}});
    row(7, {{6, -2}, {7, -1}, {11, 1}});
    row(8, {{8, -2}, {9, -1}, {12, 1}});
    return a;
  }

  static double objective(const X<n>& x) {
    const auto head = x.head<4>().array();
    return 5.0 * head.sum() - 5.0 * head.square().sum() - x.tail<9>().sum();
  }
  static void objective_gradient(const X<n>& x, X<n>& df) {
    df.head<4>() = (5.0 - 10.0 * x.head<4>().array()).matrix();
    df.tail<9>().setConstant(-1.0);
  }
  static void constraints(const X<n>& x, G<m>& g) {
    g = coefficients() * x;
    g.head<3>().array() -= 10.0;
  }
  static void jacobian(const X<n>&, Jacobian<m, n>& j) { j = coefficients(); }
};

}  // namespace

Component cec2006_g01() {
  return constrained_component<G01>(
      "CEC 2006 g01: concave quadratic, 13 variables, 9 linear constraints, f* = -15");
}

}  // namespace columba::constrained
