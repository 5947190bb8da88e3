// Reading the path of a KML, GeoJSON or GPX file through GDAL's own drivers, so what we import
// is what every GIS reads: the first LineString (a GPX route or track) of the file.

#include <cpl_error.h>
#include <gdal_priv.h>
#include <ogrsf_frmts.h>

#include <cmath>
#include <cstring>
#include <optional>

#include "columba/error.hpp"
#include "format_io.hpp"

namespace columba::mission {

namespace {

[[noreturn]] void fail(const std::string& file, const std::string& what) {
  throw usage_error("mission '" + file + "': " + what);
}

// GDAL's GPX driver makes <ele> the Z of a route only under the configuration option
// GPX_ELE_AS_25D; set for this thread while a file is read, then put back.
class GpxElevationsAsZ {
 public:
  GpxElevationsAsZ() {
    const char* old = CPLGetThreadLocalConfigOption("GPX_ELE_AS_25D", nullptr);
    if (old != nullptr) old_ = old;
    CPLSetThreadLocalConfigOption("GPX_ELE_AS_25D", "YES");
  }
  ~GpxElevationsAsZ() {
    CPLSetThreadLocalConfigOption("GPX_ELE_AS_25D", old_ ? old_->c_str() : nullptr);
  }
  GpxElevationsAsZ(const GpxElevationsAsZ&) = delete;
  GpxElevationsAsZ& operator=(const GpxElevationsAsZ&) = delete;

 private:
  std::optional<std::string> old_;
};

const char* driver_of(Format format) {
  switch (format) {
    case Format::kKml:
      return "LIBKML";  // the driver that reports each placemark's altitudeMode
    case Format::kGeoJson:
      return "GeoJSON";
    case Format::kGpx:
      return "GPX";
    default:
      return "";
  }
}

const OGRLineString* line_of(const OGRGeometry* g) {
  if (g == nullptr) return nullptr;
  const auto type = wkbFlatten(g->getGeometryType());
  if (type == wkbLineString) return g->toLineString();
  if (type == wkbMultiLineString && g->toMultiLineString()->getNumGeometries() == 1)
    return g->toMultiLineString()->getGeometryRef(0);
  return nullptr;
}

// KML's altitudeMode of the placemark: absolute is AMSL, relativeToGround is above terrain;
// clampToGround (KML's default) has no altitude to read.
AltitudeReference kml_reference(const std::string& file, const OGRFeature& feature) {
  const int field = feature.GetFieldIndex("altitudeMode");
  const std::string mode = field >= 0 && feature.IsFieldSetAndNotNull(field)
                               ? feature.GetFieldAsString(field)
                               : "clampToGround";
  if (mode == "absolute") return AltitudeReference::kAmsl;
  if (mode == "relativeToGround") return AltitudeReference::kTerrain;
  fail(file, "the LineString's altitudeMode is " + mode +
                 "; only absolute and relativeToGround carry the path's altitudes");
}

struct Found {
  OGRFeatureUniquePtr feature;
  const OGRLineString* line = nullptr;
};

Found first_line(GDALDataset& dataset, Format format) {
  for (OGRLayer* layer : dataset.GetLayers()) {
    // The GPX driver also lists each point of a route as a layer of points; the route is the line.
    if (format == Format::kGpx && std::strcmp(layer->GetName(), "routes") != 0 &&
        std::strcmp(layer->GetName(), "tracks") != 0)
      continue;
    layer->ResetReading();
    for (OGRFeatureUniquePtr f(layer->GetNextFeature()); f; f.reset(layer->GetNextFeature()))
      if (const OGRLineString* line = line_of(f->GetGeometryRef())) return {std::move(f), line};
  }
  return {};
}

ImportedVertex vertex(const OGRLineString& line, int i, Format format, AltitudeReference ref) {
  ImportedVertex v{line.getY(i), line.getX(i), line.getZ(i), ref};
  if (format == Format::kGeoJson) {  // RFC 7946 heights are ellipsoidal
    v.height_m = amsl_from_ellipsoidal(v.latitude_deg, v.longitude_deg, v.height_m);
    v.reference = AltitudeReference::kAmsl;
  }
  return v;
}

}  // namespace

ImportedPath read_with_ogr(const std::string& file, Format format) {
  GDALAllRegister();
  const char* const drivers[] = {driver_of(format), nullptr};
  const GpxElevationsAsZ elevations;
  CPLPushErrorHandler(CPLQuietErrorHandler);
  CPLErrorReset();
  GDALDatasetUniquePtr dataset(
      GDALDataset::Open(file.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY, drivers));
  const std::string reason = CPLGetLastErrorMsg();
  CPLPopErrorHandler();
  if (!dataset)
    fail(file, std::string("GDAL's ") + drivers[0] + " driver cannot open it" +
                   (reason.empty() ? "" : ": " + reason));
  const Found found = first_line(*dataset, format);
  if (found.line == nullptr) fail(file, "holds no LineString (the path)");
  if (!found.line->Is3D()) fail(file, "the path has no altitudes (a 2-D LineString)");
  const AltitudeReference ref =
      format == Format::kKml ? kml_reference(file, *found.feature) : AltitudeReference::kAmsl;
  ImportedPath path;
  for (int i = 0; i < found.line->getNumPoints(); ++i)
    path.vertices.push_back(vertex(*found.line, i, format, ref));
  return path;
}

}  // namespace columba::mission
