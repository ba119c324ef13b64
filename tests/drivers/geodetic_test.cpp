// NED → ECEF → WGS-84 geodetic, checked against values that do not come from
// the code: the published polar radius, the meridian arc length for a point
// north of the origin, and the exact geometry of a point east of it.
#include "lauv/drivers/geodetic.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sensor_test_support.hpp"

namespace lauv::drivers {
namespace {

using testing::kDeg;

TEST(Geodetic, EcefOfTheAxes) {
  const model::Vector3 e = geodetic_to_ecef({0.0, 0.0, 0.0});
  EXPECT_NEAR(e.x(), 6378137.0, 1e-6);
  EXPECT_NEAR(e.y(), 0.0, 1e-6);
  EXPECT_NEAR(e.z(), 0.0, 1e-6);
  const model::Vector3 pole = geodetic_to_ecef({90.0, 0.0, 100.0});
  EXPECT_NEAR(pole.x(), 0.0, 1e-6);
  EXPECT_NEAR(pole.z(), 6356752.314245 + 100.0, 1e-5);  // WGS-84 semi-minor axis b

  const GeodeticPosition g = ecef_to_geodetic({0.0, 0.0, 6356752.314245 + 250.0});
  EXPECT_NEAR(g.latitude_deg, 90.0, 1e-9);
  EXPECT_NEAR(g.altitude_m, 250.0, 1e-5);
  const GeodeticPosition q = ecef_to_geodetic({0.0, 6378137.0 + 10.0, 0.0});
  EXPECT_NEAR(q.latitude_deg, 0.0, 1e-12);
  EXPECT_NEAR(q.longitude_deg, 90.0, 1e-12);
  EXPECT_NEAR(q.altitude_m, 10.0, 1e-6);
}

TEST(Geodetic, RoundTripEverywhere) {
  for (double lat = -89.5; lat <= 89.5; lat += 8.5) {
    for (double lon = -179.0; lon <= 180.0; lon += 37.0) {
      for (double alt : {-200.0, 0.0, 35.0, 12000.0}) {
        const GeodeticPosition g = ecef_to_geodetic(geodetic_to_ecef({lat, lon, alt}));
        EXPECT_NEAR(g.latitude_deg, lat, 1e-9) << lat << " " << lon << " " << alt;
        EXPECT_NEAR(g.longitude_deg, lon, 1e-9);
        EXPECT_NEAR(g.altitude_m, alt, 1e-4);
      }
    }
  }
}

TEST(Geodetic, OriginMapsToItself) {
  const GeodeticOrigin o{41.185, -8.706, 12.0};
  const GeodeticPosition g = LocalTangentPlane(o).ned_to_geodetic(model::Vector3::Zero());
  EXPECT_NEAR(g.latitude_deg, 41.185, 1e-10);
  EXPECT_NEAR(g.longitude_deg, -8.706, 1e-10);
  EXPECT_NEAR(g.altitude_m, 12.0, 1e-6);
}

// 1000 m north in the tangent plane is 1000 m along the meridian to within
// d³/(3ρ²) ≈ 1e-5 m, and d²/(2ρ) ≈ 0.079 m above the ellipsoid.
TEST(Geodetic, ThousandMetresNorthFollowsTheMeridianArc) {
  const GeodeticOrigin o{41.185, -8.706, 0.0};
  const GeodeticPosition g = LocalTangentPlane(o).ned_to_geodetic({1000.0, 0.0, 0.0});
  const double expected_lat = testing::latitude_north_of(41.185, 1000.0);
  const double rho = testing::meridian_radius(41.185 * kDeg);
  EXPECT_NEAR(g.latitude_deg, expected_lat, 1e-3 / rho / kDeg);  // 1 mm
  EXPECT_NEAR(g.longitude_deg, -8.706, 1e-11);
  EXPECT_NEAR(g.altitude_m, 1000.0 * 1000.0 / (2.0 * rho), 1e-3);
  // The flat-Earth guess 1000/ρ is close too, but the arc is what we check:
  EXPECT_GT(std::abs(expected_lat - 41.185), 0.0089);
}

// 1000 m east: the point stays in the plane tangent to the parallel circle of
// radius p0 = N cos φ, so its longitude is λ0 + atan(1000 / p0) exactly.
TEST(Geodetic, ThousandMetresEastOnTheParallelTangent) {
  const double lat = 41.185 * kDeg;
  const GeodeticOrigin o{41.185, -8.706, 0.0};
  const GeodeticPosition g = LocalTangentPlane(o).ned_to_geodetic({0.0, 1000.0, 0.0});
  const double n = testing::kA / std::sqrt(1.0 - testing::kE2 * std::sin(lat) * std::sin(lat));
  EXPECT_NEAR(g.longitude_deg, -8.706 + std::atan(1000.0 / (n * std::cos(lat))) / kDeg, 1e-11);
  EXPECT_NEAR(g.altitude_m, 1000.0 * 1000.0 / (2.0 * n), 1e-3);  // east radius of curvature is N
}

TEST(Geodetic, DownIsAltitude) {
  const GeodeticOrigin o{-33.9, 151.2, 5.0};
  const GeodeticPosition g = LocalTangentPlane(o).ned_to_geodetic({0.0, 0.0, 30.0});
  EXPECT_NEAR(g.altitude_m, 5.0 - 30.0, 1e-6);
  EXPECT_NEAR(g.latitude_deg, -33.9, 1e-10);
}

}  // namespace
}  // namespace lauv::drivers
