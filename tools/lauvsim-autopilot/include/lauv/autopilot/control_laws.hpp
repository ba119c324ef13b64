// The autopilot's control laws: speed, depth (through pitch), heading, roll,
// and the allocation of elevator, rudder and roll demands to the four fins.
// Pure classes, no I/O; each step takes the time since the previous one (s).
//
// Sign conventions come from the spec's force equations (lauv-model.md §2.5),
// not from habit, and every gain is written in the form of the paper's eq. 7,
//   out = k_p e + k_i ∫e dt + k_d ė,  e = reference − measurement,
// so a gain's sign says which way the actuator acts:
//   pitch    δs = k_p (θ_ref − θ) − k_d q + ...: positive δs (fins 1 and 3)
//            gives M = M_uuδs u² δs < 0, nose DOWN, so k_p, k_i, k_d ≤ 0
//            (as in model/analysis/pitch_loop.hpp and docs/model.md §7.4);
//   depth    θ_ref = k_p (z_ref − z) − k_d ż + ...: deeper (z larger) needs
//            the nose down (θ < 0), so k_p, k_i, k_d ≤ 0;
//   heading  δr = k_p wrap(ψ_ref − ψ) − k_d r: positive δr (fins 0 and 2)
//            gives Y > 0 at the tail, N = N_uuδr u² δr < 0, a turn to port,
//            so a target to starboard (e > 0) needs δr < 0: k_p, k_d ≤ 0;
//   roll     δa = k_p (0 − φ) − k_d p + ...: positive δa (allocation below)
//            gives K > 0, rolling starboard down, so k_p, k_i, k_d ≥ 0;
//   speed    thruster = feed-forward(u_ref) + k_p (u_ref − u) + k_i ∫: ≥ 0.
// Anti-windup: an integrator does not integrate while the output is
// saturated in the direction the error would push it (clamping), nor while the
// error is outside its band (a large depth change is the proportional part's
// job; the integrator only trims the last decimetres), and its own
// contribution is bounded by integral_limit.
//
// The gains are read from a controller file (controller_file.hpp); their keys
// are declared once, below, with the signs above as ranges, so a gain of the
// wrong sign is refused at its file:line: key. The member initialisers are
// the LAUV's (config/missions/lauv-controller.yaml holds the same numbers).
#pragma once

#include <array>
#include <numbers>
#include <string>

#include "lauv/autopilot/estimator.hpp"
#include "lauv/autopilot/plant_model.hpp"
#include "lauv/model/config_field.hpp"

namespace lauv::autopilot {

struct PidGains {
  double kp = 0.0, ki = 0.0, kd = 0.0;
  double integral_limit = 0.0;  // max |k_i ∫e| (output units)
  double out_min = 0.0, out_max = 0.0;
  double integral_band = 0.0;  // integrate only while |e| ≤ this (0: always)
};

/// out = clamp(feed_forward + k_p e + k_i ∫e + k_d ė) with clamping anti-windup.
class Pid {
 public:
  explicit Pid(const PidGains& g) : g_(g) {}
  /// `error_rate` is ė measured directly (e.g. −q), not differenced.
  double update(double error, double error_rate, double dt, double feed_forward = 0.0);
  void reset() { integral_ = 0.0; }
  /// k_i ∫e, the integrator's current output contribution.
  double integral() const { return integral_; }
  const PidGains& gains() const { return g_; }

 private:
  PidGains g_;
  double integral_ = 0.0;
};

/// Gains of every loop (docs/autopilot.md derives them). Defaults for the LAUV.
struct ControlGains {
  // Speed, m/s → normalised thruster command, around the steady-state feed-forward.
  PidGains speed{0.15, 0.05, 0.0, 0.15, 0.0, 1.0, 0.0};
  // Depth, m → pitch reference (rad), saturated at ±20°.
  PidGains depth{-0.2, -0.02, -0.1, 0.05, -0.349, 0.349, 0.5};
  // Pitch, rad → δs (rad), within the elevator's share of the fin limit.
  PidGains pitch{-1.2, -0.3, -0.4, 0.15, -0.29, 0.29, 0.0};
  // Heading, rad → δr (rad); the error is saturated first, so a large turn
  // asks for a bounded rate of turn rather than full rudder at once.
  PidGains heading{-0.6, 0.0, -0.6, 0.0, -0.29, 0.29, 0.0};
  double heading_error_limit = 0.6;  // rad
  // Roll, rad → δa (rad): holds the wings level against the propeller torque
  // (K_prop X_prop ≈ −0.5 N·m at cruise needs δa ≈ 0.12 rad). Elevator or
  // rudder (0.29) plus roll (0.14) stay within the 0.436 rad fin limit.
  PidGains roll{0.4, 0.4, 0.02, 0.14, -0.14, 0.14, 0.0};
};

// ---------------------------------------------------------------------------
// The declaration of the gains (the controller file's speed, depth, pitch,
// heading and roll sections).

/// How one loop's PidGains are declared: the units of its error and output
/// and the sign its gains must have.
struct PidDeclaration {
  const char* error_unit;  // of e (and integral_band)
  const char* out_unit;    // of the output (and out_min, out_max, integral_limit)
  const char* kp_unit;
  const char* ki_unit;
  const char* kd_unit;
  model::Range gain_range;  // of kp, ki and kd: the sign convention
  const char* gain_why;     // why that sign
  model::Range out_range;   // of out_min and out_max
  const char* out_why;
};

inline constexpr PidDeclaration kSpeedLoop{
    "m/s",
    "",
    "1/(m/s)",
    "1/m",
    "s²/m",
    model::at_least(0),
    "more thrust is more speed: a negative gain would run away from the reference",
    model::between(-1, 1),
    "the thruster command is normalised to [-1, 1]"};
inline constexpr PidDeclaration kDepthLoop{
    "m",
    "rad",
    "rad/m",
    "rad/(m·s)",
    "rad·s/m",
    model::at_most(0),
    "deeper (z larger) needs the nose down (θ < 0), so a positive gain would steer away from "
    "the depth (control_laws.hpp)",
    model::between(-1.5, 1.5),
    "a pitch reference, within ±86°"};
inline constexpr PidDeclaration kPitchLoop{
    "rad",
    "rad",
    "rad/rad",
    "1/s",
    "s",
    model::at_most(0),
    "positive δs (fins 1 and 3) gives M = M_uuδs u² δs < 0, nose down, so a positive gain "
    "would push the pitch away from its reference (control_laws.hpp)",
    model::between(-1.5, 1.5),
    "a fin deflection, within ±86°"};
inline constexpr PidDeclaration kHeadingLoop{
    "rad",
    "rad",
    "rad/rad",
    "1/s",
    "s",
    model::at_most(0),
    "positive δr (fins 0 and 2) gives N = N_uuδr u² δr < 0, a turn to port, so a target to "
    "starboard needs δr < 0 (control_laws.hpp)",
    model::between(-1.5, 1.5),
    "a fin deflection, within ±86°"};
inline constexpr PidDeclaration kRollLoop{
    "rad",
    "rad",
    "rad/rad",
    "1/s",
    "s",
    model::at_least(0),
    "positive δa rolls starboard down (K > 0), so a negative gain would roll away from level "
    "(control_laws.hpp)",
    model::between(-1.5, 1.5),
    "a fin deflection, within ±86°"};

/// "" when out_min < out_max and 0 is within them (the loop can command
/// neutral fins or no thrust), else what is wrong with out_max (`at_max`) or
/// with out_min.
std::string output_limits_problem(const PidGains& g, bool at_max);

template <class A>
void serialize(A& a, PidGains& g, const PidDeclaration& d) {
  using model::at_least;
  a.field("kp", g.kp,
          {.unit = d.kp_unit,
           .range = d.gain_range,
           .why = d.gain_why,
           .doc = "proportional gain, on e = reference − measurement"});
  a.field("ki", g.ki,
          {.unit = d.ki_unit, .range = d.gain_range, .why = d.gain_why, .doc = "integral gain"});
  a.field("kd", g.kd,
          {.unit = d.kd_unit,
           .range = d.gain_range,
           .why = d.gain_why,
           .doc = "derivative gain, on the measured rate (ė = −rate)"});
  a.field("integral_limit", g.integral_limit,
          {.unit = d.out_unit, .range = at_least(0), .doc = "bound of |k_i ∫e|, in output units"});
  a.field("out_min", g.out_min,
          {.unit = d.out_unit,
           .range = d.out_range,
           .why = d.out_why,
           .doc = "output saturation, low"});
  a.rule("out_min", [&](const auto&) { return output_limits_problem(g, false); });
  a.field("out_max", g.out_max,
          {.unit = d.out_unit,
           .range = d.out_range,
           .why = d.out_why,
           .doc = "output saturation, high; 0 must lie within out_min..out_max"});
  a.rule("out_max", [&](const auto&) { return output_limits_problem(g, true); });
  a.field("integral_band", g.integral_band,
          {.unit = d.error_unit,
           .range = at_least(0),
           .doc = "integrate only while |e| ≤ this; 0: always"});
}

template <class A>
void serialize(A& a, ControlGains& g) {
  a.group("speed", [&](auto& s) { serialize(s, g.speed, kSpeedLoop); },
          {.doc = "speed (m/s) → thruster command, around the feed-forward; kd has no effect "
                  "(no measured acceleration)"});
  a.group("depth", [&](auto& s) { serialize(s, g.depth, kDepthLoop); },
          {.doc = "depth (m) → pitch reference (rad), the outer loop"});
  a.group("pitch", [&](auto& s) { serialize(s, g.pitch, kPitchLoop); },
          {.doc = "pitch (rad) → δs (rad), the inner loop"});
  a.group("heading",
          [&](auto& s) {
            serialize(s, g.heading, kHeadingLoop);
            s.field("error_limit", g.heading_error_limit,
                    {.unit = "rad",
                     .range = model::above_up_to(0, std::numbers::pi),
                     .doc = "the heading error is saturated at ±this before the gains: a large "
                            "turn asks for a bounded rate of turn"});
          },
          {.doc = "heading (rad) → δr (rad)"});
  a.group("roll", [&](auto& s) { serialize(s, g.roll, kRollLoop); },
          {.doc = "roll (rad) → δa (rad), toward wings level"});
}

class SpeedController {
 public:
  SpeedController(const PlantModel& plant, const PidGains& g) : plant_(plant), pid_(g) {}
  /// Thruster command in [out_min, out_max]. Without a speed measurement
  /// (`measured` false) it gives the feed-forward alone and holds its integrator.
  double update(double speed_ref, double speed, bool measured, double dt);
  void reset() { pid_.reset(); }

 private:
  PlantModel plant_;
  Pid pid_;
};

/// Outer depth loop and inner pitch loop: depth error → θ_ref → δs.
class DepthController {
 public:
  DepthController(const PidGains& depth, const PidGains& pitch) : depth_(depth), pitch_(pitch) {}
  /// δs (rad). `pitch_ref()` is the reference it chose.
  double update(double depth_ref, const Estimate& e, double dt);
  double pitch_ref() const { return pitch_ref_; }
  void reset() {
    depth_.reset();
    pitch_.reset();
  }

 private:
  Pid depth_;
  Pid pitch_;
  double pitch_ref_ = 0.0;
};

class HeadingController {
 public:
  HeadingController(const PidGains& g, double error_limit) : pid_(g), limit_(error_limit) {}
  /// δr (rad), from the wrapped error wrap(ψ_ref − ψ).
  double update(double heading_ref, const Estimate& e, double dt);
  void reset() { pid_.reset(); }

 private:
  Pid pid_;
  double limit_;
};

class RollController {
 public:
  explicit RollController(const PidGains& g) : pid_(g) {}
  /// δa (rad), toward φ = 0.
  double update(const Estimate& e, double dt);
  void reset() { pid_.reset(); }

 private:
  Pid pid_;
};

/// Elevator δs, rudder δr and roll δa mixed into the four fins of the "+"
/// (0 top, 1 starboard, 2 bottom, 3 port; spec §2.5):
///   δ0 = δr + δa,  δ2 = δr − δa,  δ1 = δs − δa,  δ3 = δs + δa.
/// Equal horizontal fins give pure pitch (Z, M), equal vertical fins pure yaw
/// (Y, N); the differential parts together give K = 2 |Y_uuδr| r_fin u² δa
/// (1.92 u² δa for the LAUV), so δa > 0 rolls starboard down. Each fin is then clamped to
/// ±max_angle, so no command ever leaves the servo's range, whatever the loops ask.
std::array<double, 4> allocate_fins(double ds, double dr, double da, double max_angle);

}  // namespace lauv::autopilot
