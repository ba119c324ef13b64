// The water the vehicles move in: the ocean current (constant plus an
// optional seeded first-order Gauss–Markov variation), the surface at z = 0
// and a flat seabed at a configured depth.
#pragma once

#include <cstdint>
#include <limits>
#include <string>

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

struct EnvironmentParams {
  CurrentParams current;
  /// Depth of the flat seabed (m, positive down); infinity means none.
  double seabed_depth = std::numeric_limits<double>::infinity();
};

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
void serialize(A& a, EnvironmentParams& e) {
  a.section("current", e.current);
  a.field("seabed_depth", e.seabed_depth,
          {.unit = "m",
           .range = above(0),
           .infinity = true,
           .doc = "flat seabed below the surface (.inf: none)"});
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

 private:
  EnvironmentParams params_;
  OceanCurrent current_;
};

}  // namespace lauv::model
