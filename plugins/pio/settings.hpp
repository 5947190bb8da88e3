#pragma once
// The settings of the pigeon-inspired solvers and the options that set them (docs/spec.md
// §1.2-1.4).
//
// One Settings struct serves PIO, QPIO and AOQPIO. Each solver declares only the options that mean
// something for it; the others keep the values below, which are the PIO/QPIO behaviour (uniform
// start, constant R, halving landmark). AOQPIO therefore turns into QPIO, bit for bit, when its
// three changes are switched off (init = uniform, adaptive_r = false, landmark = halving).

#include <cstdint>
#include <string>

#include "columba/feasibility.hpp"
#include "columba/options.hpp"
#include "formulas.hpp"

namespace columba::pio {

enum class Init { uniform, chaotic };
enum class LandmarkRule { halving, adaptive };
enum class PopulationSchedule { geometric, paper };
enum class CompressionClock { phase, global };
enum class SignDraw { independent, paper };

struct Settings {
  // Shared by all three (paper Table 1).
  std::int64_t population = 150;  // N
  std::int64_t nc1 = 150;         // last map-and-compass iteration
  std::int64_t nc2 = 200;         // last iteration; the landmark phase runs Nc1+1..Nc2
  double r = 0.2;                 // constant map-and-compass factor R
  CenterForm center = CenterForm::weighted_mean;
  FeasibilityRule constraints;  // penalty: the problem's cost, as in the paper

  // Quantum map and compass (QPIO, AOQPIO).
  double q = 0.5;
  SignDraw sign = SignDraw::independent;

  // AOQPIO's three changes.
  Init init = Init::uniform;
  std::int64_t chaotic_pool = 1;  // k: k·N chaotic vectors, the N best kept
  double mu = 4.0;
  bool adaptive_r = false;
  double a = 1.0;
  double b = 100.0;
  LandmarkRule landmark = LandmarkRule::halving;
  PopulationSchedule schedule = PopulationSchedule::geometric;
  CompressionClock clock = CompressionClock::phase;
  double w = 0.8;
  double s = 0.5;
  std::int64_t n_dec = 10;
};

// The option groups, each declared once. PIO = common; QPIO = common + quantum;
// AOQPIO = common + quantum + adaptive.
OptionSet& declare_common(OptionSet& set);
OptionSet& declare_quantum(OptionSet& set);
OptionSet& declare_adaptive(OptionSet& set);

// Read the same groups back; each leaves the fields of the other groups untouched.
void read_common(const Options& options, Settings& settings);
void read_quantum(const Options& options, Settings& settings);
void read_adaptive(const Options& options, Settings& settings);

// Throws a usage error naming `solver` and the offending options when they cannot go together
// (Nc2 <= Nc1, N_dec > N, a literal Eq. (20) population below 1).
void validate(const Settings& settings, const std::string& solver);

enum class Variant { pio, qpio, aoqpio };

// "N = 150, Nc1 = 150, Nc2 = 200, R = 0.2, ..." for Solver::extra_info(): the settings the
// variant declares, nothing else.
std::string describe(const Settings& settings, Variant variant);

}  // namespace columba::pio
