// The vehicle's local NED frame tied to the Earth: the WGS-84 position of its
// origin, from which the GPS driver reports latitude and longitude. The
// conversion is exact (no flat-Earth approximation): NED → ECEF through the
// origin's tangent plane, then ECEF → geodetic with Heikkinen's closed form
// (Heikkinen 1982; Zhu 1994), which needs no iteration and so runs in a fixed
// time on the loop thread.
#pragma once

#include "lauv/model/config_field.hpp"
#include "lauv/model/types.hpp"

namespace lauv::drivers {

struct GeodeticOrigin {  // WGS-84 position of the NED origin
  double latitude_deg = 0.0;
  double longitude_deg = 0.0;
  double altitude_m = 0.0;
};

template <class A>
void serialize(A& a, GeodeticOrigin& o) {
  a.field("latitude_deg", o.latitude_deg,
          {.unit = "deg", .range = model::between(-90, 90), .required = true});
  a.field("longitude_deg", o.longitude_deg,
          {.unit = "deg", .range = model::between(-180, 180), .required = true});
  a.field("altitude_m", o.altitude_m, {.unit = "m", .doc = "above the WGS-84 ellipsoid"});
}

/// A WGS-84 position: latitude, longitude (deg) and height above the ellipsoid (m).
struct GeodeticPosition {
  double latitude_deg = 0.0;
  double longitude_deg = 0.0;
  double altitude_m = 0.0;
};

namespace wgs84 {
inline constexpr double kSemiMajorAxis = 6378137.0;         // a, m
inline constexpr double kFlattening = 1.0 / 298.257223563;  // f
}  // namespace wgs84

/// Earth-centred, Earth-fixed coordinates (m) of a geodetic position.
model::Vector3 geodetic_to_ecef(const GeodeticPosition& p) noexcept;
/// Geodetic position of ECEF coordinates (m). Exact to well below a
/// millimetre for any point outside a few km of the Earth's centre.
GeodeticPosition ecef_to_geodetic(const model::Vector3& ecef) noexcept;

/// The tangent plane at an origin: converts NED offsets (m) to geodetic
/// positions. Built once; conversions do not allocate.
class LocalTangentPlane {
 public:
  explicit LocalTangentPlane(const GeodeticOrigin& origin) noexcept;
  model::Vector3 ned_to_ecef(const model::Vector3& ned) const noexcept;
  GeodeticPosition ned_to_geodetic(const model::Vector3& ned) const noexcept;
  const GeodeticOrigin& origin() const noexcept { return origin_; }

 private:
  GeodeticOrigin origin_;
  model::Vector3 origin_ecef_;
  model::Matrix3 ned_to_ecef_;  // columns: north, east, down in ECEF
};

}  // namespace lauv::drivers
