#pragma once
// The Earth under a problem's local frame, through PROJ: local km ↔ WGS 84 latitude, longitude
// and altitude above mean sea level, from the report's "geo" key (report_keys.hpp).
//
// Altitudes above mean sea level are heights above the EGM96 geoid (EPSG:5773), the datum of
// MAVLink's MAV_FRAME_GLOBAL and of KML's "absolute". GeoJSON (RFC 7946 §4) wants heights above
// the WGS 84 ellipsoid instead; ellipsoidal_height() converts with PROJ's vgridshift over the
// egm96_15.gtx grid (Debian package proj-data).

#include <Eigen/Core>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

namespace columba::mission {

struct Geodetic {
  double latitude_deg = 0;
  double longitude_deg = 0;
  double amsl_m = 0;  // metres above mean sea level (EGM96 geoid)
};

class LocalFrame {
 public:
  // From a report's "geo" object {"crs", "local_to_crs", "altitude_m"}; `where` names the report
  // in messages. A usage error when the object is malformed or PROJ does not know the CRS.
  LocalFrame(const nlohmann::json& geo, const std::string& where);
  ~LocalFrame();
  LocalFrame(LocalFrame&&) noexcept;
  LocalFrame& operator=(LocalFrame&&) noexcept;

  // (x, y, z) in local km → WGS 84. Throws columba::Error when PROJ cannot transform the point.
  Geodetic to_geodetic(const Eigen::Vector3d& local) const;
  // The inverse: WGS 84 → local km.
  Eigen::Vector3d to_local(const Geodetic& point) const;
  // AMSL of local z = 0.
  double altitude_m() const { return altitude_m_; }

 private:
  struct Proj;
  std::unique_ptr<Proj> proj_;
  double affine_[6];   // local → CRS, GDAL geotransform order
  double inverse_[6];  // CRS → local
  double altitude_m_ = 0;
};

// Height above the WGS 84 ellipsoid of a point at p.amsl_m above the EGM96 geoid, and back.
// A columba::Error naming the grid when PROJ cannot find egm96_15.gtx.
double ellipsoidal_height(const Geodetic& p);
double amsl_from_ellipsoidal(double latitude_deg, double longitude_deg, double ellipsoidal_m);

}  // namespace columba::mission
