#pragma once
// Terrain from an elevation raster (columba_raster, read through GDAL): bilinear heights and
// gradients between cell centres, and the exact highest point under a segment.
//
// Where the raster says nothing — outside the rectangle of its cell centres, or next to a nodata
// cell — the terrain is a wall: height `wall` (the model passes max(z_max, start z, goal z) + 1,
// above every altitude a path can reach), rising by 1 per km of horizontal distance outside the
// rectangle. A check point there is therefore always a violation, of at least 1 + clearance, and
// its gradient leads back over the raster. The wall is flat (zero gradient) over nodata holes.

#include <string>
#include <vector>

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
  // Exact over the raster: on each bilinear patch the segment crosses, the height above the
  // segment's line is a quadratic in t, maximal at an end of the patch's piece or at the
  // quadratic's vertex; a piece's end inside the segment is a line of cell centres, a crease of
  // the terrain. Pieces that the pyramid (bound_over) shows cannot hold the peak are not visited.
  // Where the segment crosses the wall (off the raster, over nodata), a point inside it.
  SegmentPeak highest_point(const double* a, const double* b, double floor) const override;
  // From a pyramid of patch maxima (a patch's bilinear heights lie within its four cells'):
  // at most four of its entries, at the level where the rectangle spans two of them a side.
  // +∞ where the rectangle leaves the raster or touches nodata.
  double bound_over(double x0, double x1, double y0, double y1) const override;

  const raster::ElevationGrid& grid() const { return grid_; }
  double wall() const { return wall_; }

 private:
  raster::ElevationGrid grid_;
  raster::Extent extent_;
  double wall_;
  // Level L holds the maxima of blocks of 2^L × 2^L patches, row-major, +∞ over nodata.
  struct Level {
    std::size_t rows, columns;
    std::vector<double> maxima;
  };
  std::vector<Level> pyramid_;
  // The bound of bound_over() on a rectangle of grid coordinates (cell centres on the integers).
  double bound_on_patches(double u_lo, double u_hi, double v_lo, double v_hi) const;
};

// Reads the raster of spec. A file GDAL cannot read as elevations, or a height (the file's value
// · scale + offset) beyond ±kMaxScenarioLength, is a usage error naming the scenario, the key
// terrain.raster, the file and GDAL's reason or the cell.
raster::ElevationGrid read_raster_terrain(const RasterTerrainSpec& spec, const std::string& source);

}  // namespace columba::uav
