// The vertical-plane equilibrium against the three equations of
// shared/spec/lauv-model.md §4, coded here independently of the model (from the
// VehicleParams numbers), and against a one-dimensional reduction of the same
// equations that decides whether an equilibrium exists at all.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <vector>

#include "lauv/model/analysis/pitch_loop.hpp"
#include "lauv/model/analysis/vertical_trim.hpp"
#include "lauv_params.hpp"

namespace lauv::model::analysis {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kThrust = 8.5;

VehicleParams lauv_with_zg(double zg) {
  VehicleParams p = testing::lauv_params();
  p.mass.r_g.z() = zg;
  return p;
}

// Spec §4, as written there.
Vector3 spec_residual(const VehicleParams& p, double thrust, double ds, double u, double w,
                      double theta) {
  const double wb = p.mass.weight - p.mass.buoyancy;
  const double zg = p.mass.r_g.z();
  const auto& dl = p.linear_damping;
  const auto& dq = p.quadratic_damping;
  const double surge = -wb * std::sin(theta) + dl.X_u * u + dq.X_uu * u * std::abs(u) + thrust;
  const double heave = wb * std::cos(theta) + dl.Z_w * w + dq.Z_ww * w * std::abs(w) +
                       p.lift.Z_uw * u * w + p.fins.Z_uuds * u * u * ds;
  const double pitch = -zg * p.mass.weight * std::sin(theta) + dl.M_w * w +
                       dq.M_ww * w * std::abs(w) +
                       (p.lift.M_uw - (p.added_mass.Z_wdot - p.added_mass.X_udot)) * u * w +
                       p.fins.M_uuds * u * u * ds;
  return {surge, heave, pitch};
}

// The spec equations reduced to θ alone: the surge equation gives u(θ) (a
// quadratic, no w), the heave equation gives w (strictly decreasing in w for
// u > 0, so bisection), and the pitch residual is left. nullopt when no u > 0.
std::optional<double> pitch_residual_of_theta(const VehicleParams& p, double thrust, double ds,
                                              double theta, double* u_out = nullptr,
                                              double* w_out = nullptr) {
  const double wb = p.mass.weight - p.mass.buoyancy;
  const double a = p.quadratic_damping.X_uu, b = p.linear_damping.X_u;
  const double c = thrust - wb * std::sin(theta);
  if (!(c > 0.0)) {
    return std::nullopt;  // a, b <= 0: no positive speed balances the surge force
  }
  const double u = a != 0.0 ? (-b - std::sqrt(b * b - 4.0 * a * c)) / (2.0 * a) : -c / b;
  double lo = -10.0, hi = 10.0;  // heave residual is + at lo and − at hi
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (spec_residual(p, thrust, ds, u, mid, theta)(1) > 0.0 ? lo : hi) = mid;
  }
  const double w = 0.5 * (lo + hi);
  if (u_out)
    *u_out = u;
  if (w_out)
    *w_out = w;
  return spec_residual(p, thrust, ds, u, w, theta)(2);
}

// Pitch angles in (−90°, 90°) where the reduced residual changes sign.
std::vector<double> equilibrium_pitches(const VehicleParams& p, double thrust, double ds) {
  std::vector<double> roots;
  constexpr int kSamples = 3600;
  std::optional<double> prev;
  double prev_theta = 0.0;
  for (int i = 1; i < kSamples; ++i) {
    const double theta = (-90.0 + 180.0 * i / kSamples) * kDeg;
    const auto f = pitch_residual_of_theta(p, thrust, ds, theta);
    if (f && prev && ((*f > 0.0) != (*prev > 0.0))) {
      roots.push_back(0.5 * (theta + prev_theta));
    }
    prev = f;
    prev_theta = theta;
  }
  return roots;
}

TEST(VerticalTrim, SpecEquationsHoldAtTheSolution) {
  for (double zg : {0.01, 0.03}) {
    const VehicleParams p = lauv_with_zg(zg);
    const HydrodynamicModel model(p);
    for (double ds : {-0.1, -0.05, 0.0, 0.05, 0.1}) {
      const VerticalTrim t = solve_vertical_trim(model, kThrust, ds);
      ASSERT_TRUE(t.found) << "zg " << zg << " ds " << ds << ": " << t.reason;
      const Vector3 r = spec_residual(p, kThrust, ds, t.u, t.w, t.theta);
      EXPECT_LT(r.lpNorm<Eigen::Infinity>(), 1e-9) << "zg " << zg << " ds " << ds;
      EXPECT_NEAR(t.depth_rate, -t.u * std::sin(t.theta) + t.w * std::cos(t.theta), 1e-15);
      EXPECT_GT(t.u, 0.0);
    }
  }
}

TEST(VerticalTrim, SpecEquationsHoldWithoutLinearDamping) {
  const VehicleParams p = without_linear_damping(lauv_with_zg(0.01));
  const HydrodynamicModel model(p);
  for (double ds : {-0.05, 0.0, 0.05}) {
    const VerticalTrim t = solve_vertical_trim(model, kThrust, ds);
    ASSERT_TRUE(t.found) << t.reason;
    EXPECT_LT(spec_residual(p, kThrust, ds, t.u, t.w, t.theta).lpNorm<Eigen::Infinity>(), 1e-9);
  }
}

TEST(VerticalTrim, LevelElevatorGivesCruiseSpeedAndSmallPitch) {
  const VehicleParams p = lauv_with_zg(0.01);
  const VerticalTrim t = solve_vertical_trim(HydrodynamicModel(p), kThrust, 0.0);
  ASSERT_TRUE(t.found);
  // Spec §3: X_prop ≈ 8.5 N holds about 1.43 m/s. The vehicle is 1 N buoyant, so
  // without elevator it settles slightly nose down with w < 0.
  EXPECT_NEAR(t.u, 1.43, 0.01);
  EXPECT_LT(std::abs(t.theta), 15.0 * kDeg);
  EXPECT_LT(t.w, 0.0);
}

TEST(VerticalTrim, MoreElevatorDivesSteeper) {
  for (double zg : {0.01, 0.03}) {
    const HydrodynamicModel model(lauv_with_zg(zg));
    double prev_zdot = -INFINITY, prev_theta = INFINITY;
    for (double ds : {0.0, 0.025, 0.05, 0.075, 0.1}) {
      const VerticalTrim t = solve_vertical_trim(model, kThrust, ds);
      ASSERT_TRUE(t.found) << t.reason;
      EXPECT_GT(t.depth_rate, prev_zdot) << "zg " << zg << " ds " << ds;
      EXPECT_LT(t.theta, prev_theta) << "zg " << zg << " ds " << ds;
      prev_zdot = t.depth_rate;
      prev_theta = t.theta;
    }
  }
}

TEST(VerticalTrim, MoreRestoringMomentGivesLessPitch) {
  const HydrodynamicModel low(lauv_with_zg(0.01)), high(lauv_with_zg(0.03));
  for (double ds : {-0.1, -0.05, 0.0, 0.05, 0.1}) {
    const VerticalTrim a = solve_vertical_trim(low, kThrust, ds);
    const VerticalTrim b = solve_vertical_trim(high, kThrust, ds);
    ASSERT_TRUE(a.found && b.found);
    EXPECT_LT(std::abs(b.theta), std::abs(a.theta)) << "ds " << ds;
    EXPECT_EQ(a.theta > 0.0, b.theta > 0.0) << "same direction, ds " << ds;
  }
}

TEST(VerticalTrim, ExistenceAgreesWithTheReducedSpecEquations) {
  struct Case {
    double zg, thrust, ds;
  };
  // Includes cases where the fin and Munk moments exceed what z_G·W can
  // restore at any pitch (|ds| = 0.2 at z_G = 0.01) and a tiny thrust.
  const std::vector<Case> cases = {{0.01, 8.5, 0.0},  {0.01, 8.5, 0.15},  {0.01, 8.5, 0.2},
                                   {0.01, 8.5, -0.2}, {0.03, 8.5, 0.2},   {0.01, 8.5, 0.3},
                                   {0.01, 0.05, 0.0}, {0.01, 0.05, 0.05}, {0.03, 2.0, -0.1}};
  for (const Case& c : cases) {
    const VehicleParams p = lauv_with_zg(c.zg);
    const VerticalTrim t = solve_vertical_trim(HydrodynamicModel(p), c.thrust, c.ds);
    const std::vector<double> roots = equilibrium_pitches(p, c.thrust, c.ds);
    EXPECT_EQ(t.found, !roots.empty())
        << "zg " << c.zg << " thrust " << c.thrust << " ds " << c.ds << ": " << t.reason;
    if (t.found) {
      const double nearest = *std::min_element(roots.begin(), roots.end(), [&](double x, double y) {
        return std::abs(x - t.theta) < std::abs(y - t.theta);
      });
      EXPECT_NEAR(t.theta, nearest, 0.05 * kDeg + 1e-9);  // scan resolution
    } else {
      EXPECT_FALSE(t.reason.empty());
    }
  }
}

TEST(VerticalTrim, NoEquilibriumIsSaidNotGuessed) {
  const HydrodynamicModel model(lauv_with_zg(0.01));
  const VerticalTrim t = solve_vertical_trim(model, kThrust, 0.2);
  EXPECT_FALSE(t.found);
  EXPECT_NE(t.reason.find("no equilibrium"), std::string::npos) << t.reason;
}

TEST(VerticalTrim, ElevatorBeyondFinSaturationHasNoEquilibrium) {
  const VehicleParams p = lauv_with_zg(0.03);
  const HydrodynamicModel model(p);
  const double beyond = p.fins.max_angle + 0.01;
  const VerticalTrim t = solve_vertical_trim(model, kThrust, beyond);
  EXPECT_FALSE(t.found);
  EXPECT_NE(t.reason.find("saturation"), std::string::npos) << t.reason;
  VerticalTrimOptions o;
  o.respect_fin_limit = false;
  // Without the limit the solver tries, and its answer must still satisfy the spec.
  const VerticalTrim u = solve_vertical_trim(model, kThrust, -0.3, o);
  if (u.found) {
    EXPECT_LT(spec_residual(p, kThrust, -0.3, u.u, u.w, u.theta).lpNorm<Eigen::Infinity>(), 1e-9);
  }
}

TEST(VerticalTrim, RejectsBadInput) {
  const HydrodynamicModel model(lauv_with_zg(0.01));
  EXPECT_THROW(solve_vertical_trim(model, std::nan(""), 0.0), std::invalid_argument);
  EXPECT_THROW(solve_vertical_trim(model, 8.5, INFINITY), std::invalid_argument);
  VerticalTrimOptions at_surface;
  at_surface.depth = 0.0;  // half out of the water: buoyancy not full
  EXPECT_THROW(solve_vertical_trim(model, 8.5, 0.0, at_surface), std::invalid_argument);
}

TEST(VerticalTrim, SameInputsSameBits) {
  const HydrodynamicModel model(lauv_with_zg(0.01));
  const VerticalTrim a = solve_vertical_trim(model, kThrust, 0.07);
  const VerticalTrim b = solve_vertical_trim(model, kThrust, 0.07);
  EXPECT_EQ(a.u, b.u);
  EXPECT_EQ(a.w, b.w);
  EXPECT_EQ(a.theta, b.theta);
}

}  // namespace
}  // namespace lauv::model::analysis
