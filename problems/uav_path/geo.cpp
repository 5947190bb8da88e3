#include "geo.hpp"

#include <charconv>

#include "columba/error.hpp"
#include "columba/raster/georeference.hpp"
#include "raster_terrain.hpp"

namespace columba::uav {

namespace {

// Shortest round-trip decimal, so the PROJ string names the origin the scenario gave, bit for bit.
std::string exact(double value) {
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
  return std::string(buffer, end);
}

nlohmann::json aeqd_frame(const GeoSpec& geo) {
  return {{"crs", "+proj=aeqd +lat_0=" + exact(geo.latitude_deg) + " +lon_0=" +
                      exact(geo.longitude_deg) + " +datum=WGS84 +units=km +no_defs +type=crs"},
          {"local_to_crs", {0.0, 1.0, 0.0, 0.0, 0.0, 1.0}},
          {"altitude_m", geo.altitude_m}};
}

// Local → cell: column = (x − ox)/cw; cell → CRS: X = gx + column·gw (and the same in y).
nlohmann::json raster_frame(const Model& m, const GeoSpec& geo) {
  const auto& spec = std::get<RasterTerrainSpec>(m.scenario.terrain);
  raster::Georeference file;
  try {
    file = raster::read_georeference(spec.file);
  } catch (const Error& e) {
    throw usage_error("scenario '" + m.scenario.source + "': key 'geo.crs': " + e.what());
  }
  const auto& raster_terrain = dynamic_cast<const RasterTerrain&>(*m.terrain);
  const raster::GeoTransform& local = raster_terrain.grid().transform();
  const raster::GeoTransform& crs = file.transform;
  const double sx = crs.cell_width / local.cell_width;
  const double sy = crs.cell_height / local.cell_height;
  return {
      {"crs", file.crs_wkt},
      {"local_to_crs",
       {crs.origin_x - local.origin_x * sx, sx, 0.0, crs.origin_y - local.origin_y * sy, 0.0, sy}},
      {"altitude_m", geo.altitude_m}};
}

}  // namespace

nlohmann::json describe_geo(const Model& model) {
  if (!model.scenario.geo) return nullptr;
  const GeoSpec& geo = *model.scenario.geo;
  return geo.raster_crs ? raster_frame(model, geo) : aeqd_frame(geo);
}

}  // namespace columba::uav
