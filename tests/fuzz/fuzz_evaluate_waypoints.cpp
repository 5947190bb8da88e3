// `columba evaluate --waypoints FILE.csv`: the x,y,z reader on any bytes, then, for up to
// kMaxEvaluatedWaypoints points, uav_path's import on map1 with as many waypoints and the score
// and report of the imported point, as the command does.

#include "evaluate_problems.hpp"
#include "fuzz_support.hpp"
#include "path_output.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = columba::fuzz::text_of(data, size);
  columba::fuzz::expect_clean(text, [&] {
    const nlohmann::json points = columba::cli::parse_points_csv(text, "fuzz.csv");
    const auto waypoints = static_cast<int>(points.size());
    if (waypoints > columba::fuzz::kMaxEvaluatedWaypoints) return;
    const auto& problem = columba::fuzz::map1_problem(waypoints);
    columba::fuzz::evaluate_like_the_cli(problem, problem.import_point({{"waypoints", points}}));
  });
  return 0;
}
