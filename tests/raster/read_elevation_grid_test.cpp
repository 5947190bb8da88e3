// Reading rasters through GDAL: a small GeoTIFF written here and read back, and files that are
// not elevation rasters.

#include <gdal_priv.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "columba/error.hpp"
#include "columba/raster/elevation_grid.hpp"
#include "test_support.hpp"

namespace columba::raster {
namespace {

constexpr int kRows = 3;
constexpr int kColumns = 4;
constexpr double kNodata = -9999.0;

// Raw cell values, row-major; cell (2, 0) is nodata.
std::vector<float> raw_cells() {
  return {10.0F,
          11.0F,
          12.5F,
          13.0F,  //
          20.0F,
          21.0F,
          22.0F,
          23.0F,  //
          static_cast<float>(kNodata),
          31.0F,
          32.0F,
          33.25F};
}

struct TiffSpec {
  bool georeferenced = true;
  double band_scale = 1.0;
  double band_offset = 0.0;
  int bands = 1;
  bool rgb = false;
};

void write_tiff(const std::filesystem::path& path, const TiffSpec& spec) {
  GDALAllRegister();
  GDALDriver* driver = GetGDALDriverManager()->GetDriverByName("GTiff");
  ASSERT_NE(driver, nullptr);
  char** create_options = nullptr;
  if (spec.rgb) create_options = CSLSetNameValue(create_options, "PHOTOMETRIC", "RGB");
  GDALDataset* dataset = driver->Create(path.c_str(), kColumns, kRows, spec.bands,
                                        spec.rgb ? GDT_Byte : GDT_Float32, create_options);
  CSLDestroy(create_options);
  ASSERT_NE(dataset, nullptr);
  if (spec.georeferenced) {
    double transform[6] = {500.0, 2.0, 0.0, 100.0, 0.0, -5.0};
    dataset->SetGeoTransform(transform);
  }
  auto cells = raw_cells();
  for (int b = 1; b <= spec.bands; ++b) {
    GDALRasterBand* band = dataset->GetRasterBand(b);
    if (!spec.rgb) {
      band->SetNoDataValue(kNodata);
      band->SetScale(spec.band_scale);
      band->SetOffset(spec.band_offset);
    }
    ASSERT_EQ(band->RasterIO(GF_Write, 0, 0, kColumns, kRows, cells.data(), kColumns, kRows,
                             GDT_Float32, 0, 0, nullptr),
              CE_None);
  }
  GDALClose(dataset);
}

std::string error_of(const std::filesystem::path& path, const RasterOptions& options = {}) {
  try {
    read_elevation_grid(path, options);
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "reading " << path << " did not throw";
  return {};
}

TEST(ReadElevationGrid, ReadsCellsGeotransformAndNodata) {
  const test::TempDir dir("raster_read");
  write_tiff(dir / "dem.tif", {});
  const ElevationGrid grid = read_elevation_grid(dir / "dem.tif");
  ASSERT_EQ(grid.rows(), 3u);
  ASSERT_EQ(grid.columns(), 4u);
  EXPECT_DOUBLE_EQ(grid.cell(0, 2), 12.5);
  EXPECT_DOUBLE_EQ(grid.cell(2, 3), 33.25);
  EXPECT_TRUE(grid.is_nodata(2, 0));
  EXPECT_EQ(grid.transform().origin_x, 500.0);
  EXPECT_EQ(grid.transform().origin_y, 100.0);
  EXPECT_EQ(grid.transform().cell_width, 2.0);
  EXPECT_EQ(grid.transform().cell_height, -5.0);
  // Centres: x = 501, 503, 505, 507; y = 97.5, 92.5, 87.5. Midway between cells (0, 1), (0, 2),
  // (1, 1), (1, 2): the mean of 11, 12.5, 21, 22; x slope (12.5 + 22 - 11 - 21) / 2 / 2 units.
  const auto s = grid.sample(504.0, 95.0);
  ASSERT_TRUE(s.has_value());
  EXPECT_DOUBLE_EQ(s->height, (11.0 + 12.5 + 21.0 + 22.0) / 4.0);
  EXPECT_DOUBLE_EQ(s->dh_dx, ((12.5 - 11.0) + (22.0 - 21.0)) / 2.0 / 2.0);
  EXPECT_DOUBLE_EQ(s->dh_dy, ((21.0 - 11.0) + (22.0 - 12.5)) / 2.0 / -5.0);
  EXPECT_FALSE(grid.height(501.5, 88.0).has_value());  // next to the nodata cell
}

TEST(ReadElevationGrid, AppliesTheBandScalingThenTheRequestedOne) {
  const test::TempDir dir("raster_scale");
  write_tiff(dir / "dem.tif", {.band_scale = 2.0, .band_offset = 1.0});
  RasterOptions options;
  options.scale = 0.001;
  options.offset = 5.0;
  const ElevationGrid grid = read_elevation_grid(dir / "dem.tif", options);
  EXPECT_DOUBLE_EQ(grid.cell(0, 0), (10.0 * 2.0 + 1.0) * 0.001 + 5.0);
  EXPECT_TRUE(grid.is_nodata(2, 0));  // nodata is matched on the raw value
}

TEST(ReadElevationGrid, OriginAndCellSizeCanBeOverridden) {
  const test::TempDir dir("raster_override");
  write_tiff(dir / "dem.tif", {});
  RasterOptions options;
  options.origin = std::array{0.0, 0.0};
  options.cell_size = std::array{1.0, 1.0};
  options.nodata = 33.25;
  const ElevationGrid grid = read_elevation_grid(dir / "dem.tif", options);
  EXPECT_EQ(grid.transform().cell_height, 1.0);
  EXPECT_DOUBLE_EQ(*grid.height(0.5, 0.5), 10.0);
  EXPECT_DOUBLE_EQ(*grid.height(1.0, 1.0), (10.0 + 11.0 + 20.0 + 21.0) / 4.0);
  EXPECT_TRUE(grid.is_nodata(2, 3));
  EXPECT_FALSE(grid.is_nodata(2, 0));  // the override replaces the declared nodata value
}

TEST(ReadElevationGrid, AFileWithoutGeotransformGetsUnitCellsFromTheOrigin) {
  const test::TempDir dir("raster_plain");
  write_tiff(dir / "plain.tif", {.georeferenced = false});
  const ElevationGrid grid = read_elevation_grid(dir / "plain.tif");
  EXPECT_EQ(grid.transform().origin_x, 0.0);
  EXPECT_EQ(grid.transform().origin_y, 0.0);
  EXPECT_EQ(grid.transform().cell_width, 1.0);
  EXPECT_EQ(grid.transform().cell_height, 1.0);
  EXPECT_DOUBLE_EQ(*grid.height(3.5, 1.5), 23.0);
}

TEST(ReadElevationGrid, AMissingFileNamesTheFileAndTheReason) {
  const test::TempDir dir("raster_missing");
  const std::string message = error_of(dir / "nowhere.tif");
  EXPECT_NE(message.find("nowhere.tif"), std::string::npos) << message;
  EXPECT_NE(message.find("No such file"), std::string::npos) << message;
}

TEST(ReadElevationGrid, ATextFileIsNotARaster) {
  const test::TempDir dir("raster_text");
  test::write_file(dir / "notes.txt", "these are not heights\n");
  const std::string message = error_of(dir / "notes.txt");
  EXPECT_NE(message.find("notes.txt"), std::string::npos) << message;
  EXPECT_NE(message.find("not recognized"), std::string::npos) << message;
}

TEST(ReadElevationGrid, ColourImagesAndMissingBandsAreRefused) {
  const test::TempDir dir("raster_colour");
  write_tiff(dir / "photo.tif", {.bands = 3, .rgb = true});
  const std::string colour = error_of(dir / "photo.tif");
  EXPECT_NE(colour.find("photo.tif"), std::string::npos) << colour;
  EXPECT_NE(colour.find("colour channel (Red)"), std::string::npos) << colour;
  write_tiff(dir / "dem.tif", {});
  RasterOptions options;
  options.band = 2;
  const std::string band = error_of(dir / "dem.tif", options);
  EXPECT_NE(band.find("no band 2; the file has bands 1..1"), std::string::npos) << band;
}

TEST(ReadElevationGrid, AHeaderClaimingMoreCellsThanItsFileHoldsIsRefusedBeforeAllocating) {
  const test::TempDir dir("raster_claims");
  test::write_file(dir / "big.asc",
                   "ncols 100000\nnrows 100000\nxllcorner 0\nyllcorner 0\ncellsize 1\n1 2\n3 4\n");
  const std::string message = error_of(dir / "big.asc");
  EXPECT_NE(message.find("big.asc': its header claims 100000 × 100000 cells, more than its"),
            std::string::npos)
      << message;
}

TEST(ReadElevationGrid, AGridBeyondTheMemoryLimitIsRefused) {
  const test::TempDir dir("raster_memory");
  test::write_file(dir / "small.asc",
                   "ncols 2\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 1\n1 2\n3 4\n");
  ::setenv("COLUMBA_MEMORY_LIMIT", "16", 1);
  const std::string message = error_of(dir / "small.asc");
  ::unsetenv("COLUMBA_MEMORY_LIMIT");
  EXPECT_NE(message.find("elevation raster '" + (dir / "small.asc").string() +
                         "' (2 × 2 cells) would need about"),
            std::string::npos)
      << message;
}

}  // namespace
}  // namespace columba::raster
