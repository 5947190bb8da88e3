// QPIO, docs/spec.md §1.3: quantum-behaved map and compass with a constant R, then the halving
// landmark.

#include "components.hpp"
#include "quantum.hpp"

namespace columba::pio {
namespace {

class Qpio final : public QuantumPio {
 public:
  static OptionSet options() {
    OptionSet set;
    return declare_quantum(declare_common(set));
  }

  explicit Qpio(const Options& options)
      : QuantumPio("qpio", Variant::qpio, settings_from(options)) {}

 private:
  static Settings settings_from(const Options& options) {
    Settings settings;
    read_common(options, settings);
    read_quantum(options, settings);
    return settings;
  }
};

}  // namespace

Component qpio_component() {
  return solver_component<Qpio>(
      "qpio", kVersion,
      std::string(
          "Quantum-behaved PIO (docs/spec.md §1.3): quantum map and compass around the personal "
          "and global bests, then the halving landmark.") +
          kStartNote);
}

}  // namespace columba::pio
