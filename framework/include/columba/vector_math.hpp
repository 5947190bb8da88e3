#pragma once
// Elementary functions written to vectorise: straight-line IEEE arithmetic with selects and no
// branches, calls or tables, so a loop that calls them over an array compiles to vector code with
// the baseline x86-64 instruction set, where a call to libm's log or sin stops the vectoriser.
// Being plain arithmetic they also give the same bits on every machine (libm picks code paths by
// CPU). They serve the swarms' random moves and Box-Muller (log_positive, sin_cos_turn), whose
// arguments are in known ranges, and the UAV terrain's check-point loops (sin_cos, fast_sin,
// fast_cos), whose arguments are moderate reals.
//
// GCC keeps a select whose comparison might raise a floating-point exception as a branch unless
// told that nothing reads the exception flags: compile the calling loops with -fno-trapping-math
// (values are unchanged) for them to vectorise, as the swarms and the random engine do.
//
// Accuracy (checked in tests/framework/vector_math_test.cpp): log_positive within 1 ulp of libm,
// sin_cos_turn within 2.5e-16 absolute of long double; sin_cos within 2 ulp of glibc for
// |x| <= 1000 and within 2.3e-16 absolute for |x| <= 1e6 (by 1e9 its two-part reduction is off
// by 6e-8). The polynomials are fdlibm's (e_log.c, k_sin.c, k_cos.c), whose published error
// bounds these figures reflect.
//
// sin_cos_turn and sin_cos share fdlibm's coefficients but not their order of evaluation
// (sin_cos_turn keeps k_sin.c's and k_cos.c's, sin_cos runs Horner from the highest degree), so
// their values may differ in the last bit: each is the one that the results built on it (every
// swarm's draws, every UAV cost) are reproduced to the bit with.

#include <bit>
#include <cstdint>

// Put before a function whose loops should also use AVX2 or AVX-512 where the CPU has them: GCC
// compiles a baseline, an AVX2 and an x86-64-v4 clone and picks one at load time. Results are the
// same bits either way as long as the compiler may not contract a·b + c into one rounding (the
// AVX2 target has no FMA; x86-64-v4 has, so every file that uses this macro must compile with
// -ffp-contract=off, as Columba's do, or its AVX-512 clone's bits differ from the baseline's) and
// the loop sums nothing in a new order (GCC reorders a sum only under -ffast-math, which no
// Columba target uses; the swarms' moves and the UAV's check-point loops are element-wise).
// The AVX2 clone is AVX2 without FMA rather than x86-64-v3 so that it gives the baseline's bits
// even in a file compiled with contraction. Elsewhere (clang, other CPUs, non-ELF targets, which
// lack the load-time dispatch) it is empty.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__ELF__)
#define COLUMBA_VECTOR_CLONES __attribute__((target_clones("arch=x86-64-v4", "avx2", "default")))
#else
#define COLUMBA_VECTOR_CLONES
#endif

namespace columba::math {

// ln(x) for a positive, finite, normal x (not 0, a subnormal, inf or NaN: the caller's range).
//
// x = 2^k·m with m in [√2/2, √2); ln(m) = 2·atanh(s), s = (m − 1)/(m + 1), by fdlibm's rational
// approximation; ln(x) = k·ln2 + ln(m), with ln2 split in two so that k·ln2_hi is exact.
inline double log_positive(double x) {
  constexpr double ln2_hi = 6.93147180369123816490e-01, ln2_lo = 1.90821492927058770002e-10;
  constexpr double lg1 = 6.666666666666735130e-01, lg2 = 3.999999999940941908e-01,
                   lg3 = 2.857142874366239149e-01, lg4 = 2.222219843214978396e-01,
                   lg5 = 1.818357216161805012e-01, lg6 = 1.531383769920937332e-01,
                   lg7 = 1.479819860511658591e-01;
  const auto bits = std::bit_cast<std::uint64_t>(x);
  // The exponent field as a double, by the 2^52 trick (no integer-to-double conversion).
  const double field =
      std::bit_cast<double>((bits >> 52) | 0x4330000000000000ULL) - 4503599627370496.0;
  const double mantissa =
      std::bit_cast<double>((bits & 0x000fffffffffffffULL) | 0x3ff0000000000000ULL);  // in [1, 2)
  const bool above = mantissa > 1.4142135623730951;
  const double m = above ? 0.5 * mantissa : mantissa;
  const double k = field - 1023.0 + (above ? 1.0 : 0.0);
  const double f = m - 1.0;  // exact: m is within a factor 2 of 1
  const double hfsq = 0.5 * f * f;
  const double s = f / (2.0 + f);
  const double z = s * s, w = z * z;
  const double r = z * (lg1 + w * (lg3 + w * (lg5 + w * lg7))) + w * (lg2 + w * (lg4 + w * lg6));
  return k * ln2_hi - ((hfsq - (s * (hfsq + r) + k * ln2_lo)) - f);
}

namespace detail {

// fdlibm's minimax coefficients on [−π/4, π/4]: sin r = r + r·z·S(z), cos r = 1 − z/2 + z²·C(z),
// z = r², S and C of degree 5 with these coefficients from the constant term up.
inline constexpr double kSin[6] = {-1.66666666666666324348e-01, 8.33333333332248946124e-03,
                                   -1.98412698298579493134e-04, 2.75573137070700676789e-06,
                                   -2.50507602534068634195e-08, 1.58969099521155010221e-10};
inline constexpr double kCos[6] = {4.16666666666666019037e-02, -1.38888888888741095749e-03,
                                   2.48015872894767294178e-05, -2.75573143513906633035e-07,
                                   2.08757232129817482790e-09, -1.13596475577881948265e-11};

// sin and cos of x in [0, π/4] in fdlibm's order of evaluation (k_sin.c, k_cos.c with no tail).
inline double sin_kernel(double x) {
  const double z = x * x, w = z * z;
  const double r = kSin[1] + z * (kSin[2] + z * kSin[3]) + z * w * (kSin[4] + z * kSin[5]);
  return x + z * x * (kSin[0] + z * r);
}

inline double cos_kernel(double x) {
  const double z = x * x, w = z * z;
  const double r =
      z * (kCos[0] + z * (kCos[1] + z * kCos[2])) + w * w * (kCos[3] + z * (kCos[4] + z * kCos[5]));
  const double hz = 0.5 * z, one_minus = 1.0 - hz;
  return one_minus + (((1.0 - one_minus) - hz) + z * r);
}

}  // namespace detail

// floor(x) for x in [0, 2^51), without a call: adding and removing 2^52 rounds x to the nearest
// integer; one less when that rounded up.
inline double floor_small(double x) {
  const double rounded = (x + 4503599627370496.0) - 4503599627370496.0;
  return rounded > x ? rounded - 1.0 : rounded;
}

// sin(2π·u) and cos(2π·u) for u in [0, 1): the angle of Box-Muller, which comes as a fraction of
// a turn, so the reduction is exact. 8u splits into its octant o and the fraction f within it
// (both exact); in an even octant the angle past the octant's start is f·π/4, in an odd one the
// angle before the next octant is (1 − f)·π/4, each in [0, π/4] where the kernels hold; the
// quadrant then swaps and signs the pair.
inline void sin_cos_turn(double u, double& sine, double& cosine) {
  constexpr double quarter_pi = 0.78539816339744830962;
  const double t = 8.0 * u;
  const double octant = floor_small(t);
  const double f = t - octant;
  const double quadrant = floor_small(0.5 * octant);
  const bool odd = 0.5 * octant != quadrant;
  const double phi = (odd ? 1.0 - f : f) * quarter_pi;
  const double s = detail::sin_kernel(phi), c = detail::cos_kernel(phi);
  // The angle within its quadrant: α = φ in an even octant, π/2 − φ in an odd one.
  const double sin_alpha = odd ? c : s, cos_alpha = odd ? s : c;
  const bool swap = quadrant == 1.0 || quadrant == 3.0;
  const double a = swap ? cos_alpha : sin_alpha, b = swap ? sin_alpha : cos_alpha;
  sine = quadrant < 2.0 ? a : -a;                          // quadrants 0 1 2 3: + + - -
  cosine = (quadrant == 0.0 || quadrant == 3.0) ? b : -b;  //                   + - - +
}

// --- sin and cos of a moderate real ---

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

// sin x and cos x for |x| up to about 1e6 (see the accuracy above): Cody-Waite reduction by π/2,
// then the two polynomials on [−π/4, π/4], swapped and signed by the quadrant.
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

}  // namespace columba::math
