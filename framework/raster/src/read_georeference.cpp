// Reading a raster's CRS and geotransform through GDAL's C++ API.

#include <cpl_error.h>
#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include "columba/error.hpp"
#include "columba/raster/georeference.hpp"

namespace columba::raster {
namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what) {
  throw usage_error("elevation raster '" + path.string() + "': " + what);
}

std::string crs_wkt(GDALDataset& dataset, const std::filesystem::path& path) {
  const OGRSpatialReference* crs = dataset.GetSpatialRef();
  if (crs == nullptr || crs->IsEmpty())
    fail(path, "states no coordinate reference system, so it cannot place a scenario on the Earth");
  char* text = nullptr;
  const char* const options[] = {"FORMAT=WKT2_2019", nullptr};
  if (crs->exportToWkt(&text, options) != OGRERR_NONE || text == nullptr) {
    CPLFree(text);
    fail(path, "its coordinate reference system cannot be written as WKT");
  }
  std::string wkt(text);
  CPLFree(text);
  return wkt;
}

GeoTransform file_transform(GDALDataset& dataset, const std::filesystem::path& path) {
  double g[6] = {0, 1, 0, 0, 0, 1};
  if (dataset.GetGeoTransform(g) != CE_None)
    fail(path, "states no geotransform, so its cells have no place on the Earth");
  if (g[2] != 0.0 || g[4] != 0.0) fail(path, "rotated or sheared geotransforms are not supported");
  return {g[0], g[3], g[1], g[5]};
}

}  // namespace

Georeference read_georeference(const std::filesystem::path& path) {
  GDALAllRegister();
  CPLPushErrorHandler(CPLQuietErrorHandler);
  CPLErrorReset();
  const GDALDatasetUniquePtr dataset(
      GDALDataset::Open(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY));
  CPLPopErrorHandler();
  if (!dataset) fail(path, "cannot open it as a raster");
  return {crs_wkt(*dataset, path), file_transform(*dataset, path)};
}

}  // namespace columba::raster
