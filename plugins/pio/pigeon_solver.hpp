#pragma once
// The loop every pigeon-inspired solver runs (docs/spec.md §1.2-1.5):
//
//   initial swarm (evaluated; counts against the budget)
//   t = 1..Nc1:      map-and-compass move (the variant's own)  -> clip -> evaluate -> trace
//   t = Nc1+1..Nc2:  landmark move (shared)                     -> clip -> evaluate -> trace
//
// checking the budget before every iteration. A variant supplies only its map-and-compass move
// and the options it declares.

#include <cstdint>
#include <string>
#include <vector>

#include "columba/solver.hpp"
#include "settings.hpp"
#include "swarm.hpp"

namespace columba::pio {

inline constexpr const char* kVersion = "1.0.0";
inline constexpr const char* kStartNote =
    " A given start (from a pipeline) replaces the worst member of the initial population.";

class PigeonSolver : public Solver {
 public:
  std::string name() const override { return name_; }
  std::string extra_info() const override { return describe(settings_, variant_); }
  Requirements requirements() const override {
    Requirements needs;
    settings_.constraints.add_requirements(needs);
    return needs;
  }
  Result solve(const Problem& problem, const std::vector<Vector>& start, Context& context) final;

  const Settings& settings() const { return settings_; }

 protected:
  // Validates the settings: throws a usage error naming the solver when they conflict.
  PigeonSolver(std::string name, Variant variant, Settings settings);

  // R of iteration t: the constant R, or Eq. (18-19) when adaptive_r.
  double map_compass_factor(std::int64_t t) const;

  // Called once on the evaluated initial swarm (PIO starts its velocities here).
  virtual void prepare(Swarm& /*swarm*/) const {}
  // Moves swarm.x for map-and-compass iteration t in 1..Nc1; the loop clips and evaluates.
  virtual void map_compass_move(Swarm& swarm, std::int64_t t, Random& random) const = 0;

 private:
  std::string name_;
  Variant variant_;
  Settings settings_;
};

}  // namespace columba::pio
