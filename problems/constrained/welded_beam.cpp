// Welded beam design (Ragsdell & Phillips 1976), in the formulation of Coello Coello (2000) and
// Deb (1991) with seven constraints and the standard constants: a beam of thickness t and width
// b is welded to a wall with a weld of size h over a length l, and carries a load P at its tip,
// a distance L from the wall. Minimise the cost of weld and bar stock,
//
//   f = 1.10471 h² l + 0.04811 t b (14 + l)
//   g1 = τ / τ_max − 1           (shear stress in the weld)
//   g2 = σ / σ_max − 1           (bending stress in the beam), σ = 6 P L / (b t²)
//   g3 = h − b                   (the weld no thicker than the beam)
//   g4 = 0.10471 h² + 0.04811 t b (14 + l) − 5
//   g5 = 0.125 − h               (minimum weld size)
//   g6 = δ / δ_max − 1           (tip deflection), δ = 4 P L³ / (E t³ b)
//   g7 = 1 − P_c / P             (buckling load), P_c = 4.013 E sqrt(t² b⁶ / 36) / L²
//                                                       · (1 − t / (2L) sqrt(E / (4G)))
//   τ = sqrt(τ'² + 2 τ' τ'' l / (2R) + τ''²),  τ' = P / (√2 h l),  τ'' = M R / J,
//   M = P (L + l / 2),  R = sqrt(l² / 4 + ((h + t) / 2)²),  J = 2 √2 h l (l² / 12 + ((h + t) / 2)²)
//
// with P = 6000 lb, L = 14 in, E = 30e6 psi, G = 12e6 psi, τ_max = 13600 psi, σ_max = 30000 psi,
// δ_max = 0.25 in, on 0.1 <= h, b <= 2 and 0.1 <= l, t <= 10; x = (h, l, t, b). The literature
// writes g1, g2, g6 and g7 in psi, inches and pounds (τ − τ_max, P − P_c, ...); here they are
// relative to their limits, the same feasible set, so that one absolute tolerance means the same
// on all of them. Best known f* = 1.724852 with g1, g2, g3 and g7 active; we solved that active
// set to double precision: x* = (0.20572963978607947, 3.4704886656280025, 9.036623910357633,
// 0.20572963978607947), f(x*) = 1.7248523086. (The x* usually printed, (0.205730, 3.470489,
// 9.036624, 0.205730), is feasible, its rounding moving it off g1, g2 and g7 by up to 5e-6,
// and costs 1.7248557.)

#include <algorithm>
#include <cmath>
#include <numbers>

#include "components.hpp"
#include "constrained_problem.hpp"

namespace columba::constrained {
namespace {

constexpr double kLoad = 6000.0;        // P, lb
constexpr double kLength = 14.0;        // L, in
constexpr double kYoung = 30e6;         // E, psi
constexpr double kShearModulus = 12e6;  // G, psi
constexpr double kMaxShear = 13600.0;   // τ_max, psi
constexpr double kMaxBending = 30000.0;
constexpr double kMaxDeflection = 0.25;
// The stresses divide by h, l, t and b; a local method probing below this (the bounds start at
// 0.1) sees the beam at this size, so nothing divides by zero.
constexpr double kMinimumSize = 1e-3;

// A value with its gradient over (h, l, t, b): the stress formulas below are written once and
// evaluated in double for g and in Dual for its Jacobian.
struct Dual {
  double v;
  Eigen::Vector4d d = Eigen::Vector4d::Zero();
  Dual(double value) : v(value) {}  // NOLINT: constants mix freely into the formulas
  Dual(double value, const Eigen::Vector4d& gradient) : v(value), d(gradient) {}
};
Dual operator+(const Dual& a, const Dual& b) { return {a.v + b.v, a.d + b.d}; }
Dual operator-(const Dual& a, const Dual& b) { return {a.v - b.v, a.d - b.d}; }
Dual operator*(const Dual& a, const Dual& b) { return {a.v * b.v, a.d * b.v + b.d * a.v}; }
Dual operator/(const Dual& a, const Dual& b) {
  return {a.v / b.v, (a.d * b.v - b.d * a.v) / (b.v * b.v)};
}
Dual sqrt(const Dual& a) {
  const double root = std::sqrt(a.v);
  return {root, a.d / (2.0 * root)};
}

template <class T>
struct Beam {
  T h, l, t, b;
};

template <class T>
T shear_stress(const Beam<T>& x) {
  using std::sqrt;
  const T primary = kLoad / (std::numbers::sqrt2 * x.h * x.l);
  const T moment = kLoad * (kLength + x.l / 2.0);
  const T half_width = (x.h + x.t) / 2.0;
  const T radius = sqrt(x.l * x.l / 4.0 + half_width * half_width);
  const T polar =
      2.0 * (std::numbers::sqrt2 * x.h * x.l * (x.l * x.l / 12.0 + half_width * half_width));
  const T secondary = moment * radius / polar;
  return sqrt(primary * primary + 2.0 * primary * secondary * x.l / (2.0 * radius) +
              secondary * secondary);
}

template <class T>
T bending_stress(const Beam<T>& x) {
  return 6.0 * kLoad * kLength / (x.b * x.t * x.t);
}

template <class T>
T deflection(const Beam<T>& x) {
  return 4.0 * kLoad * kLength * kLength * kLength / (kYoung * x.t * x.t * x.t * x.b);
}

template <class T>
T buckling_load(const Beam<T>& x) {
  using std::sqrt;
  const T b3 = x.b * x.b * x.b;
  return 4.013 * kYoung * sqrt(x.t * x.t * b3 * b3 / 36.0) / (kLength * kLength) *
         (1.0 - x.t / (2.0 * kLength) * std::sqrt(kYoung / (4.0 * kShearModulus)));
}

template <class T>
void beam_constraints(const Beam<T>& x, T* g) {
  g[0] = shear_stress(x) / kMaxShear - 1.0;
  g[1] = bending_stress(x) / kMaxBending - 1.0;
  g[2] = x.h - x.b;
  g[3] = 0.10471 * x.h * x.h + 0.04811 * x.t * x.b * (14.0 + x.l) - 5.0;
  g[4] = 0.125 - x.h;
  g[5] = deflection(x) / kMaxDeflection - 1.0;
  g[6] = 1.0 - buckling_load(x) / kLoad;
}

struct WeldedBeam {
  static constexpr const char* name = "welded_beam";
  static constexpr int n = 4;
  static constexpr int m = 7;
  static constexpr std::array<double, n> lower{0.1, 0.1, 0.1, 0.1};
  static constexpr std::array<double, n> upper{2, 10, 10, 2};
  static constexpr double best_cost = 1.7248523086;
  static constexpr std::array<double, n> best_x{0.20572963978607947, 3.4704886656280025,
                                                9.036623910357633, 0.20572963978607947};

  static double size(double value) { return std::max(value, kMinimumSize); }
  static Beam<double> beam(const X<n>& x) {
    return {size(x(0)), size(x(1)), size(x(2)), size(x(3))};
  }
  // Below the minimum size a variable is held there, so its column of the Jacobian is 0.
  static Beam<Dual> dual_beam(const X<n>& x) {
    const auto seed = [&x](int i) {
      const Eigen::Vector4d unit = Eigen::Vector4d::Unit(i);
      return x(i) >= kMinimumSize ? Dual(x(i), unit) : Dual(kMinimumSize);
    };
    return {seed(0), seed(1), seed(2), seed(3)};
  }

  static double objective(const X<n>& x) {
    return 1.10471 * x(0) * x(0) * x(1) + 0.04811 * x(2) * x(3) * (14.0 + x(1));
  }
  static void objective_gradient(const X<n>& x, X<n>& df) {
    df << 2.0 * 1.10471 * x(0) * x(1), 1.10471 * x(0) * x(0) + 0.04811 * x(2) * x(3),
        0.04811 * x(3) * (14.0 + x(1)), 0.04811 * x(2) * (14.0 + x(1));
  }
  static void constraints(const X<n>& x, G<m>& g) { beam_constraints(beam(x), g.data()); }
  static void jacobian(const X<n>& x, Jacobian<m, n>& j) {
    std::array<Dual, m> g{0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    beam_constraints(dual_beam(x), g.data());
    for (int i = 0; i < m; ++i) j.row(i) = g[i].d.transpose();
  }
  static void describe(const X<n>& x, nlohmann::json& report) {
    const Beam<double> b = beam(x);
    report["shear_stress_psi"] = shear_stress(b);
    report["bending_stress_psi"] = bending_stress(b);
    report["deflection_in"] = deflection(b);
    report["buckling_load_lb"] = buckling_load(b);
  }
};

}  // namespace

Component welded_beam() {
  return constrained_component<WeldedBeam>(
      "Welded beam design (Coello Coello 2000), 4 variables, 7 constraints, f* = 1.724852");
}

}  // namespace columba::constrained
