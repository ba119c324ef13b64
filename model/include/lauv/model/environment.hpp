// The water the vehicles move in: the ocean current (constant plus an
// optional seeded first-order Gauss–Markov variation), the surface at z = 0,
// a seabed plane (a depth at the origin and a slope), obstacles in the water
// (what a forward-looking echo sounder ranges to), and the water column:
// temperature and salinity against depth (what an oceanographic sensor
// measures).
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "lauv/model/config_field.hpp"
#include "lauv/model/random_stream.hpp"
#include "lauv/model/types.hpp"

namespace lauv::model {

struct CurrentParams {
  Vector3 mean_ned = Vector3::Zero();  // constant part, NED, m/s
  /// Gauss–Markov variation per NED axis: ẋ = −x/T + w, with stationary
  /// standard deviation `sigma` (m/s). sigma = 0 turns it off.
  double sigma = 0.0;
  double time_constant = 300.0;  // T, s
};

/// One point of the water column's profile.
struct WaterPoint {
  double depth = 0.0;        // m, positive down
  double temperature = 0.0;  // °C (ITS-90)
  double salinity = 0.0;     // practical salinity (PSS-78)
};

/// The water's temperature and salinity against depth: linear between the
/// points (by increasing depth), constant above the first and below the last.
/// The default is a stratified late-summer column of the kind found on the
/// Atlantic shelf off Porto: a 10 m mixed layer at 18 °C, a thermocline down
/// to 30 m, 13 °C below. It is an assumption for testing control software,
/// not a measured cast: put a cast of your own site here.
struct WaterColumnParams {
  std::vector<WaterPoint> points{{0.0, 18.0, 35.70},
                                 {10.0, 17.8, 35.70},
                                 {20.0, 14.5, 35.75},
                                 {30.0, 13.5, 35.80},
                                 {100.0, 13.0, 35.85}};
};

/// A sphere in the water (a rock, a moored instrument, a pier's pile seen
/// from afar): something an echo sounder's beam can hit. The vehicle does not
/// collide with it.
struct Obstacle {
  Vector3 center_ned = Vector3::Zero();  // m
  double radius = 1.0;                   // m
};

struct EnvironmentParams {
  CurrentParams current;
  /// Depth of the seabed below the NED origin (m, positive down); infinity
  /// means none.
  double seabed_depth = std::numeric_limits<double>::infinity();
  /// The seabed's slope: metres of depth gained per metre north and per
  /// metre east (0, 0: flat). The seabed is the plane
  /// z = seabed_depth + slope_n·north + slope_e·east.
  std::array<double, 2> seabed_slope{0.0, 0.0};
  std::vector<Obstacle> obstacles;
  WaterColumnParams water_column;
};

/// "" if the column's points are in strictly increasing depth.
std::string water_column_problem(const WaterColumnParams& w, std::size_t i);

template <class A>
void serialize(A& a, CurrentParams& c) {
  a.field("mean_ned", c.mean_ned, {.unit = "m/s", .doc = "constant current, NED"});
  a.rule("mean_ned", [&](const auto&) -> std::string {
    return c.mean_ned.norm() < 10.0 ? "" : "must be under 10 m/s";
  });
  a.field("sigma", c.sigma,
          {.unit = "m/s",
           .range = between(0, 5),
           .doc = "Gauss–Markov variation per axis (0: constant)"});
  a.field("time_constant", c.time_constant,
          {.unit = "s", .range = above(0), .doc = "of the variation"});
}

template <class A>
void serialize(A& a, WaterPoint& w) {
  a.field("depth", w.depth,
          {.unit = "m", .range = at_least(0), .required = true, .doc = "below the surface"});
  a.field("temperature", w.temperature,
          {.unit = "°C", .range = between(-2, 35), .required = true, .doc = "ITS-90"});
  a.field("salinity", w.salinity,
          {.range = between(2, 42),
           .required = true,
           .doc = "practical salinity (PSS-78, valid 2..42)"});
}

template <class A>
void serialize(A& a, Obstacle& o) {
  a.field("center_ned", o.center_ned, {.unit = "m", .required = true, .doc = "NED"});
  a.field("radius", o.radius, {.unit = "m", .range = above(0), .required = true});
}

template <class A>
void serialize(A& a, EnvironmentParams& e) {
  a.section("current", e.current);
  a.field("seabed_depth", e.seabed_depth,
          {.unit = "m",
           .range = above(0),
           .infinity = true,
           .doc = "seabed below the NED origin (.inf: none)"});
  a.field("seabed_slope", e.seabed_slope,
          {.unit = "m/m",
           .range = between(-10, 10),
           .doc = "depth gained per metre north, east (0, 0: flat)"});
  a.sections("obstacles", e.obstacles,
             {.doc = "spheres in the water that echo sounders range to (no collision)"});
  a.sections(
      "water_column", e.water_column.points,
      {.min_items = 1, .doc = "temperature and salinity against depth, linear between the points"});
  for (std::size_t i = 1; i < e.water_column.points.size(); ++i) {
    const std::string key = "water_column[" + std::to_string(i) + "].depth";
    a.rule(key.c_str(), [&e, i](const auto&) { return water_column_problem(e.water_column, i); });
  }
}

class OceanCurrent {
 public:
  /// `seed` feeds this current's own random stream.
  OceanCurrent(const CurrentParams& params, std::uint64_t seed);
  /// Advances the variation by dt: the exact discretisation of the
  /// Gauss–Markov process, x ← e^(−dt/T) x + σ √(1 − e^(−2dt/T)) n.
  void step(double dt);
  /// Current velocity now, NED, m/s.
  Vector3 velocity_ned() const { return params_.mean_ned + variation_; }

 private:
  CurrentParams params_;
  RandomStream random_;
  Vector3 variation_ = Vector3::Zero();
};

class Environment {
 public:
  Environment(const EnvironmentParams& params, std::uint64_t seed);
  void step(double dt) { current_.step(dt); }

  const EnvironmentParams& params() const { return params_; }
  Vector3 current_ned() const { return current_.velocity_ned(); }
  /// Depth of the water surface: the NED origin plane.
  static constexpr double surface_depth() { return 0.0; }
  /// Depth of the seabed below the NED origin (see seabed_depth_at).
  double seabed_depth() const { return params_.seabed_depth; }
  bool has_seabed() const { return params_.seabed_depth < std::numeric_limits<double>::infinity(); }
  /// Depth of the seabed below the point `p_ned` (infinity without seabed).
  double seabed_depth_at(const Vector3& p_ned) const noexcept {
    return params_.seabed_depth + params_.seabed_slope[0] * p_ned.x() +
           params_.seabed_slope[1] * p_ned.y();
  }
  /// Vertical height of `p_ned` above the seabed (infinity without seabed).
  double altitude(const Vector3& p_ned) const noexcept {
    return seabed_depth_at(p_ned) - p_ned.z();
  }
  /// Distance from `origin_ned` along the unit vector `direction_ned` to the
  /// first thing that returns an echo, the seabed or an obstacle; infinity
  /// if the ray meets neither, 0 if the origin is inside one. The surface is
  /// not a reflector here (its echo is clutter a sounder's filter rejects).
  double echo_range(const Vector3& origin_ned, const Vector3& direction_ned) const noexcept;
  /// The same for a cone of rays about the unit `axis_ned`, `half_angle`
  /// (rad, < π/2) wide: the nearest echo of any ray in it, exactly (the
  /// cone's ray nearest in angle to the seabed's steepest way down, or to an
  /// obstacle's centre, meets it first).
  double echo_range_in_cone(const Vector3& origin_ned, const Vector3& axis_ned,
                            double half_angle) const noexcept;
  /// The water column at `depth` (m): temperature (°C) and salinity. No allocation.
  WaterPoint water_at(double depth) const noexcept;

 private:
  EnvironmentParams params_;
  OceanCurrent current_;
};

}  // namespace lauv::model
