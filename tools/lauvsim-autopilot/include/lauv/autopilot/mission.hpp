// The mission file: a short list of phases, each a set of references (speed,
// depth, heading) held until its end condition, e.g. config/missions/
// dive-turn-surface.yaml. Loading is strict and all-or-nothing, like the
// daemon's configuration: an unknown, missing or duplicate key, a wrong type, a
// non-finite or out-of-range value is a MissionFileError naming the file, the
// line and the dotted key (docs/autopilot.md describes the format).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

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
  double duration = 0.0;  // s, kTime only
  double timeout = 0.0;   // s, the other ends: not reached by then is a mission failure
  bool score = false;     // count its depth and heading errors in the summary (after settling)
};

struct Mission {
  std::string name;
  double settle_time = 10.0;         // s at the start of a scored phase not counted
  double depth_tolerance = 0.3;      // m
  double heading_tolerance = 0.087;  // rad (the file gives heading_tolerance_deg, default 5°)
  double surface_depth = 0.3;        // m
  std::vector<Phase> phases;         // at least one
};

inline constexpr double kMaxSpeed = 2.5;    // m/s (the LAUV tops out near 2 m/s)
inline constexpr double kMaxDepth = 100.0;  // m (the LAUV's rated depth)

/// Parses mission YAML; `source` names the file in errors. Throws MissionFileError.
Mission parse_mission(std::string_view yaml, const std::string& source);
/// Reads and parses a mission file. Throws MissionFileError.
Mission load_mission(const std::filesystem::path& path);

const char* to_string(PhaseEnd end);

}  // namespace lauv::autopilot
