#pragma once
// Where a raster file lies on the Earth: its coordinate reference system and its own
// geotransform, as the file states them (read through GDAL), untouched by the placement
// overrides of RasterOptions. A scenario that plans in the raster's pixel grid maps its local
// frame to the Earth through these two: a local point ↔ a fractional cell ↔ the CRS point of
// that cell.

#include <filesystem>
#include <string>

#include "columba/raster/elevation_grid.hpp"

namespace columba::raster {

struct Georeference {
  // The file's CRS as OGC WKT (WKT2 2019, as GDAL exports it): any CRS PROJ knows.
  std::string crs_wkt;
  // The file's geotransform (no rotation: read_elevation_grid refuses rotated ones too).
  GeoTransform transform;
};

// Reads the CRS and geotransform of the raster at path. A usage error naming the file when it
// cannot be opened, states no CRS or no geotransform, or has a rotated one.
Georeference read_georeference(const std::filesystem::path& path);

}  // namespace columba::raster
