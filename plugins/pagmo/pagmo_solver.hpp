#pragma once
// One `pagmo:ALGORITHM` solver: a row of the algorithm table run on our problem through the Link.
//
// A run, in order: draw two 32-bit seeds from the run's engine (the population's, then the
// algorithm's), so a seed gives the same run bit for bit; let pagmo draw and evaluate the initial
// population through our batch evaluator; put the pipeline's start points in the places of the
// worst individuals; size the algorithm's length (`gen`, `bin_size` or `max_fevals`, unless given)
// to what is left of the evaluation budget; evolve once. A budget spent in the middle of a
// generation interrupts evolve(), and the run ends with the evaluator's best point, as ours do.
//
// Constraints (`constraints`): `penalty` minimises the problem's cost, which every algorithm can;
// `native` hands pagmo the constrained form (f with m inequality constraints), for the algorithms
// that handle it themselves (gaco, ihs); `self_adaptive` wraps the algorithm in pagmo's
// cstrs_self_adaptive on the constrained form.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "algorithms.hpp"
#include "columba/solver.hpp"

namespace columba::pagmo {

enum class Constraints { penalty, native, self_adaptive };

class PagmoSolver final : public Solver {
 public:
  static OptionSet options(const Algorithm& algorithm);
  PagmoSolver(const Algorithm& algorithm, const Options& options);

  std::string name() const override { return "pagmo:" + algorithm_.name; }
  std::string extra_info() const override;
  Requirements requirements() const override;
  Result solve(const Problem& problem, const std::vector<Vector>& start, Context& context) override;

 private:
  void check_population_fits(const Problem& problem, Context& context, bool constrained) const;
  unsigned planned_length(const Problem& problem, Context& context) const;
  ::pagmo::algorithm make(unsigned length, unsigned seed, const ::pagmo::bfe* bfe) const;

  const Algorithm& algorithm_;
  Options options_;
  std::int64_t population_;
  std::optional<std::int64_t> length_;
  Constraints constraints_;
};

}  // namespace columba::pagmo
