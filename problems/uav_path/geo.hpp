#pragma once
// The report's "geo" key: where the scenario's local frame lies on the Earth, in the generic form
// every mission writer reads (framework/campaign/include/columba/campaign/report_keys.hpp):
//
//   {"crs": C, "local_to_crs": [t0, t1, t2, t3, t4, t5], "altitude_m": A}
//
// A point (x, y, z) of the local frame (km) is the point X = t0 + t1·x + t2·y,
// Y = t3 + t4·x + t5·y of CRS C (a PROJ string or WKT, axes in east/north order), at
// A + 1000·z metres above mean sea level.
//   geo.origin [lat, lon, A]: C = "+proj=aeqd +lat_0=lat +lon_0=lon +datum=WGS84 +units=km",
//                             identity map (1 0 0 / 0 0 1 with zero offsets).
//   geo.crs "raster":         C = the raster's WKT; the map takes the scenario's placement of the
//                             cells (terrain.origin, cell_size) to the file's geotransform.

#include <nlohmann/json.hpp>

#include "model.hpp"

namespace columba::uav {

// Null when the scenario has no "geo". For geo.crs "raster", reads the file's CRS (a usage error
// naming the scenario and geo.crs when the raster states none).
nlohmann::json describe_geo(const Model& model);

}  // namespace columba::uav
