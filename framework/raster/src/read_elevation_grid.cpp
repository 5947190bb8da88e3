// Reading an elevation raster through GDAL's C++ API.

#include <cpl_error.h>
#include <cpl_vsi.h>
#include <gdal_priv.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "columba/error.hpp"
#include "columba/memory.hpp"
#include "columba/raster/elevation_grid.hpp"

namespace columba::raster {
namespace {

// Silences GDAL's default printing to stderr for this thread while a file is read, so that its
// reason reaches the user once, inside our error message.
class QuietGdalErrors {
 public:
  QuietGdalErrors() {
    CPLPushErrorHandler(CPLQuietErrorHandler);
    CPLErrorReset();
  }
  ~QuietGdalErrors() { CPLPopErrorHandler(); }
  QuietGdalErrors(const QuietGdalErrors&) = delete;
  QuietGdalErrors& operator=(const QuietGdalErrors&) = delete;
};

std::string exact_count(double count) { return std::to_string(static_cast<long long>(count)); }

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what) {
  throw usage_error("elevation raster '" + path.string() + "': " + what);
}

std::string gdal_reason(const std::string& fallback) {
  const char* message = CPLGetLastErrorMsg();
  return message != nullptr && *message != '\0' ? std::string(message) : fallback;
}

bool is_colour(GDALColorInterp interpretation) {
  switch (interpretation) {
    case GCI_Undefined:
    case GCI_GrayIndex:
      return false;
    default:
      return true;
  }
}

GDALRasterBand& elevation_band(GDALDataset& dataset, const std::filesystem::path& path, int band) {
  const int count = dataset.GetRasterCount();
  if (count == 0) fail(path, "the file holds no raster band (is it a vector file?)");
  if (band < 1 || band > count) {
    fail(path,
         "no band " + std::to_string(band) + "; the file has bands 1.." + std::to_string(count));
  }
  GDALRasterBand& b = *dataset.GetRasterBand(band);
  if (GDALDataTypeIsComplex(b.GetRasterDataType()) != 0) {
    fail(path, "band " + std::to_string(band) + " holds complex values, not heights");
  }
  if (is_colour(b.GetColorInterpretation())) {
    fail(path, "band " + std::to_string(band) + " is a colour channel (" +
                   GDALGetColorInterpretationName(b.GetColorInterpretation()) +
                   "), not elevation data");
  }
  return b;
}

GeoTransform overridden(GeoTransform t, const RasterOptions& options) {
  if (options.origin) {
    t.origin_x = (*options.origin)[0];
    t.origin_y = (*options.origin)[1];
  }
  if (options.cell_size) {
    t.cell_width = (*options.cell_size)[0];
    t.cell_height = (*options.cell_size)[1];
  }
  return t;
}

GeoTransform default_placement(const RasterOptions& options) {
  return overridden(GeoTransform{}, options);
}

GeoTransform placement(GDALDataset& dataset, const std::filesystem::path& path,
                       const RasterOptions& options) {
  // A file without a geotransform gets GDAL's default placement: unit cells from (0, 0).
  double g[6] = {0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
  if (dataset.GetGeoTransform(g) != CE_None) return default_placement(options);
  if (g[2] != 0.0 || g[4] != 0.0) fail(path, "rotated or sheared geotransforms are not supported");
  return overridden(GeoTransform{g[0], g[3], g[1], g[5]}, options);
}

// The cells a file claims are checked before they are allocated: a text grid (ESRI ASCII,
// GRASS ASCII) spends at least two bytes on a cell, a digit and a separator, so a header that
// claims more cells than its file can hold is refused at once; and no grid may need more memory
// than the machine can give (columba/memory.hpp).
void check_size(GDALDataset& dataset, GDALRasterBand& band, const std::filesystem::path& path) {
  const double rows = band.GetYSize(), columns = band.GetXSize(), cells = rows * columns;
  const std::string claimed = exact_count(rows) + " × " + exact_count(columns) + " cells";
  const std::string driver =
      dataset.GetDriver() != nullptr ? dataset.GetDriver()->GetDescription() : "";
  VSIStatBufL stat;
  if ((driver == "AAIGrid" || driver == "GRASSASCIIGrid") && VSIStatL(path.c_str(), &stat) == 0 &&
      2 * cells > static_cast<double>(stat.st_size))
    fail(path, "its header claims " + claimed + ", more than its " + std::to_string(stat.st_size) +
                   " bytes can hold (two a cell at least)");
  require_memory(cells * sizeof(double),
                 "elevation raster '" + path.string() + "' (" + claimed + ")");
}

std::vector<double> read_heights(GDALRasterBand& band, const std::filesystem::path& path,
                                 const RasterOptions& options) {
  const int columns = band.GetXSize();
  const int rows = band.GetYSize();
  std::vector<double> raw(static_cast<std::size_t>(rows) * static_cast<std::size_t>(columns));
  if (band.RasterIO(GF_Read, 0, 0, columns, rows, raw.data(), columns, rows, GDT_Float64, 0, 0,
                    nullptr) != CE_None) {
    fail(path, "cannot read the cells: " + gdal_reason("unknown GDAL error"));
  }
  int declared = 0;
  const double band_nodata = band.GetNoDataValue(&declared);
  const bool has_nodata = options.nodata.has_value() || declared != 0;
  const double nodata = options.nodata.value_or(band_nodata);
  const double band_scale = band.GetScale();
  const double band_offset = band.GetOffset();
  for (double& h : raw) {
    if ((has_nodata && h == nodata) || !std::isfinite(h)) {
      h = std::numeric_limits<double>::quiet_NaN();
    } else {
      h = (h * band_scale + band_offset) * options.scale + options.offset;
    }
  }
  return raw;
}

}  // namespace

ElevationGrid read_elevation_grid(const std::filesystem::path& path, const RasterOptions& options) {
  GDALAllRegister();
  const QuietGdalErrors quiet;
  const GDALDatasetUniquePtr dataset(
      GDALDataset::Open(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY | GDAL_OF_VERBOSE_ERROR));
  if (!dataset) fail(path, "cannot open it as a raster: " + gdal_reason("GDAL gave no reason"));
  GDALRasterBand& band = elevation_band(*dataset, path, options.band);
  const GeoTransform transform = placement(*dataset, path, options);
  check_size(*dataset, band, path);
  std::vector<double> heights = read_heights(band, path, options);
  try {
    return ElevationGrid(static_cast<std::size_t>(band.GetYSize()),
                         static_cast<std::size_t>(band.GetXSize()), std::move(heights), transform);
  } catch (const Error& e) {
    fail(path, e.what());
  }
}

}  // namespace columba::raster
