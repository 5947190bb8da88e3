#pragma once
// Terrain from an elevation raster (columba_raster, read through GDAL): bilinear heights and
// gradients between cell centres.
//
// Where the raster says nothing — outside the rectangle of its cell centres, or next to a nodata
// cell — the terrain is a wall: height `wall` (the model passes max(z_max, start z, goal z) + 1,
// above every altitude a path can reach), rising by 1 per km of horizontal distance outside the
// rectangle. A check point there is therefore always a violation, of at least 1 + clearance, and
// its gradient leads back over the raster. The wall is flat (zero gradient) over nodata holes.

#include <string>

#include "columba/raster/elevation_grid.hpp"
#include "scenario.hpp"
#include "terrain.hpp"

namespace columba::uav {

class RasterTerrain final : public Terrain {
 public:
  RasterTerrain(raster::ElevationGrid grid, double wall);

  void heights(std::size_t n, const double* x, const double* y, double* z, double* dzdx,
               double* dzdy) const override;
  bool defined_at(double x, double y) const override;

  const raster::ElevationGrid& grid() const { return grid_; }
  double wall() const { return wall_; }

 private:
  raster::ElevationGrid grid_;
  raster::Extent extent_;
  double wall_;
};

// Reads the raster of spec. A file GDAL cannot read as elevations, or a height (the file's value
// · scale + offset) beyond ±kMaxScenarioLength, is a usage error naming the scenario, the key
// terrain.raster, the file and GDAL's reason or the cell.
raster::ElevationGrid read_raster_terrain(const RasterTerrainSpec& spec, const std::string& source);

}  // namespace columba::uav
