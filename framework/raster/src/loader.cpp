// The readers as the plugins see them: each call goes to libcolumba_raster_io, opened on the first
// (io.hpp; columba/internal/sibling_library.hpp says why). The plugins link this file, never the
// GDAL readers themselves, so GDAL is loaded only by a process that reads a raster.

#include "columba/internal/sibling_library.hpp"
#include "io.hpp"

namespace columba::raster {

ElevationGrid read_elevation_grid(const std::filesystem::path& path, const RasterOptions& options) {
  static auto* const read =
      sibling_function<io::ReadElevationGrid>(io::kLibrary, io::kReadElevationGrid);
  return read(path, options);
}

Georeference read_georeference(const std::filesystem::path& path) {
  static auto* const read =
      sibling_function<io::ReadGeoreference>(io::kLibrary, io::kReadGeoreference);
  return read(path);
}

}  // namespace columba::raster
