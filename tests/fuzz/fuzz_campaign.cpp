// The campaign reader of `columba bench`: the strict JSON reader, then campaign_from_json, and the
// hash that resume compares, on any bytes.

#include "columba/campaign/spec.hpp"
#include "columba/json_text.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = columba::fuzz::text_of(data, size);
  columba::fuzz::expect_clean(text, [&] {
    const auto campaign =
        columba::campaign::campaign_from_json(columba::parse_json(text, "fuzz.json"), "fuzz.json");
    static_cast<void>(campaign.hash());
  });
  return 0;
}
