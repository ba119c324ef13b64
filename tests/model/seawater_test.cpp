// Sea water as the CTD's driver computes it, against the published check
// values: PSS-78 (UNESCO Tech. Pap. Mar. Sci. 44, 1983: S = 40.0000 for
// R = 1.888091 at 40 °C IPTS-68 and 10000 dbar; S = 35 for R = 1 at 15 °C and
// 0 dbar, the definition of the scale) and Mackenzie (1981: 1550.744 m/s at
// 25 °C, S 35, 1000 m).
#include "lauv/model/seawater.hpp"

#include <gtest/gtest.h>

namespace lauv::model::seawater {
namespace {

constexpr double kT68 = 1.00024;  // T68 = 1.00024 T90

TEST(Seawater, PracticalSalinityCheckValues) {
  EXPECT_NEAR(salinity(kStandardConductivity, 15.0 / kT68, 0.0), 35.0, 1e-4);
  EXPECT_NEAR(salinity(1.888091 * kStandardConductivity, 40.0 / kT68, 10000.0), 40.0, 1e-4);
}

TEST(Seawater, ConductivityIsTheInverseOfSalinity) {
  for (double s : {2.0, 10.0, 30.0, 35.0, 38.5, 42.0})
    for (double t : {-1.0, 5.0, 13.0, 25.0, 34.0})
      for (double p : {0.0, 10.0, 500.0, 6000.0}) {
        const double c = conductivity(s, t, p);
        EXPECT_NEAR(salinity(c, t, p), s, 1e-9) << s << " " << t << " " << p;
      }
  EXPECT_NEAR(conductivity(35.0, 15.0 / kT68, 0.0), kStandardConductivity, 1e-6);
}

TEST(Seawater, ConductivityGrowsWithSalinityTemperatureAndPressure) {
  EXPECT_GT(conductivity(36.0, 13.0, 10.0), conductivity(35.0, 13.0, 10.0));
  EXPECT_GT(conductivity(35.0, 14.0, 10.0), conductivity(35.0, 13.0, 10.0));
  EXPECT_GT(conductivity(35.0, 13.0, 1000.0), conductivity(35.0, 13.0, 10.0));
}

TEST(Seawater, SoundSpeedCheckValue) {
  EXPECT_NEAR(sound_speed(25.0, 35.0, 1000.0), 1550.744, 1e-3);
  // Warmer, saltier, deeper: faster.
  EXPECT_GT(sound_speed(15.0, 35.0, 10.0), sound_speed(10.0, 35.0, 10.0));
  EXPECT_GT(sound_speed(15.0, 36.0, 10.0), sound_speed(15.0, 35.0, 10.0));
  EXPECT_GT(sound_speed(15.0, 35.0, 100.0), sound_speed(15.0, 35.0, 10.0));
}

}  // namespace
}  // namespace lauv::model::seawater
