// The mission file: a short list of phases, each a set of references (speed,
// depth, heading) held until its end condition, e.g. config/missions/
// dive-turn-surface.yaml. Its keys are declared once, below (serialize(),
// model/config_field.hpp), with their units, defaults (the member
// initialisers) and ranges; docs/autopilot.md's key table is made from them.
// Loading is strict and all-or-nothing, like the daemon's configuration: an
// unknown, missing or duplicate key, a wrong type, a non-finite or
// out-of-range value, a broken rule is a MissionFileError naming the file, the
// line and the dotted key.
#pragma once

#include <filesystem>
#include <numbers>
#include <string>
#include <string_view>
#include <vector>

#include "lauv/model/config_field.hpp"
#include "lauv/model/yaml_reader.hpp"

namespace lauv::autopilot {

/// A bad mission file ("file:line: key: problem"), its own type so that the
/// process can exit 78 for it and 1 for everything else.
class MissionFileError : public model::ConfigFileError {
 public:
  explicit MissionFileError(const model::ConfigFileError& e);
};

/// When a phase is over.
enum class PhaseEnd {
  kTime,            // after `duration` s
  kDepthReached,    // |depth − reference| < depth_tolerance
  kHeadingReached,  // |heading error| < heading_tolerance
  kSurfaced,        // measured depth < surface_depth: the mission's last phase
};

struct Phase {
  std::string name;
  double speed = 0.0;    // m/s through the water, [0, kMaxSpeed]
  double depth = 0.0;    // m, positive down, [0, kMaxDepth]; 0: the surface
  double heading = 0.0;  // rad in [0, 2π) (the file gives heading_deg)
  PhaseEnd end = PhaseEnd::kTime;
  double duration = 0.0;   // s, kTime only (and required there)
  double timeout = 120.0;  // s, the other ends: not reached by then is a mission failure
  bool score = false;      // count its depth and heading errors in the summary (after settling)
};

struct Mission {
  std::string name;
  double settle_time = 10.0;                        // s at the start of a scored phase not counted
  double depth_tolerance = 0.3;                     // m
  double heading_tolerance = 5.0 * model::kDegree;  // rad (the file gives heading_tolerance_deg)
  double surface_depth = 0.3;                       // m
  std::filesystem::path controller;                 // the controller file; empty: none named
  std::vector<Phase> phases;                        // at least one
};

inline constexpr double kMaxSpeed = 2.5;      // m/s (the LAUV tops out near 2 m/s)
inline constexpr double kMaxDepth = 100.0;    // m (the LAUV's rated depth)
inline constexpr double kMaxPhaseTime = 1e5;  // s: a day-long phase is a typo

/// Parses mission YAML; `source` names the file in errors and a relative
/// `controller` path is taken relative to `base_dir`. Throws MissionFileError.
Mission parse_mission(std::string_view yaml, const std::string& source,
                      const std::filesystem::path& base_dir = {});
/// Reads and parses a mission file (its controller key relative to the
/// file's folder). Throws MissionFileError.
Mission load_mission(const std::filesystem::path& path);

const char* to_string(PhaseEnd end);

// ---------------------------------------------------------------------------
// The declaration.

/// "" unless phases[i] ends surfaced and is not the last phase.
std::string surfaced_problem(const Mission& m, std::size_t i);
/// "" when phases[i] has a name no earlier phase has.
std::string duplicate_phase_problem(const Mission& m, std::size_t i);

template <class A>
void serialize(A& a, Phase& p) {
  using model::between;
  a.field("name", p.name, {.required = true, .doc = "unique; the summary and the log name it"});
  a.rule("name",
         [&](const auto&) -> std::string { return p.name.empty() ? "must not be empty" : ""; });
  a.field("speed", p.speed,
          {.unit = "m/s",
           .range = between(0, kMaxSpeed),
           .required = true,
           .doc = "through the water"});
  a.field("depth", p.depth,
          {.unit = "m",
           .range = between(0, kMaxDepth),
           .required = true,
           .doc = "positive down; 0: the surface"});
  a.field("heading_deg", p.heading,
          {.unit = "deg",
           .range = between(-360, 360),
           .scale = model::kDegree,
           .required = true,
           .doc = "0 north, 90 east"});
  a.choice("until", p.end,
           {{"time", PhaseEnd::kTime},
            {"depth_reached", PhaseEnd::kDepthReached},
            {"heading_reached", PhaseEnd::kHeadingReached},
            {"surfaced", PhaseEnd::kSurfaced}},
           {.doc = "time: after duration; depth_reached: within depth_tolerance; heading_reached: "
                   "within heading_tolerance_deg; surfaced: above surface_depth (last phase)"});
  // Before duration's own range: a timed phase without one says so here.
  a.rule("until", [&, given = a.given("duration")](const auto&) -> std::string {
    return p.end == PhaseEnd::kTime && !given ? "a phase that ends on time needs duration (s)" : "";
  });
  a.field("duration", p.duration,
          {.unit = "s",
           .range = p.end == PhaseEnd::kTime ? between(0.1, kMaxPhaseTime) : model::Range{},
           .doc = "for until: time, and required there"});
  a.rule("duration", [&, given = a.given("duration")](const auto&) -> std::string {
    return p.end != PhaseEnd::kTime && given
               ? "only for until: time; a phase that ends on a condition has timeout"
               : "";
  });
  a.field("timeout", p.timeout,
          {.unit = "s",
           .range = between(0.1, kMaxPhaseTime),
           .doc = "for the conditions: not over by then is a mission failure"});
  a.rule("timeout", [&, given = a.given("timeout")](const auto&) -> std::string {
    return p.end == PhaseEnd::kTime && given
               ? "only for a phase that ends on a condition (until); this one has duration"
               : "";
  });
  a.rule("speed", [&](const auto&) -> std::string {
    return p.end == PhaseEnd::kDepthReached && p.speed <= 0.0
               ? "a phase that ends at a depth needs speed > 0 (the fins steer only when moving)"
               : "";
  });
  a.field("score", p.score,
          {.doc = "count its depth and heading errors in the summary, after settle_time"});
}

template <class A>
void serialize(A& a, Mission& m) {
  using model::between;
  a.field("name", m.name, {.doc = "for the summary; \"\": the file's name"});
  a.field("settle_time", m.settle_time,
          {.unit = "s",
           .range = between(0, kMaxPhaseTime),
           .doc = "of each scored phase not counted (the transient)"});
  a.field("depth_tolerance", m.depth_tolerance,
          {.unit = "m", .range = between(0.01, 10), .doc = "for until: depth_reached"});
  a.field("heading_tolerance_deg", m.heading_tolerance,
          {.unit = "deg",
           .range = between(0.1, 90),
           .scale = model::kDegree,
           .doc = "for until: heading_reached"});
  a.field("surface_depth", m.surface_depth,
          {.unit = "m", .range = between(0.05, 5), .doc = "for until: surfaced"});
  a.field("controller", m.controller,
          {.must_exist = true,
           .what = "controller file",
           .doc = "the controller file (gains and plant numbers), relative to this file; none: "
                  "the LAUV's compiled in. lauvsim-autopilot's --controller wins over it"});
  a.sections("phases", m.phases,
             {.required = true, .min_items = 1, .doc = "flown in order, each until its end"});
  for (std::size_t i = 0; i < m.phases.size(); ++i) {
    const std::string key = "phases[" + std::to_string(i) + "].depth";
    a.rule(key.c_str(), [&m, i](const auto&) -> std::string {
      return m.phases[i].end == PhaseEnd::kSurfaced && m.phases[i].depth >= m.surface_depth
                 ? "a phase that ends surfaced must aim above surface_depth (use 0)"
                 : "";
    });
  }
  for (std::size_t i = 0; i < m.phases.size(); ++i) {
    const std::string key = "phases[" + std::to_string(i) + "].until";
    a.rule(key.c_str(), [&m, i](const auto&) { return surfaced_problem(m, i); });
  }
  for (std::size_t i = 1; i < m.phases.size(); ++i) {
    const std::string key = "phases[" + std::to_string(i) + "].name";
    a.rule(key.c_str(), [&m, i](const auto&) { return duplicate_phase_problem(m, i); });
  }
}

}  // namespace lauv::autopilot
