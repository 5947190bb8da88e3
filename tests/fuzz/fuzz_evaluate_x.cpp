// `columba evaluate --x FILE`: the decision-vector reader on any bytes; a vector of 3W values
// (W up to kMaxEvaluatedWaypoints) is then scored and reported on map1 as the command does,
// wherever it lies (out of bounds too).

#include "decision_vector.hpp"
#include "evaluate_problems.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = columba::fuzz::text_of(data, size);
  columba::fuzz::expect_clean(text, [&] {
    const columba::Vector x = columba::cli::parse_decision_vector(text, "fuzz.txt");
    const auto waypoints = x.size() / 3;
    if (x.size() % 3 == 0 && waypoints >= 1 && waypoints <= columba::fuzz::kMaxEvaluatedWaypoints)
      columba::fuzz::evaluate_like_the_cli(columba::fuzz::map1_problem(static_cast<int>(waypoints)),
                                           x);
  });
  return 0;
}
