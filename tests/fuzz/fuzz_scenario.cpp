// The scenario reader of uav_path: parse_scenario on any bytes. An accepted scenario with the
// analytic terrain is also built and scored at the corners and the centre of its bounds, where
// its cost must be finite (docs/cli.md, "Size limits": the bounds keep every accepted scenario's
// cost finite). Raster scenarios stop at parsing: their file names come from the input.

#include <cmath>
#include <optional>
#include <variant>

#include "fuzz_support.hpp"
#include "scenario.hpp"
#include "uav_problem.hpp"

namespace {

// Scoring is linear in W: beyond this the target would spend its time there, not in the reader.
constexpr int kMaxScoredWaypoints = 64;

void score_within_bounds(const columba::uav::Scenario& scenario) {
  const columba::uav::UavPathProblem problem(columba::uav::build_model(scenario, std::nullopt));
  const auto& bounds = problem.bounds();
  const columba::Vector centre = (bounds.lower + bounds.upper) / 2;
  for (const columba::Vector* x : {&bounds.lower, &bounds.upper, &centre}) {
    const double cost = problem.evaluate(*x);
    if (!std::isfinite(cost))
      columba::fuzz::finding("accepted scenario, cost " + std::to_string(cost) +
                             " at a point in its bounds");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = columba::fuzz::text_of(data, size);
  columba::fuzz::expect_clean(text, [&] {
    const auto scenario = columba::uav::parse_scenario(text, "fuzz.json");
    if (std::holds_alternative<columba::uav::AnalyticTerrainSpec>(scenario.terrain) &&
        scenario.waypoints <= kMaxScoredWaypoints)
      score_within_bounds(scenario);
  });
  return 0;
}
