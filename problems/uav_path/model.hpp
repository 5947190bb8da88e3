#pragma once
// The compiled form of a scenario that the cost, gradient and least-squares code read: the
// along-track frame, the threats as arrays (structure of arrays, so the loops over them
// vectorise) and the terrain object.
//
// Check points (docs/spec.md §2.3), in this order everywhere in this plugin:
//   indices 0 .. W+1             the path vertices P_0 = start, P_1..P_W, P_{W+1} = goal;
//   index W+2 + 5·(i−1) + k      the sample at fraction kSampleFractions[k] of segment i = 1..W+1
// — 6W + 7 points. The violation sums over all of them; the threat cost over the samples only.
// With whole-segment checks, each segment's peaks are checked too (segment_peaks.hpp).

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "scenario.hpp"
#include "terrain.hpp"

namespace columba::uav {

inline constexpr std::array<double, 5> kSampleFractions{0.1, 0.3, 0.5, 0.7, 0.9};
inline constexpr int kSamplesPerSegment = static_cast<int>(kSampleFractions.size());
// Horizontal distances to a threat axis are floored here (docs/spec.md §2.3); squared, for d²
// floors.
inline constexpr double kMinThreatDistance = 1e-6;
inline constexpr double kMinThreatDistanceSquared = kMinThreatDistance * kMinThreatDistance;

struct Model {
  Scenario scenario;
  int waypoints = 1;  // W
  Point3 start, goal;
  // ê (unit start→goal in xy), n̂ = ê turned +90° (= (−ê_y, ê_x)), L = horizontal |goal − start|.
  double ex = 1, ey = 0, nx = 0, ny = 1, track_length = 1;
  std::vector<double> threat_x, threat_y, threat_radius, threat_level;
  double c_length = 0, c_threat = 0, c_altitude = 0, clearance = 0, penalty = 0;
  bool whole_segments = false;  // the scenario's: check each segment at its peaks too
  std::shared_ptr<const Terrain> terrain;

  int dimension() const { return 3 * waypoints; }
  int vertex_count() const { return waypoints + 2; }
  int segment_count() const { return waypoints + 1; }
  int sample_count() const { return kSamplesPerSegment * segment_count(); }
  int check_count() const { return vertex_count() + sample_count(); }
  int threat_count() const { return static_cast<int>(threat_x.size()); }
  // Whole-segment checks: one peak for the terrain and one per threat, on every segment.
  int peaks_per_segment() const { return 1 + threat_count(); }
  int peak_count() const { return whole_segments ? peaks_per_segment() * segment_count() : 0; }
  // Index of the sample k of segment i (1-based segment, as in docs/spec.md).
  int sample_index(int segment, int k) const {
    return vertex_count() + kSamplesPerSegment * (segment - 1) + k;
  }
};

// Builds the model, with `waypoints` overriding the scenario's W when given. Rejects (usage error
// naming the scenario and the key) a start or goal inside a threat or below terrain + clearance,
// where no path could be feasible. endpoint_parent is the object holding start and goal in the
// file, for those messages ("vehicles[1]" in a fleet's scenario; the root by default).
Model build_model(Scenario scenario, std::optional<int> waypoints,
                  const std::string& endpoint_parent = "");

}  // namespace columba::uav
