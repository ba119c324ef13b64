#include "lauv/autopilot/mission.hpp"

#include <cmath>

namespace lauv::autopilot {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kMaxPhaseTime = 1e5;  // s: a day-long phase is a typo

double in_range(const model::YamlSection& s, const char* key, double value, double lo, double hi,
                const char* unit) {
  if (!(value >= lo && value <= hi)) {
    s.fail(key, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "] " + unit +
                    ", not " + std::to_string(value));
  }
  return value;
}

PhaseEnd parse_end(const std::string& s) {
  if (s == "depth_reached")
    return PhaseEnd::kDepthReached;
  if (s == "heading_reached")
    return PhaseEnd::kHeadingReached;
  if (s == "surfaced")
    return PhaseEnd::kSurfaced;
  return PhaseEnd::kTime;
}

Phase parse_phase(const model::YamlSection& p, const Mission& m) {
  Phase ph;
  ph.name = p.text("name");
  if (ph.name.empty())
    p.fail("name", "must not be empty");
  ph.speed = in_range(p, "speed", p.number("speed"), 0.0, kMaxSpeed, "m/s");
  ph.depth = in_range(p, "depth", p.number("depth"), 0.0, kMaxDepth, "m");
  const double h = in_range(p, "heading_deg", p.number("heading_deg"), -360.0, 360.0, "deg");
  ph.heading = std::fmod(h * kDeg + 2.0 * M_PI, 2.0 * M_PI);
  ph.end = parse_end(
      p.choice_or("until", {"time", "depth_reached", "heading_reached", "surfaced"}, "time"));
  if (ph.end == PhaseEnd::kTime) {
    if (!p.has("duration"))
      p.fail("until", "a phase that ends on time needs duration (s)");
    if (p.has("timeout"))
      p.fail("timeout", "only for a phase that ends on a condition (until); this one has duration");
    ph.duration = in_range(p, "duration", p.number("duration"), 0.1, kMaxPhaseTime, "s");
  } else {
    if (p.has("duration"))
      p.fail("duration", "only for until: time; a phase that ends on a condition has timeout");
    ph.timeout = in_range(p, "timeout", p.number_or("timeout", 120.0), 0.1, kMaxPhaseTime, "s");
  }
  if (ph.end == PhaseEnd::kSurfaced && ph.depth >= m.surface_depth)
    p.fail("depth", "a phase that ends surfaced must aim above surface_depth (use 0)");
  if (ph.end == PhaseEnd::kDepthReached && ph.speed <= 0.0)
    p.fail("speed",
           "a phase that ends at a depth needs speed > 0 (the fins steer only when moving)");
  ph.score = p.boolean_or("score", false);
  return ph;
}

}  // namespace

MissionFileError::MissionFileError(const model::ConfigFileError& e)
    : model::ConfigFileError(e.file(), e.line(), e.key(), e.problem()) {}

Mission parse_mission(std::string_view yaml, const std::string& source) {
  using model::YamlSection;
  try {
    const YamlSection top = YamlSection::parse(
        yaml, source, {"phases"},
        {"name", "settle_time", "depth_tolerance", "heading_tolerance_deg", "surface_depth"});
    Mission m;
    m.name = top.text_or("name", "");
    m.settle_time = in_range(top, "settle_time", top.number_or("settle_time", m.settle_time), 0.0,
                             kMaxPhaseTime, "s");
    m.depth_tolerance =
        in_range(top, "depth_tolerance", top.number_or("depth_tolerance", m.depth_tolerance), 0.01,
                 10.0, "m");
    m.heading_tolerance = in_range(top, "heading_tolerance_deg",
                                   top.number_or("heading_tolerance_deg", 5.0), 0.1, 90.0, "deg") *
                          kDeg;
    m.surface_depth = in_range(top, "surface_depth",
                               top.number_or("surface_depth", m.surface_depth), 0.05, 5.0, "m");
    const std::vector<YamlSection> phases =
        top.sections("phases", {"name", "speed", "depth", "heading_deg"},
                     {"until", "duration", "timeout", "score"}, 1);
    for (const YamlSection& p : phases)
      m.phases.push_back(parse_phase(p, m));
    for (std::size_t i = 0; i + 1 < m.phases.size(); ++i) {
      if (m.phases[i].end == PhaseEnd::kSurfaced)
        phases[i].fail("until", "surfaced ends the mission: it must be the last phase");
    }
    for (std::size_t i = 0; i < m.phases.size(); ++i) {
      for (std::size_t j = 0; j < i; ++j) {
        if (m.phases[i].name == m.phases[j].name)
          phases[i].fail("name", "phase '" + m.phases[i].name + "' is named twice");
      }
    }
    return m;
  } catch (const MissionFileError&) {
    throw;
  } catch (const model::ConfigFileError& e) {
    throw MissionFileError(e);
  }
}

Mission load_mission(const std::filesystem::path& path) {
  try {
    return parse_mission(model::read_config_file(path, "mission file"), path.string());
  } catch (const MissionFileError&) {
    throw;
  } catch (const model::ConfigFileError& e) {
    throw MissionFileError(e);
  }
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
