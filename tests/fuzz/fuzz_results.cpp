// The results reader (results.jsonl of `columba bench`, read again by bench, table and plot):
// every line parsed strictly and checked as a record, duplicates and a torn last line found, on
// any bytes.

#include <sstream>

#include "columba/campaign/results.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = columba::fuzz::text_of(data, size);
  columba::fuzz::expect_clean(text, [&] {
    std::istringstream in{std::string(text)};
    static_cast<void>(columba::campaign::scan_results(in, "fuzz.jsonl"));
  });
  return 0;
}
