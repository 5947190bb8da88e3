#pragma once
// Elementary functions written to vectorise: straight-line IEEE arithmetic with selects and no
// branches, calls or tables, so a loop that calls them over an array compiles to vector code with
// the baseline x86-64 instruction set, where a call to libm's log or sin stops the vectoriser.
// Being plain arithmetic they also give the same bits on every machine (libm picks code paths by
// CPU). They serve the swarms' random moves and Box-Muller, whose arguments are in known ranges.
//
// GCC keeps a select whose comparison might raise a floating-point exception as a branch unless
// told that nothing reads the exception flags: compile the calling loops with -fno-trapping-math
// (values are unchanged) for them to vectorise, as the swarms and the random engine do.
//
// Accuracy (checked against libm in tests/framework/vector_math_test.cpp): log_positive within
// 1 ulp, sin_cos_turn within 2e-16 absolute. The polynomials are fdlibm's (e_log.c, k_sin.c,
// k_cos.c), whose published error bounds these figures reflect.

#include <bit>
#include <cstdint>

// Put before a function whose loops should also use AVX2 or AVX-512 where the CPU has them: GCC
// compiles a baseline, an AVX2 and an x86-64-v4 clone and picks one at load time. Results are the
// same bits either way as long as the compiler may not contract a·b + c into one rounding (the
// AVX2 target has no FMA; x86-64-v4 has, so every file that uses this macro must compile with
// -ffp-contract=off, as Columba's do, or its AVX-512 clone's bits differ from the baseline's) and
// the loop sums nothing in a new order (the moves are element-wise).
// Elsewhere (clang, other CPUs) it is empty.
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

// sin and cos of x in [0, π/4] (fdlibm's kernels with no tail).
inline double sin_kernel(double x) {
  constexpr double s1 = -1.66666666666666324348e-01, s2 = 8.33333333332248946124e-03,
                   s3 = -1.98412698298579493134e-04, s4 = 2.75573137070700676789e-06,
                   s5 = -2.50507602534068634195e-08, s6 = 1.58969099521155010221e-10;
  const double z = x * x, w = z * z;
  const double r = s2 + z * (s3 + z * s4) + z * w * (s5 + z * s6);
  return x + z * x * (s1 + z * r);
}

inline double cos_kernel(double x) {
  constexpr double c1 = 4.16666666666666019037e-02, c2 = -1.38888888888741095749e-03,
                   c3 = 2.48015872894767294178e-05, c4 = -2.75573143513906633035e-07,
                   c5 = 2.08757232129817482790e-09, c6 = -1.13596475577881948265e-11;
  const double z = x * x, w = z * z;
  const double r = z * (c1 + z * (c2 + z * c3)) + w * w * (c4 + z * (c5 + z * c6));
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

}  // namespace columba::math
