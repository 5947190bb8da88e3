#include "columba/mission/geodesy.hpp"

#include <proj.h>

#include <cmath>

#include "columba/error.hpp"
#include "format_io.hpp"

namespace columba::mission {

namespace {

// One PROJ context per transformation: PROJ objects are not thread-safe, and a context carries
// the error state its calls report.
struct Transformation {
  PJ_CONTEXT* context = nullptr;
  PJ* operation = nullptr;
  std::string crs;  // what messages name: the CRS, or the grid

  // PROJ's own log is silenced: its reason reaches the user once, inside our message.
  explicit Transformation(std::string name) : context(proj_context_create()), crs(std::move(name)) {
    proj_log_level(context, PJ_LOG_NONE);
  }
  ~Transformation() {
    if (operation != nullptr) proj_destroy(operation);
    proj_context_destroy(context);
  }
  Transformation(const Transformation&) = delete;
  Transformation& operator=(const Transformation&) = delete;

  std::string reason(int error) const {
    const char* text = proj_context_errno_string(context, error);
    return text != nullptr && *text != '\0' ? text : "no reason given";
  }
  std::string reason() const { return reason(proj_context_errno(context)); }

  PJ_COORD run(PJ_DIRECTION direction, PJ_COORD in, const std::string& what) const {
    proj_errno_reset(operation);
    const PJ_COORD out = proj_trans(operation, direction, in);
    const int error = proj_errno(operation);
    if (error != 0 || !std::isfinite(out.v[0]) || !std::isfinite(out.v[1]) ||
        !std::isfinite(out.v[2]))
      throw Error("PROJ cannot transform " + what + " through " + crs + ": " +
                  (error != 0 ? reason(error) : "the result is not finite"));
    return out;
  }
};

// (t0 + t1·x + t2·y, t3 + t4·x + t5·y) and its inverse, as GDAL's GDALInvGeoTransform.
void apply(const double* t, double x, double y, double& X, double& Y) {
  X = t[0] + t[1] * x + t[2] * y;
  Y = t[3] + t[4] * x + t[5] * y;
}

bool invert(const double* t, double* inverse) {
  const double det = t[1] * t[5] - t[2] * t[4];
  if (!std::isfinite(det) || det == 0) return false;
  inverse[1] = t[5] / det;
  inverse[2] = -t[2] / det;
  inverse[4] = -t[4] / det;
  inverse[5] = t[1] / det;
  inverse[0] = -(inverse[1] * t[0] + inverse[2] * t[3]);
  inverse[3] = -(inverse[4] * t[0] + inverse[5] * t[3]);
  return true;
}

// A CRS as messages name it: its text, or the name in a long WKT's first quotes.
std::string crs_name(const std::string& crs) {
  constexpr std::size_t kLongest = 100;
  if (crs.size() <= kLongest) return crs;
  const std::size_t open = crs.find('"'), close = crs.find('"', open + 1);
  if (open != std::string::npos && close != std::string::npos && close - open <= kLongest)
    return crs.substr(open + 1, close - open - 1);
  return crs.substr(0, kLongest) + "...";
}

const Transformation& geoid() {
  // Built once per thread: the grid is opened on first use and kept.
  thread_local const std::unique_ptr<Transformation> shift = [] {
    auto t = std::make_unique<Transformation>("the EGM96 geoid grid egm96_15.gtx");
    t->operation = proj_create(t->context, "+proj=vgridshift +grids=egm96_15.gtx +multiplier=1");
    if (t->operation == nullptr)
      throw Error(
          "PROJ cannot open the EGM96 geoid grid egm96_15.gtx (Debian package proj-data): " +
          t->reason());
    return t;
  }();
  return *shift;
}

double shifted(double latitude_deg, double longitude_deg, double height, PJ_DIRECTION direction) {
  const PJ_COORD in = proj_coord(proj_torad(longitude_deg), proj_torad(latitude_deg), height, 0);
  return geoid()
      .run(direction, in,
           "the height " + exact(height) + " m at latitude " + exact(latitude_deg) +
               ", longitude " + exact(longitude_deg))
      .xyz.z;
}

}  // namespace

struct LocalFrame::Proj : Transformation {
  Proj() : Transformation("the local frame's CRS") {}
};

LocalFrame::LocalFrame(const nlohmann::json& geo, const std::string& where)
    : proj_(std::make_unique<Proj>()) {
  const auto fail = [&](const std::string& what) {
    return usage_error(where + ": key 'geo': " + what);
  };
  if (!geo.is_object() || !geo.contains("crs") || !geo["crs"].is_string() ||
      !geo.contains("local_to_crs") || !geo["local_to_crs"].is_array() ||
      geo["local_to_crs"].size() != 6 || !geo.contains("altitude_m") ||
      !geo["altitude_m"].is_number())
    throw fail("expected {\"crs\": TEXT, \"local_to_crs\": [6 numbers], \"altitude_m\": NUMBER}");
  for (int i = 0; i < 6; ++i) {
    if (!geo["local_to_crs"][i].is_number()) throw fail("local_to_crs holds a non-number");
    affine_[i] = geo["local_to_crs"][i].get<double>();
  }
  // As a scenario's geo.origin altitude: from the deepest trench to the top of the stratosphere.
  const double altitude = geo["altitude_m"].get<double>();
  if (!(altitude >= -11000 && altitude <= 50000))
    throw fail("altitude_m must be in [-11000, 50000] (got " + exact(altitude) + ")");
  if (!invert(affine_, inverse_)) throw fail("local_to_crs is not invertible");
  altitude_m_ = altitude;
  const std::string crs = geo["crs"].get<std::string>();
  proj_->crs = "the CRS '" + crs_name(crs) + "'";
  PJ* raw = proj_create_crs_to_crs(proj_->context, crs.c_str(), "EPSG:4326", nullptr);
  if (raw == nullptr) throw fail("PROJ does not know the CRS '" + crs + "': " + proj_->reason());
  // Longitude first, east-north first, whatever the CRSs' authorities say.
  proj_->operation = proj_normalize_for_visualization(proj_->context, raw);
  proj_destroy(raw);
  if (proj_->operation == nullptr) throw fail("PROJ cannot order the axes: " + proj_->reason());
}

LocalFrame::~LocalFrame() = default;
LocalFrame::LocalFrame(LocalFrame&&) noexcept = default;
LocalFrame& LocalFrame::operator=(LocalFrame&&) noexcept = default;

Geodetic LocalFrame::to_geodetic(const Eigen::Vector3d& local) const {
  double X = 0, Y = 0;
  apply(affine_, local.x(), local.y(), X, Y);
  const PJ_COORD out = proj_->run(
      PJ_FWD, proj_coord(X, Y, 0, 0),
      "the local point (" + exact(local.x()) + ", " + exact(local.y()) + ") km to WGS 84");
  return {out.xy.y, out.xy.x, altitude_m_ + 1000.0 * local.z()};
}

Eigen::Vector3d LocalFrame::to_local(const Geodetic& point) const {
  const PJ_COORD out = proj_->run(PJ_INV, proj_coord(point.longitude_deg, point.latitude_deg, 0, 0),
                                  "latitude " + exact(point.latitude_deg) + ", longitude " +
                                      exact(point.longitude_deg) + " to the local frame");
  double x = 0, y = 0;
  apply(inverse_, out.xy.x, out.xy.y, x, y);
  return {x, y, (point.amsl_m - altitude_m_) / 1000.0};
}

double ellipsoidal_height(const Geodetic& p) {
  return shifted(p.latitude_deg, p.longitude_deg, p.amsl_m, PJ_FWD);
}

double amsl_from_ellipsoidal(double latitude_deg, double longitude_deg, double ellipsoidal_m) {
  return shifted(latitude_deg, longitude_deg, ellipsoidal_m, PJ_INV);
}

}  // namespace columba::mission
