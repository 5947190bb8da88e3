#include "algorithms.hpp"

#include <pagmo/algorithms/bee_colony.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/compass_search.hpp>
#include <pagmo/algorithms/de.hpp>
#include <pagmo/algorithms/de1220.hpp>
#include <pagmo/algorithms/gaco.hpp>
#include <pagmo/algorithms/ihs.hpp>
#include <pagmo/algorithms/pso.hpp>
#include <pagmo/algorithms/pso_gen.hpp>
#include <pagmo/algorithms/sade.hpp>
#include <pagmo/algorithms/sea.hpp>
#include <pagmo/algorithms/sga.hpp>
#include <pagmo/algorithms/simulated_annealing.hpp>
#include <pagmo/algorithms/xnes.hpp>
#include <sstream>

#include "columba/error.hpp"

namespace columba::pagmo {

namespace {

namespace pg = ::pagmo;

unsigned u(const Options& o, const char* name) { return static_cast<unsigned>(o.integer(name)); }

// --- Parameters several algorithms share, in pagmo's words ---
void tolerances(OptionSet& set) {
  set.real("ftol", 1e-6, Range::at_least(0.0),
           "stop when the population's fitness spread falls below this")
      .real("xtol", 1e-6, Range::at_least(0.0),
            "stop when the population's spread in the decision space falls below this");
}

void learning_rate(OptionSet& set, const char* name, const char* doc) {
  set.real(name, -1.0, Range::closed(-1.0, 1.0),
           std::string(doc) + "; -1: pagmo's automatic value");
}

void swarm(OptionSet& set) {
  set.real("omega", 0.7298, Range::closed(0.0, 1.0), "particles' inertia or constriction factor")
      .real("eta1", 2.05, Range::closed(0.0, 4.0), "social component")
      .real("eta2", 2.05, Range::closed(0.0, 4.0), "cognitive component")
      .real("max_vel", 0.5, Range::left_open(0.0, 1.0),
            "maximum particle velocity, as a fraction of the box's width")
      .integer("variant", 5, 1, 6, "pagmo's PSO variant (5: canonical with constriction)")
      .integer("neighb_type", 2, 1, 4,
               "swarm topology: 1 gbest, 2 lbest (ring), 3 von Neumann, 4 adaptive random")
      .integer("neighb_param", 4, 1, std::nullopt,
               "topology parameter: lbest, the ring's degree, 2 to 2 N + 1 (a radius "
               "neighb_param / 2 of at most N); adaptive random, the most particles each informs, "
               "1 to N; unused by gbest and von Neumann");
}

// pagmo's default (false) lets the evolution strategies sample outside the box, where no point
// may become the run's best: on uav_path every such run ends infeasible. Clipping is the setting
// that works on a bounded problem, so it is the default here.
void force_bounds(OptionSet& set) {
  set.boolean("force_bounds", true,
              "clip the samples to the box (pagmo's default is false, which lets them out of the "
              "box, where no point may become the run's best)");
}

template <class A>
A swarm_algorithm(const Options& o, const Plan& p) {
  return A(p.length, o.real("omega"), o.real("eta1"), o.real("eta2"), o.real("max_vel"),
           u(o, "variant"), u(o, "neighb_type"), u(o, "neighb_param"), false, p.seed);
}

// de1220's allowed_variants, written "2,3,7,10,13,14,15,16".
std::vector<unsigned> variant_list(const Options& o) {
  std::vector<unsigned> variants;
  std::istringstream in(o.text("allowed_variants"));
  std::string item;
  while (std::getline(in, item, ',')) {
    std::size_t used = 0;
    unsigned long value = 0;
    try {
      value = std::stoul(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || item.find_first_not_of(" ", used) != std::string::npos || value < 1 ||
        value > 18)
      throw usage_error(o.owner() + ": option 'allowed_variants' = '" + o.text("allowed_variants") +
                        "' is not a comma-separated list of variants in [1, 18]");
    variants.push_back(static_cast<unsigned>(value));
  }
  if (variants.empty())
    throw usage_error(o.owner() + ": option 'allowed_variants' names no variant");
  return variants;
}

std::string join(const std::vector<unsigned>& values) {
  std::string text;
  for (unsigned v : values) text += (text.empty() ? "" : ",") + std::to_string(v);
  return text;
}

std::vector<Algorithm> table() {
  std::vector<Algorithm> all;
  all.push_back(
      {"cmaes", "CMA-ES, covariance matrix adaptation evolution strategy", "cmaes.html",
       Schedule::generations, 5, 150, false,
       [](OptionSet& s) {
         learning_rate(s, "cc", "backward time horizon of the evolution path");
         learning_rate(s, "cs", "makes partly up for the small variance loss of the step size");
         learning_rate(s, "c1", "learning rate of the rank-one update of the covariance matrix");
         learning_rate(s, "cmu", "learning rate of the rank-mu update of the covariance matrix");
         s.real("sigma0", 0.5, Range::left_open(0.0, 1.0),
                "initial step size, as a fraction of the box's width");
         tolerances(s);
         force_bounds(s);
       },
       [](const Options& o, const Plan& p) {
         return pg::algorithm(pg::cmaes(p.length, o.real("cc"), o.real("cs"), o.real("c1"),
                                        o.real("cmu"), o.real("sigma0"), o.real("ftol"),
                                        o.real("xtol"), false, o.boolean("force_bounds"), p.seed));
       }});
  all.push_back(
      {"xnes", "xNES, exponential natural evolution strategies", "xnes.html", Schedule::generations,
       4, 150, false,
       [](OptionSet& s) {
         learning_rate(s, "eta_mu", "learning rate of the mean update");
         learning_rate(s, "eta_sigma", "learning rate of the step-size update");
         learning_rate(s, "eta_b", "learning rate of the covariance-matrix update");
         learning_rate(s, "sigma0", "initial step size, as a fraction of the box's width");
         tolerances(s);
         force_bounds(s);
       },
       [](const Options& o, const Plan& p) {
         return pg::algorithm(pg::xnes(p.length, o.real("eta_mu"), o.real("eta_sigma"),
                                       o.real("eta_b"), o.real("sigma0"), o.real("ftol"),
                                       o.real("xtol"), false, o.boolean("force_bounds"), p.seed));
       }});
  all.push_back({"sade", "self-adaptive differential evolution (jDE or iDE)", "sade.html",
                 Schedule::generations, 7, 150, false,
                 [](OptionSet& s) {
                   s.integer("variant", 2, 1, 18, "mutation variant (2: rand/1/exp)")
                       .integer("variant_adptv", 1, 1, 2, "self-adaptation: 1 jDE, 2 iDE");
                   tolerances(s);
                 },
                 [](const Options& o, const Plan& p) {
                   return pg::algorithm(pg::sade(p.length, u(o, "variant"), u(o, "variant_adptv"),
                                                 o.real("ftol"), o.real("xtol"), false, p.seed));
                 }});
  all.push_back({"de1220", "pagmo's self-adaptive DE that also adapts the mutation variant",
                 "de1220.html", Schedule::generations, 7, 150, false,
                 [](OptionSet& s) {
                   s.text("allowed_variants", join(pg::de1220_statics<void>::allowed_variants),
                          "mutation variants to adapt among, comma-separated, each in [1, 18]")
                       .integer("variant_adptv", 1, 1, 2, "self-adaptation: 1 jDE, 2 iDE");
                   tolerances(s);
                 },
                 [](const Options& o, const Plan& p) {
                   return pg::algorithm(pg::de1220(p.length, variant_list(o), u(o, "variant_adptv"),
                                                   o.real("ftol"), o.real("xtol"), false, p.seed));
                 }});
  all.push_back({"de", "differential evolution (Storn and Price)", "de.html", Schedule::generations,
                 5, 150, false,
                 [](OptionSet& s) {
                   s.real("F", 0.8, Range::closed(0.0, 1.0), "weight coefficient")
                       .real("CR", 0.9, Range::closed(0.0, 1.0), "crossover probability")
                       .integer("variant", 2, 1, 10, "mutation variant (2: rand/1/exp)");
                   tolerances(s);
                 },
                 [](const Options& o, const Plan& p) {
                   return pg::algorithm(pg::de(p.length, o.real("F"), o.real("CR"), u(o, "variant"),
                                               o.real("ftol"), o.real("xtol"), p.seed));
                 }});
  all.push_back({"pso", "particle swarm optimisation, pagmo's, one particle at a time", "pso.html",
                 Schedule::generations, 2, 150, false, swarm, [](const Options& o, const Plan& p) {
                   return pg::algorithm(swarm_algorithm<pg::pso>(o, p));
                 }});
  all.push_back({"pso_gen", "generational particle swarm, the swarm evaluated as one batch",
                 "pso_gen.html", Schedule::generations, 2, 150, false, swarm,
                 [](const Options& o, const Plan& p) {
                   auto a = swarm_algorithm<pg::pso_gen>(o, p);
                   if (p.bfe) a.set_bfe(*p.bfe);
                   return pg::algorithm(a);
                 }});
  all.push_back(
      {"gaco", "extended ant colony optimisation (GACO), with an oracle penalty for constraints",
       "gaco.html", Schedule::generations, 2, 150, true,
       [](OptionSet& s) {
         s.integer("ker", 63, 2, std::nullopt,
                   "solution archive size, 2 to the population (pagmo reads its first two rows)")
             .real("q", 1.0, Range::at_least(0.0), "convergence speed")
             .real("oracle", 0.0, Range{}, "oracle parameter of the penalty method")
             .real("acc", 0.01, Range::at_least(0.0), "accuracy of the oracle's residuals")
             .integer("threshold", 1, 1, std::nullopt, "generation after which q is set to 0.01")
             .integer("n_gen_mark", 7, 1, std::nullopt,
                      "generations over which the standard deviations converge")
             .integer("impstop", 100000, 1, std::nullopt,
                      "stop after this many generations without improvement")
             .integer("evalstop", 100000, 1, std::nullopt,
                      "stop after this many evaluations without improvement")
             .real("focus", 0.0, Range::at_least(0.0), "focus on the best solutions");
       },
       [](const Options& o, const Plan& p) {
         pg::gaco a(p.length, u(o, "ker"), o.real("q"), o.real("oracle"), o.real("acc"),
                    u(o, "threshold"), u(o, "n_gen_mark"), u(o, "impstop"), u(o, "evalstop"),
                    o.real("focus"), false, p.seed);
         if (p.bfe) a.set_bfe(*p.bfe);
         return pg::algorithm(a);
       }});
  all.push_back(
      {"sea", "(N+1)-EA: mutates the best, which replaces the worst when better", "sea.html",
       Schedule::steps, 1, 150, false, [](OptionSet&) {},
       [](const Options&, const Plan& p) { return pg::algorithm(pg::sea(p.length, p.seed)); }});
  all.push_back(
      {"sga", "simple genetic algorithm", "sga.html", Schedule::generations, 2, 150, false,
       [](OptionSet& s) {
         s.real("cr", 0.9, Range::right_open(0.0, 1.0), "crossover probability")
             .real("eta_c", 1.0, Range::right_open(1.0, 100.0), "distribution index of sbx")
             .real("m", 0.02, Range::closed(0.0, 1.0), "mutation probability")
             .real("param_m", 1.0, Range::closed(0.0, 100.0),
                   "mutation parameter: the distribution index of polynomial mutation in [1, "
                   "100], otherwise the width in [0, 1]")
             .integer("param_s", 2, 1, std::nullopt,
                      "selection parameter: the tournament size, or the number truncated")
             .choice("crossover", "exponential", {"exponential", "binomial", "single", "sbx"},
                     "crossover")
             .choice("mutation", "polynomial", {"polynomial", "gaussian", "uniform"}, "mutation")
             .choice("selection", "tournament", {"tournament", "truncated"}, "selection");
       },
       [](const Options& o, const Plan& p) {
         return pg::algorithm(pg::sga(p.length, o.real("cr"), o.real("eta_c"), o.real("m"),
                                      o.real("param_m"), u(o, "param_s"), o.text("crossover"),
                                      o.text("mutation"), o.text("selection"), p.seed));
       }});
  all.push_back({"bee_colony", "artificial bee colony", "bee_colony.html",
                 Schedule::bee_generations, 2, 150, false,
                 [](OptionSet& s) {
                   s.integer("limit", 20, 1, std::nullopt,
                             "trials after which a food source is abandoned");
                 },
                 [](const Options& o, const Plan& p) {
                   return pg::algorithm(pg::bee_colony(p.length, u(o, "limit"), p.seed));
                 }});
  all.push_back(
      {"ihs", "improved harmony search, constrained problems included", "ihs.html", Schedule::steps,
       1, 150, true,
       [](OptionSet& s) {
         s.real("phmcr", 0.85, Range::closed(0.0, 1.0), "probability of choosing from memory")
             .real("ppar_min", 0.35, Range::closed(0.0, 1.0), "minimum pitch adjustment rate")
             .real("ppar_max", 0.99, Range::closed(0.0, 1.0), "maximum pitch adjustment rate")
             .real("bw_min", 1e-5, Range::above(0.0), "minimum distance bandwidth")
             .real("bw_max", 1.0, Range::above(0.0), "maximum distance bandwidth");
       },
       [](const Options& o, const Plan& p) {
         return pg::algorithm(pg::ihs(p.length, o.real("phmcr"), o.real("ppar_min"),
                                      o.real("ppar_max"), o.real("bw_min"), o.real("bw_max"),
                                      p.seed));
       }});
  all.push_back(
      {"simulated_annealing", "Corana's simulated annealing, from the population's best point",
       "simulated_annealing.html", Schedule::annealing, 1, 1, false,
       [](OptionSet& s) {
         s.real("Ts", 10.0, Range::above(0.0), "starting temperature")
             .real("Tf", 0.1, Range::above(0.0), "final temperature")
             .integer("n_T_adj", 10, 1, std::nullopt, "number of temperature adjustments")
             .integer("n_range_adj", 1, 1, std::nullopt, "range adjustments at each temperature")
             .real("start_range", 1.0, Range::left_open(0.0, 1.0),
                   "starting neighbourhood, as a fraction of the box's width");
       },
       [](const Options& o, const Plan& p) {
         return pg::algorithm(pg::simulated_annealing(o.real("Ts"), o.real("Tf"), u(o, "n_T_adj"),
                                                      u(o, "n_range_adj"), p.length,
                                                      o.real("start_range"), p.seed));
       }});
  all.push_back({"compass_search", "compass search, from the population's best point",
                 "compass_search.html", Schedule::compass, 1, 1, false,
                 [](OptionSet& s) {
                   s.real("start_range", 0.1, Range::left_open(0.0, 1.0),
                          "starting step, as a fraction of the box's width")
                       .real("stop_range", 0.01, Range::left_open(0.0, 1.0),
                             "stop when the step falls below this (at most start_range)")
                       .real("reduction_coeff", 0.5, Range::open(0.0, 1.0),
                             "step reduction when no poll point improves");
                 },
                 [](const Options& o, const Plan& p) {
                   return pg::algorithm(pg::compass_search(p.length, o.real("start_range"),
                                                           o.real("stop_range"),
                                                           o.real("reduction_coeff")));
                 }});
  return all;
}

}  // namespace

const char* Algorithm::length_option() const {
  switch (schedule) {
    case Schedule::annealing:
      return "bin_size";
    case Schedule::compass:
      return "max_fevals";
    default:
      return "gen";
  }
}

std::int64_t Algorithm::evaluations_per_unit(std::int64_t population, std::int64_t dimension,
                                             const Options& options) const {
  switch (schedule) {
    case Schedule::generations:
      return population;
    case Schedule::bee_generations:
      return 2 * population;
    case Schedule::annealing:
      return options.integer("n_T_adj") * options.integer("n_range_adj") * dimension;
    default:
      return 1;
  }
}

std::int64_t Algorithm::evaluations_per_row(std::int64_t population, std::int64_t dimension,
                                            unsigned length) const {
  switch (schedule) {
    case Schedule::bee_generations:
      return 2 * population;
    case Schedule::annealing:
      return static_cast<std::int64_t>(length) * dimension;
    case Schedule::compass:
      return 2 * dimension;
    default:
      return population;
  }
}

const std::vector<Algorithm>& algorithms() {
  static const std::vector<Algorithm> all = table();
  return all;
}

}  // namespace columba::pagmo
