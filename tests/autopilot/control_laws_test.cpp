// The control laws act the right way round. The expected directions are not
// taken from the controller: each fin command is turned into the force and
// moment the spec's fin equations give (lauv-model.md §2.5, with the numbers
// of its table typed in here), and the test asks whether that moment turns
// the vehicle toward its reference.
#include "lauv/autopilot/control_laws.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace lauv::autopilot {
namespace {

constexpr double kDeg = M_PI / 180.0;

struct FinWrench {
  double Y = 0, Z = 0, K = 0, M = 0, N = 0;
};

// Spec §2.5: horizontal fins 1 (y = +r) and 3 (y = −r) give F = (0, 0, ½ Z_uuδs u|u| δ);
// vertical fins 0 (z = −r) and 2 (z = +r) give F = (0, ½ Y_uuδr u|u| δ, 0); all at
// x = x_fin; the moment is r × F.
FinWrench spec_fin_wrench(const std::array<double, 4>& d, double u) {
  const double Z_uuds = -9.6, Y_uudr = 9.6, x_fin = -0.40, r_fin = 0.10;
  const double q = u * std::abs(u);
  const double pos[4][3] = {
      {x_fin, 0, -r_fin}, {x_fin, r_fin, 0}, {x_fin, 0, r_fin}, {x_fin, -r_fin, 0}};
  FinWrench w;
  for (int i = 0; i < 4; ++i) {
    const bool vertical = i == 0 || i == 2;
    const double F[3] = {0.0, vertical ? 0.5 * Y_uudr * q * d[i] : 0.0,
                         vertical ? 0.0 : 0.5 * Z_uuds * q * d[i]};
    const double* r = pos[i];
    w.Y += F[1];
    w.Z += F[2];
    w.K += r[1] * F[2] - r[2] * F[1];
    w.M += r[2] * F[0] - r[0] * F[2];
    w.N += r[0] * F[1] - r[1] * F[0];
  }
  return w;
}

Estimate level_at(double depth, double heading, double speed = 1.5) {
  Estimate e;
  e.depth = depth;
  e.heading = heading;
  e.speed = speed;
  e.speed_source = SpeedSource::kRpm;
  return e;
}

FinWrench depth_step_wrench(double depth, double depth_ref) {
  const ControlGains g;
  DepthController c(g.depth, g.pitch);
  const double ds = c.update(depth_ref, level_at(depth, 0.0), 0.1);
  return spec_fin_wrench(allocate_fins(ds, 0.0, 0.0, 25 * kDeg), 1.5);
}

TEST(ControlSigns, TooShallowPitchesTheNoseDown) {
  // Nose down is a negative pitch moment (θ > 0 is nose up, spec §1).
  EXPECT_LT(depth_step_wrench(2.0, 5.0).M, 0.0);
  EXPECT_LT(depth_step_wrench(4.9, 5.0).M, 0.0);
}

TEST(ControlSigns, TooDeepPitchesTheNoseUp) {
  EXPECT_GT(depth_step_wrench(8.0, 5.0).M, 0.0);
}

TEST(ControlSigns, TooShallowAsksForANoseDownPitchReference) {
  const ControlGains g;
  DepthController c(g.depth, g.pitch);
  c.update(5.0, level_at(1.0, 0.0), 0.1);
  EXPECT_LT(c.pitch_ref(), 0.0);
  EXPECT_GE(c.pitch_ref(), -20.0 * kDeg - 1e-9);  // saturated at the pitch limit
}

TEST(ControlSigns, PitchRateIsDamped) {
  // Pitching up (q > 0) at the reference: the fins must oppose it (M < 0).
  const ControlGains g;
  DepthController c(g.depth, g.pitch);
  Estimate e = level_at(5.0, 0.0);
  e.q = 0.2;
  const double ds = c.update(5.0, e, 0.1);
  EXPECT_LT(spec_fin_wrench(allocate_fins(ds, 0, 0, 25 * kDeg), 1.5).M, 0.0);
}

double heading_yaw_moment(double heading_deg, double ref_deg) {
  const ControlGains g;
  HeadingController c(g.heading, g.heading_error_limit);
  const double dr = c.update(ref_deg * kDeg, level_at(5.0, heading_deg * kDeg), 0.1);
  return spec_fin_wrench(allocate_fins(0.0, dr, 0.0, 25 * kDeg), 1.5).N;
}

TEST(ControlSigns, HeadingErrorToStarboardTurnsToStarboard) {
  // ψ grows clockwise seen from above (NED, z down): a target to starboard
  // needs r > 0, so a positive yaw moment N.
  EXPECT_GT(heading_yaw_moment(0.0, 30.0), 0.0);
  EXPECT_GT(heading_yaw_moment(350.0, 10.0), 0.0);  // across north: still starboard
  EXPECT_LT(heading_yaw_moment(10.0, 350.0), 0.0);  // port
  EXPECT_LT(heading_yaw_moment(90.0, 0.0), 0.0);
  EXPECT_GT(heading_yaw_moment(200.0, 10.0),
            0.0);  // 170° to starboard is shorter than 190° to port
}

TEST(ControlSigns, YawRateIsDamped) {
  const ControlGains g;
  HeadingController c(g.heading, g.heading_error_limit);
  Estimate e = level_at(5.0, 0.0);
  e.r = 0.2;
  const double dr = c.update(0.0, e, 0.1);
  EXPECT_LT(spec_fin_wrench(allocate_fins(0, dr, 0, 25 * kDeg), 1.5).N, 0.0);
}

TEST(ControlSigns, RollToStarboardIsOpposed) {
  const ControlGains g;
  RollController c(g.roll);
  Estimate e = level_at(5.0, 0.0);
  e.roll = 10.0 * kDeg;  // starboard side down
  const double da = c.update(e, 0.1);
  EXPECT_LT(spec_fin_wrench(allocate_fins(0, 0, da, 25 * kDeg), 1.5).K, 0.0);
}

TEST(FinAllocation, EachDemandActsOnItsOwnAxis) {
  const double u = 1.5, lim = 25 * kDeg;
  const FinWrench s = spec_fin_wrench(allocate_fins(0.1, 0, 0, lim), u);
  EXPECT_NEAR(s.M, -3.84 * u * u * 0.1, 1e-12);  // M_uuδs u² δs (spec §2.5)
  EXPECT_NEAR(s.Z, -9.6 * u * u * 0.1, 1e-12);
  EXPECT_NEAR(s.K, 0.0, 1e-12);
  EXPECT_NEAR(s.N, 0.0, 1e-12);
  const FinWrench r = spec_fin_wrench(allocate_fins(0, 0.1, 0, lim), u);
  EXPECT_NEAR(r.N, -3.84 * u * u * 0.1, 1e-12);  // N_uuδr u² δr
  EXPECT_NEAR(r.K, 0.0, 1e-12);
  EXPECT_NEAR(r.M, 0.0, 1e-12);
  const FinWrench a = spec_fin_wrench(allocate_fins(0, 0, 0.1, lim), u);
  EXPECT_NEAR(a.K, 1.92 * u * u * 0.1, 1e-12);  // the header's 2 |Y_uuδr| r_fin u² δa
  EXPECT_NEAR(a.M, 0.0, 1e-12);
  EXPECT_NEAR(a.N, 0.0, 1e-12);
  EXPECT_NEAR(a.Y, 0.0, 1e-12);
  EXPECT_NEAR(a.Z, 0.0, 1e-12);
}

TEST(FinAllocation, NoFinLeavesTheServoRange) {
  const double lim = 25 * kDeg;
  for (const auto& f : {allocate_fins(1.0, -1.0, 1.0, lim), allocate_fins(-3, 3, -3, lim),
                        allocate_fins(std::numeric_limits<double>::quiet_NaN(), 0, 0, lim)}) {
    for (double x : f) {
      EXPECT_TRUE(std::isfinite(x));
      EXPECT_LE(std::abs(x), lim);
    }
  }
  // The default gains' own limits add up to less than the fin limit.
  const ControlGains g;
  EXPECT_LE(g.pitch.out_max + g.roll.out_max, lim);
  EXPECT_LE(g.heading.out_max + g.roll.out_max, lim);
}

TEST(Pid, ClampingAntiWindupLeavesSaturationAtOnce) {
  Pid pid(PidGains{1.0, 1.0, 0.0, 10.0, -1.0, 1.0, 0.0});
  for (int i = 0; i < 1000; ++i)  // 100 s pinned at +1
    EXPECT_DOUBLE_EQ(pid.update(5.0, 0.0, 0.1), 1.0);
  EXPECT_DOUBLE_EQ(pid.integral(), 0.0);
  // Without anti-windup the integral would be at its limit (10) and hold the
  // output at +1; with it the output follows the new error at once:
  // k_p e + k_i e dt = −0.5 − 0.05.
  EXPECT_DOUBLE_EQ(pid.update(-0.5, 0.0, 0.1), -0.55);
}

TEST(Pid, IntegratesOnlyInsideItsBandAndWithinItsLimit) {
  Pid pid(PidGains{0.0, 1.0, 0.0, 0.3, -10.0, 10.0, 0.5});
  pid.update(2.0, 0.0, 1.0);
  EXPECT_DOUBLE_EQ(pid.integral(), 0.0);  // outside the band
  pid.update(0.2, 0.0, 1.0);
  EXPECT_DOUBLE_EQ(pid.integral(), 0.2);
  pid.update(0.4, 0.0, 1.0);
  EXPECT_DOUBLE_EQ(pid.integral(), 0.3);  // limit
}

TEST(SpeedController, FeedForwardIsTheSteadyStateThrust) {
  // Spec §2.3 and §3 by hand: at 1.5 m/s, drag 2.4·1.5 + 2.4·1.5² = 9.0 N,
  // and 9.0 N = 14.4 N · a² gives a = √(9/14.4).
  const PlantModel plant;
  const ControlGains g;
  SpeedController c(plant, g.speed);
  EXPECT_NEAR(c.update(1.5, 1.5, true, 0.1), std::sqrt(9.0 / 14.4), 1e-12);
  SpeedController slow(plant, g.speed);
  EXPECT_GT(slow.update(1.5, 1.0, true, 0.1), std::sqrt(9.0 / 14.4));
  SpeedController stop(plant, g.speed);
  EXPECT_DOUBLE_EQ(stop.update(0.0, 1.5, true, 0.1), 0.0);
}

}  // namespace
}  // namespace lauv::autopilot
