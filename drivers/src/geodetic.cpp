#include "lauv/drivers/geodetic.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace lauv::drivers {
namespace {

constexpr double kA = wgs84::kSemiMajorAxis;
constexpr double kB = kA * (1.0 - wgs84::kFlattening);
constexpr double kE2 = wgs84::kFlattening * (2.0 - wgs84::kFlattening);  // first eccentricity²
constexpr double kEp2 = (kA * kA - kB * kB) / (kB * kB);                 // second eccentricity²
constexpr double kDeg = std::numbers::pi / 180.0;

}  // namespace

model::Vector3 geodetic_to_ecef(const GeodeticPosition& p) noexcept {
  const double lat = p.latitude_deg * kDeg;
  const double lon = p.longitude_deg * kDeg;
  const double s = std::sin(lat);
  const double n = kA / std::sqrt(1.0 - kE2 * s * s);  // prime vertical radius
  return {(n + p.altitude_m) * std::cos(lat) * std::cos(lon),
          (n + p.altitude_m) * std::cos(lat) * std::sin(lon), (n * (1.0 - kE2) + p.altitude_m) * s};
}

GeodeticPosition ecef_to_geodetic(const model::Vector3& ecef) noexcept {
  // Heikkinen's closed form, as given by Zhu (1994), "Conversion of
  // Earth-centered Earth-fixed coordinates to geodetic coordinates".
  const double x = ecef.x(), y = ecef.y(), z = ecef.z();
  const double p2 = x * x + y * y;
  const double p = std::sqrt(p2);
  const double z2 = z * z;
  const double f = 54.0 * kB * kB * z2;
  const double g = p2 + (1.0 - kE2) * z2 - kE2 * (kA * kA - kB * kB);
  const double c = kE2 * kE2 * f * p2 / (g * g * g);
  const double s = std::cbrt(1.0 + c + std::sqrt(c * c + 2.0 * c));
  const double k = s + 1.0 + 1.0 / s;
  const double pp = f / (3.0 * k * k * g * g);
  const double q = std::sqrt(1.0 + 2.0 * kE2 * kE2 * pp);
  // On the polar axis the radicand is 0 and rounding can make it negative.
  const double radicand =
      0.5 * kA * kA * (1.0 + 1.0 / q) - pp * (1.0 - kE2) * z2 / (q * (1.0 + q)) - 0.5 * pp * p2;
  const double r0 = -pp * kE2 * p / (1.0 + q) + std::sqrt(std::max(radicand, 0.0));
  const double t = p - kE2 * r0;
  const double u = std::sqrt(t * t + z2);
  const double v = std::sqrt(t * t + (1.0 - kE2) * z2);
  const double z0 = kB * kB * z / (kA * v);
  GeodeticPosition out;
  out.altitude_m = u * (1.0 - kB * kB / (kA * v));
  out.latitude_deg = std::atan2(z + kEp2 * z0, p) / kDeg;
  out.longitude_deg = std::atan2(y, x) / kDeg;
  return out;
}

LocalTangentPlane::LocalTangentPlane(const GeodeticOrigin& origin) noexcept
    : origin_(origin),
      origin_ecef_(
          geodetic_to_ecef({origin.latitude_deg, origin.longitude_deg, origin.altitude_m})) {
  const double lat = origin.latitude_deg * kDeg;
  const double lon = origin.longitude_deg * kDeg;
  const double sl = std::sin(lat), cl = std::cos(lat);
  const double so = std::sin(lon), co = std::cos(lon);
  ned_to_ecef_ << -sl * co, -so, -cl * co,  //
      -sl * so, co, -cl * so,               //
      cl, 0.0, -sl;
}

model::Vector3 LocalTangentPlane::ned_to_ecef(const model::Vector3& ned) const noexcept {
  return origin_ecef_ + ned_to_ecef_ * ned;
}

GeodeticPosition LocalTangentPlane::ned_to_geodetic(const model::Vector3& ned) const noexcept {
  return ecef_to_geodetic(ned_to_ecef(ned));
}

}  // namespace lauv::drivers
