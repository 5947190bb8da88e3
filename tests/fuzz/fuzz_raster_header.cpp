// The elevation-raster reader (columba/raster/elevation_grid.hpp) on any bytes given as an ESRI
// ASCII grid, through GDAL's in-memory files: a header that claims more cells than its text holds
// is refused before they are allocated, and a grid it accepts has the cells it claims. Other
// drivers may take the bytes too (a PNM header): the memory check (columba/memory.hpp) keeps
// what they claim under 1 GB, below libFuzzer's own limit.

#include <cpl_vsi.h>

#include <atomic>
#include <cstdlib>
#include <string>

#include "columba/raster/elevation_grid.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  setenv("COLUMBA_MEMORY_LIMIT", "1G", 1);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = columba::fuzz::text_of(data, size);
  static std::atomic<unsigned long> count{0};
  const std::string name = "/vsimem/fuzz_raster_" + std::to_string(++count) + ".asc";
  VSIFCloseL(VSIFileFromMemBuffer(name.c_str(), const_cast<GByte*>(data),
                                  static_cast<vsi_l_offset>(size), FALSE));
  columba::fuzz::expect_clean(text, [&] {
    const auto grid = columba::raster::read_elevation_grid(name);
    if (grid.rows() * grid.columns() > 2 * size)
      columba::fuzz::finding("accepted a grid of more cells than its text can hold");
  });
  VSIUnlink(name.c_str());
  return 0;
}
