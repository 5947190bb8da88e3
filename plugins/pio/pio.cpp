// PIO (Duan & Qiao 2014), docs/spec.md §1.2: velocity map and compass with a constant R, then the
// halving landmark.

#include <cmath>

#include "components.hpp"
#include "pigeon_solver.hpp"

namespace columba::pio {
namespace {

class Pio final : public PigeonSolver {
 public:
  static OptionSet options() {
    OptionSet set;
    return declare_common(set);
  }

  explicit Pio(const Options& options)
      : PigeonSolver("pio", Variant::pio, settings_from(options)) {}

 private:
  static Settings settings_from(const Options& options) {
    Settings settings;
    read_common(options, settings);
    return settings;
  }

  // docs/spec.md §1.2 leaves V(0) open; the swarm starts at rest, so the first move is pure
  // attraction.
  void prepare(Swarm& swarm) const override {
    swarm.velocity = Population::Zero(swarm.x.rows(), swarm.x.cols());
  }

  // Draws per pigeon one block of D uniforms, r in Eq. 7.
  void map_compass_move(Swarm& swarm, std::int64_t t, Random& random) const override {
    const double inertia = std::exp(-map_compass_factor(t) * static_cast<double>(t));
    const auto r = draw_block(swarm, 0);
    const double* __restrict global = swarm.global_x.data();
    for (Eigen::Index i = 0; i < swarm.size(); ++i) {
      random.uniform(r);
      double* __restrict x = swarm.x.col(i).data();
      double* __restrict v = swarm.velocity.col(i).data();
      for (Eigen::Index d = 0; d < swarm.x.rows(); ++d) {
        v[d] = v[d] * inertia + r[d] * (global[d] - x[d]);  // §1.2, Eq. 7
        x[d] += v[d];                                       // §1.2, Eq. 8
      }
    }
  }
};

}  // namespace

Component pio_component() {
  return solver_component<Pio>(
      "pio", kVersion,
      std::string(
          "Pigeon-inspired optimisation (Duan & Qiao 2014; docs/spec.md §1.2): velocity map and "
          "compass, then the halving landmark.") +
          kStartNote);
}

}  // namespace columba::pio
