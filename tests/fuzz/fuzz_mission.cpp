// The mission readers of `columba evaluate --mission` (columba/mission/formats.hpp) on any bytes,
// one target per format: COLUMBA_FUZZ_FORMAT is the Format read (tests/fuzz/CMakeLists.txt). An
// accepted file's every vertex must lie on the Earth at a finite height: the reader's promise.

#include <cmath>

#include "columba/mission/formats.hpp"
#include "fuzz_support.hpp"

namespace {

void check_vertices(const columba::mission::ImportedPath& path) {
  for (const auto& v : path.vertices)
    if (!(std::abs(v.latitude_deg) <= 90 && std::abs(v.longitude_deg) <= 180 &&
          std::isfinite(v.height_m)))
      columba::fuzz::finding("accepted a vertex off the Earth or at a height that is not finite");
  if (path.home_amsl_m && !std::isfinite(*path.home_amsl_m))
    columba::fuzz::finding("accepted a home altitude that is not finite");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = columba::fuzz::text_of(data, size);
  columba::fuzz::expect_clean(text, [&] {
    check_vertices(columba::mission::read_mission_text(
        "fuzz", std::string(text), columba::mission::Format::COLUMBA_FUZZ_FORMAT));
  });
  return 0;
}
