// The mission file: its declaration is in mission.hpp; here are the rules
// that need more than a line and the loading entry points.
#include "lauv/autopilot/mission.hpp"

#include <cmath>

#include "lauv/model/config_reader.hpp"
#include "lauv/model/config_validator.hpp"

namespace lauv::autopilot {
namespace {

// The file gives any heading in [-360, 360] deg; the autopilot works in [0, 2π).
void wrap_headings(Mission& m) {
  for (Phase& p : m.phases)
    p.heading = std::fmod(p.heading + 2.0 * std::numbers::pi, 2.0 * std::numbers::pi);
}

// Read, validate, then the derived values; every ConfigFileError as a MissionFileError.
template <class Read>
Mission load(Read&& read) {
  try {
    model::ConfigOrigin origin;
    Mission m;
    read(m, origin);
    model::ConfigValidator::validate(m, origin);
    wrap_headings(m);
    return m;
  } catch (const MissionFileError&) {
    throw;
  } catch (const model::ConfigFileError& e) {
    throw MissionFileError(e);
  }
}

}  // namespace

MissionFileError::MissionFileError(const model::ConfigFileError& e)
    : model::ConfigFileError(e.file(), e.line(), e.key(), e.problem()) {}

std::string surfaced_problem(const Mission& m, std::size_t i) {
  return i + 1 < m.phases.size() && m.phases[i].end == PhaseEnd::kSurfaced
             ? "surfaced ends the mission: it must be the last phase"
             : "";
}

std::string duplicate_phase_problem(const Mission& m, std::size_t i) {
  for (std::size_t j = 0; j < i && i < m.phases.size(); ++j) {
    if (m.phases[j].name == m.phases[i].name)
      return "phase '" + m.phases[i].name + "' is named twice";
  }
  return "";
}

Mission parse_mission(std::string_view yaml, const std::string& source,
                      const std::filesystem::path& base_dir) {
  return load([&](Mission& m, model::ConfigOrigin& origin) {
    origin.file = source;
    origin.base_dir = base_dir;
    model::ConfigReader::read(yaml, m, origin);
  });
}

Mission load_mission(const std::filesystem::path& path) {
  return load([&](Mission& m, model::ConfigOrigin& origin) {
    model::ConfigReader::read_file(path, "mission file", m, origin);
  });
}

const char* to_string(PhaseEnd end) {
  switch (end) {
    case PhaseEnd::kTime:
      return "time";
    case PhaseEnd::kDepthReached:
      return "depth_reached";
    case PhaseEnd::kHeadingReached:
      return "heading_reached";
    case PhaseEnd::kSurfaced:
      return "surfaced";
  }
  return "?";
}

}  // namespace lauv::autopilot
