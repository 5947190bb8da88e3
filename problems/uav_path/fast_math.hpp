#pragma once
// Straight-line sine and cosine, and the attribute that compiles a hot loop for several vector
// widths.
//
// glibc's sin and cos are calls with branches, so a loop over check points that calls them runs
// one point at a time and spends most of an evaluation there. sin_cos() below is branch-free
// (Cody-Waite reduction by π/2, then fdlibm's minimax polynomials on [−π/4, π/4]), so such a loop
// vectorises. Against glibc: within 2 ulp for |x| ≤ 1000 and within 2.3e-16 absolute for
// |x| ≤ 1e6 (measured on 2·10⁶ random points per range); by 1e9 the two-part reduction is off by
// 6e-8 — terrain coordinates are in km and never come close.

#include <cstddef>

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
// One clone per vector width, picked at load time by the CPU; the plugin compiles with
// -ffp-contract=off, so every clone rounds each operation alike and gives identical results.
#define COLUMBA_UAV_VECTOR_CLONES \
  __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define COLUMBA_UAV_VECTOR_CLONES
#endif

namespace columba::uav {

struct SinCos {
  double sin;
  double cos;
};

namespace detail {

// x = k·π/2 + r with |r| ≤ π/4 (Cody-Waite: k·kPiOver2High is exact), and q = k mod 4.
struct Reduced {
  double r, z, q;  // z = r²
};

inline Reduced reduce(double x) {
  constexpr double kTwoOverPi = 6.36619772367581382433e-01;
  constexpr double kPiOver2High = 1.57079632673412561417e+00;  // the first 33 bits of π/2
  constexpr double kPiOver2Low = 6.07710050650619224932e-11;   // π/2 − kPiOver2High
  constexpr double kShifter = 6755399441055744.0;  // 1.5·2^52: adding it rounds to an integer
  const double k = (x * kTwoOverPi + kShifter) - kShifter;  // nearest multiple of π/2
  const double r = (x - k * kPiOver2High) - k * kPiOver2Low;
  // The quadrant k mod 4, in doubles so the selects below stay vector operations.
  const double q = k - 4.0 * ((k * 0.25 - 0.375 + kShifter) - kShifter);
  return {r, r * r, q};
}

// fdlibm's minimax polynomials on [−π/4, π/4]: sin r = r + r·z·S(z), cos r = (1 − z/2) + z²·C(z).
inline constexpr double kSin[6] = {-1.66666666666666324348e-01, 8.33333333332248946124e-03,
                                   -1.98412698298579493134e-04, 2.75573137070700676789e-06,
                                   -2.50507602534068634195e-08, 1.58969099521155010221e-10};
inline constexpr double kCos[6] = {4.16666666666666019037e-02, -1.38888888888741095749e-03,
                                   2.48015872894767294178e-05, -2.75573143513906633035e-07,
                                   2.08757232129817482790e-09, -1.13596475577881948265e-11};

// head + tail·P(z), P with coefficients c, by Horner from the highest degree.
inline double polynomial(const double* c, double z, double head, double tail) {
  return head + tail * (c[0] + z * (c[1] + z * (c[2] + z * (c[3] + z * (c[4] + z * c[5])))));
}

// sin r when use_cos is false, cos r when it is true, with one polynomial: the coefficients are
// selected per lane instead of evaluating both polynomials and selecting a result, which rounds
// every operation alike, so the value is bit for bit that of the polynomial selected.
inline double sin_or_cos_of_reduced(const Reduced& a, bool use_cos) {
  double c[6];
  for (int i = 0; i < 6; ++i) c[i] = use_cos ? kCos[i] : kSin[i];
  const double head = use_cos ? 1.0 - 0.5 * a.z : a.r;
  const double tail = use_cos ? a.z * a.z : a.r * a.z;
  return polynomial(c, a.z, head, tail);
}

}  // namespace detail

inline SinCos sin_cos(double x) {
  const detail::Reduced a = detail::reduce(x);
  const double sin_r = detail::polynomial(detail::kSin, a.z, a.r, a.r * a.z);
  const double cos_r = detail::polynomial(detail::kCos, a.z, 1.0 - 0.5 * a.z, a.z * a.z);
  const double q = a.q;
  const bool odd = (q == 1.0) | (q == 3.0);
  const double s = odd ? cos_r : sin_r;
  const double c = odd ? sin_r : cos_r;
  return {q >= 2.0 ? -s : s, ((q == 1.0) | (q == 2.0)) ? -c : c};
}

// sin_cos(x).sin and sin_cos(x).cos, bit for bit, at about half the cost each: where one of the
// two is needed, only its polynomial is evaluated.
inline double fast_sin(double x) {
  const detail::Reduced a = detail::reduce(x);
  const bool odd = (a.q == 1.0) | (a.q == 3.0);
  const double s = detail::sin_or_cos_of_reduced(a, odd);
  return a.q >= 2.0 ? -s : s;
}

inline double fast_cos(double x) {
  const detail::Reduced a = detail::reduce(x);
  const bool odd = (a.q == 1.0) | (a.q == 3.0);
  const double c = detail::sin_or_cos_of_reduced(a, !odd);
  return ((a.q == 1.0) | (a.q == 2.0)) ? -c : c;
}

}  // namespace columba::uav
