// Reading the paths of a KML, GeoJSON or GPX file through GDAL's own drivers, so what we import
// is what every GIS reads: every LineString (a GPX route or track) of the file, in order, with
// its name and speed (a fleet's vehicles; a lone path is the first).

#include <cpl_error.h>
#include <cpl_vsi.h>
#include <gdal_priv.h>
#include <ogrsf_frmts.h>

#include <atomic>
#include <cmath>
#include <cstring>
#include <optional>
#include <vector>

#include "columba/error.hpp"
#include "format_io.hpp"
#include "mission_reader.hpp"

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

// Every LineString of the dataset, in order: the feature that holds it and its index.
struct Found {
  OGRFeatureUniquePtr feature;
  const OGRLineString* line = nullptr;
};

std::vector<Found> every_line(GDALDataset& dataset, Format format) {
  std::vector<Found> found;
  for (OGRLayer* layer : dataset.GetLayers()) {
    // The GPX driver also lists each point of a route as a layer of points; the route is the line.
    if (format == Format::kGpx && std::strcmp(layer->GetName(), "routes") != 0 &&
        std::strcmp(layer->GetName(), "tracks") != 0)
      continue;
    layer->ResetReading();
    for (OGRFeatureUniquePtr f(layer->GetNextFeature()); f; f.reset(layer->GetNextFeature()))
      if (const OGRLineString* line = line_of(f->GetGeometryRef()))
        found.push_back({std::move(f), line});
  }
  return found;
}

// A field of the feature as text, or empty when it has none: KML's Placemark "Name", GeoJSON's
// and GPX's "name".
std::string text_field(const OGRFeature& feature, const char* name) {
  const int field = feature.GetFieldIndex(name);
  if (field < 0 || !feature.IsFieldSetAndNotNull(field)) return "";
  return feature.GetFieldAsString(field);
}

// The path's speed (m/s): the KML Data, GeoJSON property or GPX extension speed_mps, whose text
// check_numbers has held to the strict rules already.
std::optional<double> speed_field(const OGRFeature& feature, Format format) {
  const std::string name =
      format == Format::kGpx ? std::string("columba_") + kSpeedKey : std::string(kSpeedKey);
  const int field = feature.GetFieldIndex(name.c_str());
  if (field < 0 || !feature.IsFieldSetAndNotNull(field)) return std::nullopt;
  return feature.GetFieldAsDouble(field);
}

// The line's point i, checked before the GeoJSON height goes through the geoid.
ImportedVertex vertex(const MissionReader& reader, const OGRLineString& line, int i, Format format,
                      AltitudeReference ref, const std::string& path) {
  ImportedVertex v = reader.vertex("point " + std::to_string(i) + " of " + path, line.getY(i),
                                   line.getX(i), line.getZ(i), ref);
  if (format == Format::kGeoJson) {  // RFC 7946 heights are ellipsoidal
    v.height_m = amsl_from_ellipsoidal(v.latitude_deg, v.longitude_deg, v.height_m);
    v.reference = AltitudeReference::kAmsl;
  }
  return v;
}

// GDAL's messages are kept, not printed, for this thread while a file is read: the reason
// reaches the user once, inside our message.
class QuietGdal {
 public:
  QuietGdal() {
    CPLPushErrorHandler(CPLQuietErrorHandler);
    CPLErrorReset();
  }
  ~QuietGdal() { CPLPopErrorHandler(); }
  QuietGdal(const QuietGdal&) = delete;
  QuietGdal& operator=(const QuietGdal&) = delete;

  // GDAL's last message, ": REASON", with the in-memory file's name put back to the user's.
  static std::string reason(const std::string& memory_name, const std::string& file) {
    const char* message = CPLGetLastErrorMsg();
    if (message == nullptr || *message == '\0') return "";
    std::string text = message;
    for (auto at = text.find(memory_name); at != std::string::npos;
         at = text.find(memory_name, at + file.size()))
      text.replace(at, memory_name.size(), file);
    return ": " + text;
  }
};

// The text as a file of GDAL's in-memory file system, for as long as this lives.
class MemoryFile {
 public:
  MemoryFile(const std::string& text, Format format) {
    static std::atomic<unsigned long> count{0};
    name_ = "/vsimem/columba_mission_" + std::to_string(++count) + extension(format);
    VSIFCloseL(VSIFileFromMemBuffer(name_.c_str(),
                                    reinterpret_cast<GByte*>(const_cast<char*>(text.data())),
                                    static_cast<vsi_l_offset>(text.size()), FALSE));
  }
  ~MemoryFile() { VSIUnlink(name_.c_str()); }
  MemoryFile(const MemoryFile&) = delete;
  MemoryFile& operator=(const MemoryFile&) = delete;

  const std::string& name() const { return name_; }

 private:
  std::string name_;
};

void check_numbers(const MissionReader& reader, const std::string& text, Format format) {
  if (format == Format::kKml) check_kml_numbers(reader, text);
  if (format == Format::kGpx) check_gpx_numbers(reader, text);
  if (format == Format::kGeoJson) check_geojson_numbers(reader, text);
}

}  // namespace

std::vector<ImportedPath> read_with_ogr(const std::string& file, const std::string& text,
                                        Format format) {
  const MissionReader reader(file);
  check_numbers(reader, text, format);
  GDALAllRegister();
  const char* const drivers[] = {driver_of(format), nullptr};
  // The GPX driver reads a route's <extensions> (the speed) only when asked.
  const char* const open_options[] = {"USE_EXTENSIONS=YES", nullptr};
  const GpxElevationsAsZ elevations;
  const QuietGdal quiet;
  const MemoryFile memory(text, format);
  GDALDatasetUniquePtr dataset(GDALDataset::Open(memory.name().c_str(),
                                                 GDAL_OF_VECTOR | GDAL_OF_READONLY, drivers,
                                                 format == Format::kGpx ? open_options : nullptr));
  if (!dataset)
    fail(file, std::string("GDAL's ") + drivers[0] + " driver cannot open it" +
                   quiet.reason(memory.name(), file));
  const std::vector<Found> lines = every_line(*dataset, format);
  if (lines.empty())
    fail(file, "holds no LineString (the path)" + quiet.reason(memory.name(), file));
  std::vector<ImportedPath> paths;
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const Found& found = lines[k];
    ImportedPath path;
    path.name = text_field(*found.feature, format == Format::kKml ? "Name" : "name");
    path.item = "path " + std::to_string(k) + (path.name.empty() ? "" : " ('" + path.name + "')");
    if (!found.line->Is3D())
      fail(file, path.item + ": the path has no altitudes (a 2-D LineString)");
    const AltitudeReference ref =
        format == Format::kKml ? kml_reference(file, *found.feature) : AltitudeReference::kAmsl;
    for (int i = 0; i < found.line->getNumPoints(); ++i)
      path.vertices.push_back(
          vertex(reader, *found.line, i, format, ref, lines.size() == 1 ? "the path" : path.item));
    path.speed_mps = speed_field(*found.feature, format);
    paths.push_back(std::move(path));
  }
  return paths;
}

}  // namespace columba::mission
