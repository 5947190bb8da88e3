#pragma once
// The pagmo algorithms this plugin offers, one table row each: pagmo's name, a summary, the page
// of pagmo's documentation, how its evaluations relate to its length parameter, and a maker that
// builds the ::pagmo::algorithm from the component's options.
//
// Each row declares pagmo's own parameters under pagmo's names with pagmo 2.18's defaults. Left
// out on purpose: `memory` (it keeps an algorithm's state between evolve() calls, and a run makes
// exactly one), `seed` (the run's seed sets it) and `verbosity` (our trace is the log).

#include <cstdint>
#include <functional>
#include <pagmo/algorithm.hpp>
#include <pagmo/bfe.hpp>
#include <string>
#include <vector>

#include "columba/options.hpp"

namespace columba::pagmo {

// How an algorithm spends evaluations over its length parameter (`gen`, `bin_size`,
// `max_fevals`), which sizes the run to its budget, and where the trace rows fall.
enum class Schedule {
  generations,      // `gen`: N evaluations per generation (cmaes, de, pso, gaco, sga, ...)
  bee_generations,  // `gen`: 2N per generation, employed then onlooker bees, plus a scout
  steps,            // `gen`: one evaluation per generation (sea, ihs: steady state)
  annealing,        // `bin_size`: n_T_adj * n_range_adj * D evaluations per unit of bin_size
  compass,          // `max_fevals`: one evaluation per unit
};

// What a maker needs beyond the options: the length the run was sized to, the seed, and the batch
// evaluator to give the algorithms that take one (set_bfe), none when it must not be used.
struct Plan {
  unsigned length = 1;
  unsigned seed = 0;
  const ::pagmo::bfe* bfe = nullptr;
};

struct Algorithm {
  std::string name;     // pagmo's class name: "cmaes"
  std::string summary;  // one line, without the link
  std::string page;     // relative to https://esa.github.io/pagmo2/docs/cpp/algorithms/
  Schedule schedule = Schedule::generations;
  std::int64_t min_population = 1;          // pagmo's own minimum for evolve()
  std::int64_t default_population = 150;    // the paper's N; 1 for single-point methods
  bool constrained = false;                 // handles inequality constraints itself (gaco, ihs)
  std::function<void(OptionSet&)> declare;  // pagmo's parameters, except the length
  std::function<::pagmo::algorithm(const Options&, const Plan&)> make;

  std::string url() const { return "https://esa.github.io/pagmo2/docs/cpp/algorithms/" + page; }
  // The name of the length parameter, pagmo's: gen, bin_size or max_fevals.
  const char* length_option() const;
  // Evaluations per unit of length at population N and dimension D, with these options.
  std::int64_t evaluations_per_unit(std::int64_t population, std::int64_t dimension,
                                    const Options& options) const;
  // Evaluations between two trace rows: a generation (a population's worth for the steady-state
  // methods, one range adjustment of the annealing, one compass poll of 2 D points).
  std::int64_t evaluations_per_row(std::int64_t population, std::int64_t dimension,
                                   unsigned length) const;
};

const std::vector<Algorithm>& algorithms();

}  // namespace columba::pagmo
