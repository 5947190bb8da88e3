#include "spso_encoding.hpp"

#include <cmath>
#include <numbers>

#include "columba/error.hpp"

namespace columba::spso {
namespace {

// SPSO_MAIN.m's AngleRange: both angles stay within 45 degrees of their centre.
constexpr double kAngleRange = std::numbers::pi / 4.0;

// The benchmark's clipping: `if v > max, v = max; end; if v < min, v = min; end`.
double clip(double value, double low, double high) {
  if (value > high) value = high;
  if (value < low) value = low;
  return value;
}

}  // namespace

Encoding parse_encoding(const std::string& name) {
  if (name == "cartesian") return Encoding::cartesian;
  if (name == "spherical") return Encoding::spherical;
  throw usage_error("problem 'spso_uav': unknown encoding '" + name +
                    "'; valid: cartesian, spherical");
}

double phi_centre(const Scenario& scenario) {
  return std::atan2(scenario.goal_y - scenario.start_y, scenario.goal_x - scenario.start_x);
}

Bounds encoding_bounds(Encoding encoding, const Scenario& scenario, std::size_t nodes,
                       std::size_t columns, std::size_t rows) {
  const auto n = static_cast<Eigen::Index>(nodes);
  Bounds b;
  b.lower.resize(3 * n);
  b.upper.resize(3 * n);
  if (encoding == Encoding::cartesian) {
    b.lower << Vector::Constant(n, 1.0), Vector::Constant(n, 1.0),
        Vector::Constant(n, scenario.z_min);
    b.upper << Vector::Constant(n, static_cast<double>(columns)),
        Vector::Constant(n, static_cast<double>(rows)), Vector::Constant(n, scenario.z_max);
    return b;
  }
  // VarMax.r = 2·norm(start − end)/n over the 3-vectors; phi centred on atan2(dy, dx).
  const double dx = scenario.goal_x - scenario.start_x;
  const double dy = scenario.goal_y - scenario.start_y;
  const double dz = scenario.goal_z - scenario.start_z;
  const double r_max = 2.0 * std::sqrt(dx * dx + dy * dy + dz * dz) / static_cast<double>(nodes);
  const double phi0 = phi_centre(scenario);
  b.lower << Vector::Zero(n), Vector::Constant(n, -kAngleRange),
      Vector::Constant(n, phi0 - kAngleRange);
  b.upper << Vector::Constant(n, r_max), Vector::Constant(n, kAngleRange),
      Vector::Constant(n, phi0 + kAngleRange);
  return b;
}

void spherical_to_cartesian(const Scenario& scenario, std::size_t columns, std::size_t rows,
                            ConstVectorRef spherical, VectorRef cartesian) {
  const Eigen::Index n = spherical.size() / 3;
  double x = scenario.start_x;
  double y = scenario.start_y;
  double z = scenario.start_z;
  for (Eigen::Index k = 0; k < n; ++k) {
    const double r = spherical[k];
    const double psi = spherical[n + k];
    const double phi = spherical[2 * n + k];
    // phi is measured from the y-axis here (x uses sin), although its range is centred on the
    // start-goal azimuth measured from the x-axis: the benchmark's own mismatch, kept.
    x = clip(x + r * std::cos(psi) * std::sin(phi), 1.0, static_cast<double>(columns));
    y = clip(y + r * std::cos(psi) * std::cos(phi), 1.0, static_cast<double>(rows));
    z = clip(z + r * std::sin(psi), scenario.z_min, scenario.z_max);
    cartesian[k] = x;
    cartesian[n + k] = y;
    cartesian[2 * n + k] = z;
  }
}

void cartesian_to_spherical(const Scenario& scenario, ConstVectorRef cartesian,
                            VectorRef spherical) {
  const Eigen::Index n = cartesian.size() / 3;
  const double centre = phi_centre(scenario);
  double x = scenario.start_x;
  double y = scenario.start_y;
  double z = scenario.start_z;
  for (Eigen::Index k = 0; k < n; ++k) {
    const double dx = cartesian[k] - x, dy = cartesian[n + k] - y, dz = cartesian[2 * n + k] - z;
    const double run = std::hypot(dx, dy);
    spherical[k] = std::hypot(run, dz);
    spherical[n + k] = std::atan2(dz, run);
    spherical[2 * n + k] =
        run == 0.0 ? centre
                   : centre + std::remainder(std::atan2(dx, dy) - centre, 2.0 * std::numbers::pi);
    x = cartesian[k];
    y = cartesian[n + k];
    z = cartesian[2 * n + k];
  }
}

}  // namespace columba::spso
