// Pressure vessel design (Sandgren 1990; Kannan & Kramer 1994), a classic constrained engineering
// problem, as a third-party Columba problem plugin built against the installed SDK alone.
//
// A cylindrical vessel capped by hemispherical heads must hold 750 ft^3 of compressed air. Choose
// the shell thickness Ts, the head thickness Th, the inner radius R and the length L of the
// cylindrical part (inches) to minimise the cost of material, forming and welding
//
//   f = 0.6224 Ts R L + 1.7781 Th R^2 + 3.1661 Ts^2 L + 19.84 Ts^2 R
//
// subject to the ASME code's minimum thicknesses and the required volume:
//
//   g1 = 0.0193 R / Ts - 1 <= 0,   g2 = 0.00954 R / Th - 1 <= 0,
//   g3 = 1 - (pi R^2 L + 4/3 pi R^3) / 1296000 <= 0.
//
// (The classic fourth constraint, L <= 240, is implied by the bound L <= 200.) The constraints are
// written relative to their thresholds so that one penalty weight suits all three; the cost a
// solver sees is f + penalty * sum(max(0, g_i)). An L1 penalty is exact: with a weight above the
// constraints' Lagrange multipliers (at most about 6050 here, for the volume) the penalised minimum
// is the constrained one, not a slightly infeasible point below it. The default weight, 1e4, is
// just above them: a larger one is as exact but makes the ridge along the active constraints
// steeper and the swarms' search harder (PSO ends 1-6% above the optimum with 1e6).

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>

#include "columba/plugin.hpp"

namespace pressure_vessel {

using columba::ConstVectorRef;

// Plates are rolled in steps of 1/16 inch; the original formulation takes Ts and Th on that grid.
constexpr double kPlateStep = 0.0625;
constexpr double kRequiredVolume = 1296000.0;  // 750 ft^3 in in^3
// A design is reported feasible when its relative violations add up to at most one part in a
// million: a search converging onto the active constraints approaches them from either side.
constexpr double kFeasibilityTolerance = 1e-6;

// Best known costs: continuous thicknesses (x = (0.778169, 0.384649, 40.319619, 200), all three
// constraints active, L at its bound) and 1/16-inch plates (x = (0.8125, 0.4375, 42.098446,
// 176.636596), from the literature).
constexpr double kBestContinuous = 5885.3327736;
constexpr double kBestDiscrete = 6059.7143350;

struct Design {
  double ts, th, r, l;

  double material_cost() const {
    return 0.6224 * ts * r * l + 1.7781 * th * r * r + 3.1661 * ts * ts * l + 19.84 * ts * ts * r;
  }
  double volume() const {
    return std::numbers::pi * r * r * l + 4.0 / 3.0 * std::numbers::pi * r * r * r;
  }
  // Relative constraint values; <= 0 is satisfied.
  double shell_constraint() const { return 0.0193 * r / ts - 1.0; }
  double head_constraint() const { return 0.00954 * r / th - 1.0; }
  double volume_constraint() const { return 1.0 - volume() / kRequiredVolume; }
  double violation() const {
    return std::max(0.0, shell_constraint()) + std::max(0.0, head_constraint()) +
           std::max(0.0, volume_constraint());
  }
};

class PressureVessel final : public columba::Problem {
 public:
  static columba::OptionSet options() {
    return columba::OptionSet()
        .choice("thickness", "continuous", {"continuous", "discrete"},
                "plate thicknesses Ts, Th: any value, or rounded to multiples of 1/16 inch "
                "(the original, mixed-integer formulation)")
        .real("penalty", 1e4, columba::Range{0.0, std::nullopt, true, false},
              "weight of the L1 penalty on the relative constraint violations");
  }

  explicit PressureVessel(const columba::Options& options)
      : discrete_(options.text("thickness") == "discrete"),
        penalty_(options.real("penalty")),
        // Ts, Th in [1, 99] x 1/16 inch; R, L in [10, 200] inches.
        bounds_{columba::Vector{{kPlateStep, kPlateStep, 10.0, 10.0}},
                columba::Vector{{99 * kPlateStep, 99 * kPlateStep, 200.0, 200.0}}} {}

  std::string name() const override { return "pressure_vessel"; }
  std::string extra_info() const override {
    std::ostringstream out;
    out << name() << ", " << (discrete_ ? "1/16-inch plates" : "continuous thicknesses")
        << ", penalty " << penalty_;
    return out.str();
  }
  const columba::Bounds& bounds() const override { return bounds_; }

  // Pure and allocation-free: safe to call from the evaluator's threads at once.
  double evaluate(ConstVectorRef x) const override {
    const Design d = design(x);
    return d.material_cost() + penalty_ * d.violation();
  }

  nlohmann::json report(ConstVectorRef x) const override {
    const Design d = design(x);
    return {{"cost", evaluate(x)},
            {"material_cost", d.material_cost()},
            {"feasible", d.violation() <= kFeasibilityTolerance},
            {"violation", d.violation()},
            {"Ts", d.ts},
            {"Th", d.th},
            {"R", d.r},
            {"L", d.l},
            {"volume_ft3", d.volume() / 1728.0},
            {"g_shell", d.shell_constraint()},
            {"g_head", d.head_constraint()},
            {"g_volume", d.volume_constraint()}};
  }

  std::optional<double> best_known_cost() const override {
    return discrete_ ? kBestDiscrete : kBestContinuous;
  }

 private:
  Design design(ConstVectorRef x) const {
    // A thickness never drops below one plate, even at points outside the bounds that some
    // local methods visit, so the constraints never divide by zero.
    const auto plate = [this](double t) {
      return discrete_ ? std::max(1.0, std::round(t / kPlateStep)) * kPlateStep
                       : std::max(t, kPlateStep);
    };
    return {plate(x[0]), plate(x[1]), x[2], x[3]};
  }

  bool discrete_;
  double penalty_;
  columba::Bounds bounds_;
};

}  // namespace pressure_vessel

COLUMBA_PLUGIN(columba::problem_component<pressure_vessel::PressureVessel>(
    "pressure_vessel", "1.0.0",
    "Pressure vessel design (Sandgren 1990), four variables, three constraints by L1 penalty"))
