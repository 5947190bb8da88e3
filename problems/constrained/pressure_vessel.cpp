// Pressure vessel design (Sandgren 1990; Kannan & Kramer 1994), continuous variant: a
// cylindrical vessel with hemispherical heads must hold 750 ft³. Choose the shell thickness Ts,
// the head thickness Th, the inner radius R and the length L of the cylindrical part (inches) to
// minimise the cost of material, forming and welding,
//
//   f = 0.6224 Ts R L + 1.7781 Th R² + 3.1661 Ts² L + 19.84 Ts² R
//   g1 = 0.0193 R − Ts                              (ASME minimum shell thickness)
//   g2 = 0.00954 R − Th                             (minimum head thickness)
//   g3 = 1 − (π R² L + 4/3 π R³) / 1296000          (volume at least 750 ft³ = 1296000 in³)
//   g4 = L / 240 − 1                                (L <= 240)
//
// on 0 <= Ts, Th <= 99, 10 <= R, L <= 200: the continuous relaxation with these bounds (as in
// Coello Coello 2000, He & Wang 2007), not the original with Ts, Th in steps of 1/16 inch, whose
// optimum is 6059.714. The literature writes g3 = −π R² L − 4/3 π R³ + 1296000 and g4 = L − 240;
// here they are divided by 1296000 and 240, the same feasible set, so that one absolute
// tolerance means the same on every constraint. g4 is implied by the bound L <= 200 and kept as
// the classic fourth constraint. f* = 5885.3327736 (the value usually reported), with g1, g2, g3
// active and L on its bound; we solved that active set to double precision:
// x* = (0.7781686413751053, 0.3846491626279018, 40.31961872409872, 200), f(x*) = 5885.332773616.
//
// The name is not "pressure_vessel": that is examples/third_party_problem, which the SDK test
// loads beside the bundled plugins, and two problems may not share a name.

#include <numbers>

#include "components.hpp"
#include "constrained_problem.hpp"

namespace columba::constrained {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRequiredVolume = 1296000.0;  // in³

struct PressureVessel {
  static constexpr const char* name = "pressure_vessel_continuous";
  static constexpr int n = 4;
  static constexpr int m = 4;
  static constexpr std::array<double, n> lower{0, 0, 10, 10};
  static constexpr std::array<double, n> upper{99, 99, 200, 200};
  static constexpr double best_cost = 5885.3327736;
  static constexpr std::array<double, n> best_x{0.7781686413751053, 0.3846491626279018,
                                                40.31961872409872, 200.0};

  static double volume(const X<n>& x) {
    return kPi * x(2) * x(2) * x(3) + 4.0 / 3.0 * kPi * x(2) * x(2) * x(2);
  }

  static double objective(const X<n>& x) {
    const double ts = x(0), th = x(1), r = x(2), l = x(3);
    return 0.6224 * ts * r * l + 1.7781 * th * r * r + 3.1661 * ts * ts * l + 19.84 * ts * ts * r;
  }
  static void objective_gradient(const X<n>& x, X<n>& df) {
    const double ts = x(0), th = x(1), r = x(2), l = x(3);
    df << 0.6224 * r * l + 2.0 * 3.1661 * ts * l + 2.0 * 19.84 * ts * r, 1.7781 * r * r,
        0.6224 * ts * l + 2.0 * 1.7781 * th * r + 19.84 * ts * ts,
        0.6224 * ts * r + 3.1661 * ts * ts;
  }
  static void constraints(const X<n>& x, G<m>& g) {
    g << 0.0193 * x(2) - x(0), 0.00954 * x(2) - x(1), 1.0 - volume(x) / kRequiredVolume,
        x(3) / 240.0 - 1.0;
  }
  static void jacobian(const X<n>& x, Jacobian<m, n>& j) {
    const double r = x(2), l = x(3);
    j << -1, 0, 0.0193, 0,  //
        0, -1, 0.00954, 0,  //
        0, 0, -(2.0 * kPi * r * l + 4.0 * kPi * r * r) / kRequiredVolume,
        -kPi * r * r / kRequiredVolume,  //
        0, 0, 0, 1.0 / 240.0;
  }
  static void describe(const X<n>& x, nlohmann::json& report) {
    report["volume_ft3"] = volume(x) / 1728.0;
  }
};

}  // namespace

Component pressure_vessel() {
  return constrained_component<PressureVessel>(
      "Pressure vessel design (Sandgren 1990), continuous thicknesses, 4 constraints, "
      "f* = 5885.333");
}

}  // namespace columba::constrained
