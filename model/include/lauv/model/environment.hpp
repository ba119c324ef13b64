// The water the vehicles move in: the ocean current (constant plus an
// optional seeded first-order Gauss–Markov variation), the surface at z = 0,
// a flat seabed at a configured depth, and the water column: temperature and
// salinity against depth (what an oceanographic sensor measures).
#pragma once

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

struct EnvironmentParams {
  CurrentParams current;
  /// Depth of the flat seabed (m, positive down); infinity means none.
  double seabed_depth = std::numeric_limits<double>::infinity();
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
void serialize(A& a, EnvironmentParams& e) {
  a.section("current", e.current);
  a.field("seabed_depth", e.seabed_depth,
          {.unit = "m",
           .range = above(0),
           .infinity = true,
           .doc = "flat seabed below the surface (.inf: none)"});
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
  double seabed_depth() const { return params_.seabed_depth; }
  bool has_seabed() const { return params_.seabed_depth < std::numeric_limits<double>::infinity(); }
  /// Height above the seabed of a point at `depth` (infinity without seabed).
  double altitude(double depth) const { return params_.seabed_depth - depth; }
  /// The water column at `depth` (m): temperature (°C) and salinity. No allocation.
  WaterPoint water_at(double depth) const noexcept;

 private:
  EnvironmentParams params_;
  OceanCurrent current_;
};

}  // namespace lauv::model
