// AOQPIO (the paper's contribution), docs/spec.md §1.4: QPIO with three changes, each behind a
// switch: chaotic initialisation (init), the adaptive map-and-compass factor R(t) (adaptive_r) and
// the gradual landmark with adaptive compression (landmark). The changes live in the shared phases
// (swarm.cpp, pigeon_solver.cpp, landmark.cpp); this file only declares and reads them.

#include "components.hpp"
#include "quantum.hpp"

namespace columba::pio {
namespace {

class Aoqpio final : public QuantumPio {
 public:
  static OptionSet options() {
    OptionSet set;
    return declare_adaptive(declare_quantum(declare_common(set)));
  }

  explicit Aoqpio(const Options& options)
      : QuantumPio("aoqpio", Variant::aoqpio, settings_from(options)) {}

 private:
  static Settings settings_from(const Options& options) {
    Settings settings;
    read_common(options, settings);
    read_quantum(options, settings);
    read_adaptive(options, settings);
    return settings;
  }
};

}  // namespace

Component aoqpio_component() {
  return solver_component<Aoqpio>(
      "aoqpio", kVersion,
      std::string(
          "Adaptive-operator quantum-behaved PIO (Hu et al. 2019; docs/spec.md §1.4): chaotic "
          "initialisation, adaptive R(t), gradual landmark with compression; each change "
          "has a switch, and with all three off it is QPIO.") +
          kStartNote);
}

}  // namespace columba::pio
