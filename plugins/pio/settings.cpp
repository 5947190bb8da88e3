#include "settings.hpp"

#include <optional>
#include <sstream>

#include "columba/choice_names.hpp"
#include "columba/error.hpp"

namespace columba::pio {

namespace {

Range open_unit() { return Range::open(0.0, 1.0); }

// Each choice's names, used by its declaration and by describe().
const ChoiceNames<CenterForm>& centres() {
  static const ChoiceNames<CenterForm> names{{"weighted_mean", CenterForm::weighted_mean},
                                             {"paper", CenterForm::paper}};
  return names;
}
const ChoiceNames<SignDraw>& sign_draws() {
  static const ChoiceNames<SignDraw> names{{"independent", SignDraw::independent},
                                           {"paper", SignDraw::paper}};
  return names;
}
const ChoiceNames<Init>& inits() {
  static const ChoiceNames<Init> names{{"chaotic", Init::chaotic}, {"uniform", Init::uniform}};
  return names;
}
const ChoiceNames<LandmarkRule>& landmarks() {
  static const ChoiceNames<LandmarkRule> names{{"adaptive", LandmarkRule::adaptive},
                                               {"halving", LandmarkRule::halving}};
  return names;
}
const ChoiceNames<PopulationSchedule>& schedules() {
  static const ChoiceNames<PopulationSchedule> names{{"geometric", PopulationSchedule::geometric},
                                                     {"paper", PopulationSchedule::paper}};
  return names;
}
const ChoiceNames<CompressionClock>& clocks() {
  static const ChoiceNames<CompressionClock> names{{"phase", CompressionClock::phase},
                                                   {"global", CompressionClock::global}};
  return names;
}

}  // namespace

OptionSet& declare_common(OptionSet& set) {
  set.integer("population", 150, 2, 1e6, "swarm size N (Table 1: 150)")
      .integer("Nc1", 150, 1, 1e7, "last map-and-compass iteration Nc1 (Table 1: 150)")
      .integer("Nc2", 200, 2, 1e7,
               "last iteration Nc2 > Nc1; the landmark phase runs Nc1+1..Nc2 (Table 1: 200)")
      .real("R", 0.2, open_unit(), "constant map-and-compass factor in e^(-R t)")
      .choice("landmark_center", CenterForm::weighted_mean, centres(),
              "landmark centre: weighted_mean = sum X F / sum F; paper = Eq. (14) with its extra "
              "1/N_p, which drags the centre to the origin");
  return declare_constraint_handling(set);
}

OptionSet& declare_quantum(OptionSet& set) {
  return set.real("q", 0.5, 0.0, 1.0, "epsilon(t) = 1 - q t / Nc1 (Eq. 12; Table 1: 0.5)")
      .choice("sign_draw", SignDraw::independent, sign_draws(),
              "sign of the quantum step: independent fair draw, or paper = from phi > 0.5 (Eq. 9)");
}

OptionSet& declare_adaptive(OptionSet& set) {
  return set
      .choice("init", Init::chaotic, inits(),
              "initial population: chaotic = logistic map (Eq. 16-17); uniform = U(bounds)")
      .integer("chaotic_pool", 1, 1, 1000,
               "k: generate k N chaotic vectors and keep the N best (all k N are evaluated)")
      .real("mu", 4.0, Range::left_open(0.0, 4.0), "logistic map parameter mu (Eq. 16)")
      .boolean("adaptive_r", true,
               "R(t) = 1/(a + b e^-tau), tau = -10 + 20 t/Nc1 (Eq. 18-19); false: constant R")
      .real("a", 1.0, Range::above(0.0), "a of Eq. (18); R tends to 1/a")
      .real("b", 100.0, 0.0, std::nullopt, "b of Eq. (18): how late R rises")
      .choice("landmark", LandmarkRule::adaptive, landmarks(),
              "adaptive = gradual decrease + compression omega (Eq. 20-22); halving = PIO's "
              "N_p/2 (Eq. 13, 15)")
      .choice("population_schedule", PopulationSchedule::geometric, schedules(),
              "adaptive landmark population: geometric = max(N_dec, ceil(w N_p)); paper = the "
              "constant w N - N_dec of Eq. (20)")
      .choice("compression_clock", CompressionClock::phase, clocks(),
              "omega = s + (1-s) cos(pi x): phase = x = (t-Nc1)/(Nc2-Nc1), omega 1 -> 2s-1; "
              "global = x = t/Nc2 (Eq. 21 literally)")
      .real("w", 0.8, 0.0, 1.0, "population decrease factor w (Eq. 20; Table 1: 0.8)")
      .real("s", 0.5, open_unit(), "compression floor s in (0, 1) (Eq. 21; Table 1: 0.5)")
      .integer("N_dec", 10, 1, 1e6, "smallest landmark population N_dec (Eq. 20), <= N");
}

void read_common(const Options& options, Settings& settings) {
  settings.population = options.integer("population");
  settings.nc1 = options.integer("Nc1");
  settings.nc2 = options.integer("Nc2");
  settings.r = options.real("R");
  settings.center = options.choice<CenterForm>("landmark_center");
  settings.constraints = FeasibilityRule(options);
}

void read_quantum(const Options& options, Settings& settings) {
  settings.q = options.real("q");
  settings.sign = options.choice<SignDraw>("sign_draw");
}

void read_adaptive(const Options& options, Settings& settings) {
  settings.init = options.choice<Init>("init");
  settings.chaotic_pool = options.integer("chaotic_pool");
  settings.mu = options.real("mu");
  settings.adaptive_r = options.boolean("adaptive_r");
  settings.a = options.real("a");
  settings.b = options.real("b");
  settings.landmark = options.choice<LandmarkRule>("landmark");
  settings.schedule = options.choice<PopulationSchedule>("population_schedule");
  settings.clock = options.choice<CompressionClock>("compression_clock");
  settings.w = options.real("w");
  settings.s = options.real("s");
  settings.n_dec = options.integer("N_dec");
}

void validate(const Settings& settings, const std::string& solver) {
  const std::string who = "solver '" + solver + "': ";
  if (settings.nc2 <= settings.nc1)
    throw usage_error(who + "Nc2 (" + std::to_string(settings.nc2) +
                      ") must be greater than Nc1 (" + std::to_string(settings.nc1) +
                      "): Nc2 is the last iteration and the landmark phase runs Nc1+1..Nc2");
  if (settings.landmark != LandmarkRule::adaptive) return;
  if (settings.n_dec > settings.population)
    throw usage_error(who + "N_dec (" + std::to_string(settings.n_dec) +
                      ") must not exceed the population N (" + std::to_string(settings.population) +
                      ")");
  if (settings.schedule == PopulationSchedule::paper &&
      paper_population(settings.population, settings.w, settings.n_dec) < 1)
    throw usage_error(who + "population_schedule = paper keeps w*N - N_dec pigeons, and w = " +
                      std::to_string(settings.w) + ", N = " + std::to_string(settings.population) +
                      ", N_dec = " + std::to_string(settings.n_dec) +
                      " leave none; raise w or N, or lower N_dec");
}

std::string describe(const Settings& settings, Variant variant) {
  std::ostringstream out;
  out << "N = " << settings.population << ", Nc1 = " << settings.nc1 << ", Nc2 = " << settings.nc2;
  if (variant == Variant::aoqpio && settings.adaptive_r)
    out << ", R = adaptive (a = " << settings.a << ", b = " << settings.b << ")";
  else
    out << ", R = " << settings.r;
  if (variant != Variant::pio)
    out << ", q = " << settings.q << ", sign_draw = " << name_of(sign_draws(), settings.sign);
  if (variant == Variant::aoqpio) {
    out << ", init = " << name_of(inits(), settings.init);
    if (settings.init == Init::chaotic)
      out << " (mu = " << settings.mu << ", pool " << settings.chaotic_pool << ")";
    out << ", landmark = " << name_of(landmarks(), settings.landmark);
    if (settings.landmark == LandmarkRule::adaptive)
      out << " (" << name_of(schedules(), settings.schedule) << " schedule, w = " << settings.w
          << ", N_dec = " << settings.n_dec << ", s = " << settings.s << ", "
          << name_of(clocks(), settings.clock) << " clock)";
  }
  out << ", landmark_center = " << name_of(centres(), settings.center);
  if (settings.constraints.handling() != ConstraintHandling::penalty)
    out << ", " << settings.constraints.describe();
  return out.str();
}

}  // namespace columba::pio
