// The pipeline readers: the --solver text ("pso -> nlopt:LD_LBFGS") and the --pipeline file (a
// JSON array of stages, or an object with "stages" and "budget"), each on the same bytes; an
// accepted file is written back as the record's "pipeline" would be.

#include "columba/json_text.hpp"
#include "columba/pipeline.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = columba::fuzz::text_of(data, size);
  columba::fuzz::expect_clean(
      text, [&] { static_cast<void>(columba::parse_pipeline(std::string(text)).text()); });
  columba::fuzz::expect_clean(text, [&] {
    const auto spec =
        columba::pipeline_from_json(columba::parse_json(text, "fuzz.json"), "fuzz.json");
    static_cast<void>(columba::to_json(spec).dump());
  });
  return 0;
}
