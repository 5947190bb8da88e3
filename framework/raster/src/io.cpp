// The exports of libcolumba_raster_io (io.hpp): the GDAL readers, under their aliases.

#include "io.hpp"

#include <boost/dll/alias.hpp>
#include <type_traits>

namespace columba::raster::io {
static_assert(std::is_same_v<decltype(read_elevation_grid), ReadElevationGrid>);
static_assert(std::is_same_v<decltype(read_georeference), ReadGeoreference>);
}  // namespace columba::raster::io

BOOST_DLL_ALIAS(columba::raster::read_elevation_grid, columba_raster_read_elevation_grid)
BOOST_DLL_ALIAS(columba::raster::read_georeference, columba_raster_read_georeference)
