#include "spso_test_terrain.hpp"

#include <gdal_priv.h>
#include <gtest/gtest.h>

#include <vector>

#include "test_support.hpp"

namespace columba::spso::test {

void write_terrain(const std::filesystem::path& path, int rows, int columns,
                   const std::function<float(int row, int column)>& height) {
  std::vector<float> cells;
  cells.reserve(static_cast<std::size_t>(rows) * static_cast<std::size_t>(columns));
  for (int r = 1; r <= rows; ++r) {
    for (int c = 1; c <= columns; ++c) cells.push_back(height(r, c));
  }
  GDALAllRegister();
  GDALDriver* driver = GetGDALDriverManager()->GetDriverByName("GTiff");
  ASSERT_NE(driver, nullptr);
  GDALDataset* dataset = driver->Create(path.c_str(), columns, rows, 1, GDT_Float32, nullptr);
  ASSERT_NE(dataset, nullptr);
  ASSERT_EQ(dataset->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, columns, rows, cells.data(),
                                                columns, rows, GDT_Float32, 0, 0, nullptr),
            CE_None);
  GDALClose(dataset);
}

std::shared_ptr<Problem> make_spso(const nlohmann::json& options) {
  return columba::test::bundled_registry().make_problem("spso_uav", options);
}

Vector nodes(std::initializer_list<double> x, std::initializer_list<double> y,
             std::initializer_list<double> z) {
  Vector v(static_cast<Eigen::Index>(x.size() + y.size() + z.size()));
  Eigen::Index i = 0;
  for (const auto* block : {&x, &y, &z}) {
    for (double value : *block) v[i++] = value;
  }
  return v;
}

}  // namespace columba::spso::test
