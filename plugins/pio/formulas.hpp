#pragma once
// The pure formulas of the pigeon-inspired solvers (docs/spec.md §1.2-1.4), free of any swarm state
// so the tests can check each one against values worked out by hand. Every function is
// deterministic; the ones that need randomness take the draw as a callable, so a test can script
// it.

#include <cstdint>
#include <functional>
#include <string>

#include "columba/types.hpp"

namespace columba::pio {

// --- Map-and-compass factor ---

// τ(t) = −10 + 20·t/Nc1 (Eq. 19): runs from just above −10 at t = 1 to 10 at t = Nc1.
double adaptive_tau(std::int64_t t, std::int64_t nc1);
// R(τ) = 1/(a + b·e^(−τ)) (Eq. 18): ≈5e-7 at t = 1, 1/(a + b) at t = Nc1/2, ≈1/a at t = Nc1.
double adaptive_r(std::int64_t t, std::int64_t nc1, double a, double b);

// ε(t) = 1 − q·t/Nc1 (Eq. 12), the quantum expansion-contraction coefficient.
double expansion_contraction(std::int64_t t, std::int64_t nc1, double q);

// --- Chaotic initialisation (Eq. 16-17) ---

// One step of the logistic map, u ↦ μ·u·(1 − u).
inline double logistic(double u, double mu) { return mu * u * (1.0 - u); }

// True when u lies within 1e-3 of 0, 0.25, 0.5, 0.75 or 1: the fixed points of the map at μ = 4
// (0, 0.75) and their pre-images (0.25 → 0.75, 0.5 → 1 → 0), from which the orbit is not chaotic.
bool near_fixed_point(double u);

// u_1: each component drawn from `draw` (U(0,1)) until it is clear of the fixed points. Redrawing a
// component on its own gives the same distribution as redrawing the whole vector while any
// component is near one (the components are independent), without an acceptance rate of
// 0.992^D that stalls the whole-vector form in high dimension.
Vector chaotic_seed(Eigen::Index dimension, const std::function<double()>& draw);

// The D x count matrix whose column n is u_{n+1} = μ·u_n·(1 − u_n), column 0 being u_1.
Population logistic_sequence(const Vector& u1, Eigen::Index count, double mu);

// --- Landmark population schedules ---

// ceil(x), forgiving the last bits of rounding: w·N_p is a product of decimals (0.7·10 is
// 7.000000000000001 in binary), and the schedule must not step up a pigeon because of it.
std::int64_t ceil_product(double x);

// Eq. (13): N_p(t) = ceil(N_p(t−1)/2), never below 1.
std::int64_t halving_population(std::int64_t previous);
// docs/spec.md §1.4 reading of Eq. (20): N_p(t) = max(N_dec, ceil(w·N_p(t−1))).
std::int64_t geometric_population(std::int64_t previous, double w, std::int64_t n_dec);
// Eq. (20) literally: the constant ceil(w·N_pmax − N_dec).
std::int64_t paper_population(std::int64_t n_max, double w, std::int64_t n_dec);

// --- Adaptive compression (Eq. 21) ---

// ω = s + (1 − s)·cos(t_L·π/L), t_L = t − Nc1 in 1..L, L = Nc2 − Nc1 (the "phase" clock).
double compression_phase(std::int64_t t, std::int64_t nc1, std::int64_t nc2, double s);
// ω = s + (1 − s)·cos(t·π/Nc2) with the global t (the paper's literal "global" clock).
double compression_global(std::int64_t t, std::int64_t nc2, double s);

// --- Landmark centre (Eq. 14) ---

enum class CenterForm {
  weighted_mean,  // Xc = Σ X_i·F_i / Σ F_i (docs/spec.md default)
  paper,          // Xc = Σ X_i·F_i / (N_p·Σ F_i), Eq. (14) as printed
};

// The weights F_i = 1/(g_i + eps), eps = DBL_EPSILON, with g_i = f_i when every cost is ≥ 0 and
// g_i = f_i − 2·f_min otherwise (f_min < 0 the lowest cost), so the best weighs 1/|f_min| and no
// weight is negative or infinite (docs/spec.md §1.2). A cost of +inf weighs 0.
Vector landmark_weights(const Vector& costs);

// The centre of the columns of `positions` weighted by landmark_weights(costs). When every cost is
// +inf (no weight at all) the centre is the plain mean, the limit of equal weights.
Vector landmark_center(const Population& positions, const Vector& costs, CenterForm form);

}  // namespace columba::pio
