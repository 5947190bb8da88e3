#pragma once
// The entry points libcolumba_raster_io exports, under these aliases, with these signatures:
// loader.cpp (what the plugins link) calls them; io.cpp exports them
// (columba/internal/sibling_library.hpp).

#include "columba/raster/elevation_grid.hpp"
#include "columba/raster/georeference.hpp"

namespace columba::raster::io {

inline constexpr const char* kLibrary = "libcolumba_raster_io.so";
inline constexpr const char* kReadElevationGrid = "columba_raster_read_elevation_grid";
inline constexpr const char* kReadGeoreference = "columba_raster_read_georeference";

using ReadElevationGrid = ElevationGrid(const std::filesystem::path&, const RasterOptions&);
using ReadGeoreference = Georeference(const std::filesystem::path&);

}  // namespace columba::raster::io
