// The error model of one scalar measurement channel (an accelerometer axis, a
// pressure, a range): y = quantise((1 + s)·x + b + w), with a scale factor
// error s, a bias b (an initial value plus a random walk) and white noise w.
// It is the textbook model of inertial and navigation sensors (Groves,
// "Principles of GNSS, Inertial, and Multisensor Integrated Navigation
// Systems", ch. 4), and it is enough for every device of the LAUV.
//
// Determinism: a channel draws exactly one normal deviate when it is built
// (the initial bias) and exactly two per sample (bias walk, white noise),
// whatever its profile, so that changing one channel's profile changes no
// other channel's numbers within the same sensor's stream.
#pragma once

#include "lauv/model/config_field.hpp"
#include "lauv/model/random_stream.hpp"

namespace lauv::drivers {

struct NoiseProfile {
  double white_sigma = 0.0;      // σ of the white noise of each sample (unit of x)
  double bias = 0.0;             // mean of the initial bias (a constant offset)
  double bias_sigma = 0.0;       // σ of the initial bias around `bias` (turn-on bias)
  double bias_walk_sigma = 0.0;  // bias random walk, unit of x per √s
  double scale_factor = 0.0;     // s: output (1 + s)·x (0.001 = 0.1 %)
  double quantisation = 0.0;     // output step (resolution); 0: none
  static constexpr const char* key_table = "noise";  // docs/drivers.md
};

/// The mean square of a channel's error at turn-on: white_sigma² + bias² +
/// bias_sigma² (the random walk grows with time and is not in it). What a
/// device reports as its accuracy, and ROS 2's covariances.
inline double error_variance(const NoiseProfile& n) noexcept {
  return n.white_sigma * n.white_sigma + n.bias * n.bias + n.bias_sigma * n.bias_sigma;
}

/// Every key defaults to 0: an absent key is no such error term.
template <class A>
void serialize(A& a, NoiseProfile& n) {
  using model::at_least;
  a.field("white_sigma", n.white_sigma,
          {.range = at_least(0), .doc = "σ of the white noise w, drawn per sample"});
  a.field("bias", n.bias, {.doc = "mean of the turn-on bias b₀ (a constant offset)"});
  a.field("bias_sigma", n.bias_sigma,
          {.range = at_least(0), .doc = "σ of b₀ around bias, drawn once at start"});
  a.field(
      "bias_walk_sigma", n.bias_walk_sigma,
      {.unit = "/√s", .range = at_least(0), .doc = "bias random walk: each sample b += σ·√Δt·n"});
  a.field("scale_factor", n.scale_factor,
          {.range = model::above(-1),
           .why = "the output is (1 + s) x",
           .doc = "s: the output is (1 + s) x (0.001 = 0.1 %)"});
  a.field("quantisation", n.quantisation,
          {.range = at_least(0), .doc = "output step (resolution); 0: none"});
}

class NoiseChannel {
 public:
  NoiseChannel() = default;
  /// `sample_interval_s` is the time between two samples of this channel,
  /// over which the bias walk is integrated. Draws the initial bias from `init`.
  NoiseChannel(const NoiseProfile& profile, double sample_interval_s, model::RandomStream& init);

  /// One measurement of the true value `x`: advances the bias walk by one
  /// sample interval, then adds bias and white noise and quantises.
  double apply(double x, model::RandomStream& random) noexcept;

  double bias() const noexcept { return bias_; }
  const NoiseProfile& profile() const noexcept { return profile_; }

 private:
  NoiseProfile profile_{};
  double walk_step_ = 0.0;  // bias_walk_sigma · √interval
  double bias_ = 0.0;
};

/// x rounded to the nearest multiple of `step` (step 0: x itself).
double quantise(double x, double step) noexcept;

}  // namespace lauv::drivers
