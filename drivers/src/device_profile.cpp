#include "lauv/drivers/device_profile.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <set>
#include <sstream>

namespace lauv::drivers {
namespace {

using model::YamlSection;

constexpr YamlSection::Keys kTopKeys = {"imu", "depth",     "gps",      "lbl",
                                        "dvl", "altimeter", "actuators"};
constexpr YamlSection::Keys kTimingKeys = {"rate_hz", "period_s", "phase_ticks", "latency_s",
                                           "jitter",  "jitter_s", "histogram",   "dropout"};
constexpr YamlSection::Keys kNoiseKeys = {"white_sigma",     "bias",         "bias_sigma",
                                          "bias_walk_sigma", "scale_factor", "quantisation"};

std::string text_of(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

double at_least(const YamlSection& s, const char* key, double fallback, double min) {
  const double v = s.number_or(key, fallback);
  if (v < min)
    s.fail(key, "must be >= " + text_of(min) + ", got " + text_of(v));
  return v;
}

double positive(const YamlSection& s, const char* key, double fallback) {
  const double v = s.number_or(key, fallback);
  if (!(v > 0.0))
    s.fail(key, "must be > 0, got " + text_of(v));
  return v;
}

double probability(const YamlSection& s, const char* key, double fallback) {
  const double v = s.number_or(key, fallback);
  if (v < 0.0 || v > 1.0)
    s.fail(key, "a probability must be in [0, 1], got " + text_of(v));
  return v;
}

ConfigLocation where(const YamlSection& s, const char* key) {
  return {s.source(), s.line(key), s.child(key)};
}

struct Context {
  std::filesystem::path base_dir;
  std::int64_t tick_ns;
};

TimingProfile parse_timing(const YamlSection& parent, const Context& c) {
  const YamlSection s = parent.section("timing", {}, kTimingKeys);
  TimingProfile t;
  if (s.has("rate_hz") == s.has("period_s"))
    s.fail("rate_hz", "give exactly one of rate_hz and period_s");
  if (s.has("rate_hz")) {
    t.rate_hz = s.number("rate_hz");
    t.rate_location = where(s, "rate_hz");
  } else {
    const double period = positive(s, "period_s", 1.0);
    t.rate_hz = 1.0 / period;
    t.rate_location = where(s, "period_s");
  }
  const std::int64_t period_ticks = ticks_per_sample(t.rate_hz, c.tick_ns, t.rate_location);
  t.phase_ticks = s.integer_or("phase_ticks", 0);
  if (t.phase_ticks < 0 || t.phase_ticks >= period_ticks) {
    s.fail("phase_ticks", "must be in [0, " + std::to_string(period_ticks) +
                              ") (the ticks between two samples), got " +
                              std::to_string(t.phase_ticks));
  }
  t.latency_s = at_least(s, "latency_s", 0.0, 0.0);
  const std::string jitter =
      s.choice_or("jitter", {"none", "normal", "uniform", "exponential", "histogram"}, "none");
  if (jitter == "none")
    t.jitter = JitterKind::kNone;
  else if (jitter == "normal")
    t.jitter = JitterKind::kNormal;
  else if (jitter == "uniform")
    t.jitter = JitterKind::kUniform;
  else if (jitter == "exponential")
    t.jitter = JitterKind::kExponential;
  else
    t.jitter = JitterKind::kHistogram;
  const bool parametric = t.jitter == JitterKind::kNormal || t.jitter == JitterKind::kUniform ||
                          t.jitter == JitterKind::kExponential;
  if (parametric) {
    t.jitter_s = at_least(s, "jitter_s", 0.0, 0.0);
  } else if (s.has("jitter_s")) {
    s.fail("jitter_s", "is for jitter normal, uniform or exponential (jitter is " + jitter + ")");
  }
  if (t.jitter == JitterKind::kHistogram) {
    const std::filesystem::path file = c.base_dir / s.text("histogram");
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec))
      s.fail("histogram", "cannot read the latency histogram " + file.string() + ": no such file");
    t.histogram = load_latency_histogram(file);
  } else if (s.has("histogram")) {
    s.fail("histogram", "is for jitter: histogram (jitter is " + jitter + ")");
  }
  t.dropout = probability(s, "dropout", 0.0);
  return t;
}

NoiseProfile parse_noise(const YamlSection& parent, const char* key) {
  NoiseProfile n;
  if (!parent.has(key))
    return n;
  const YamlSection s = parent.section(key, {}, kNoiseKeys);
  n.white_sigma = at_least(s, "white_sigma", 0.0, 0.0);
  n.bias = s.number_or("bias", 0.0);
  n.bias_sigma = at_least(s, "bias_sigma", 0.0, 0.0);
  n.bias_walk_sigma = at_least(s, "bias_walk_sigma", 0.0, 0.0);
  n.scale_factor = s.number_or("scale_factor", 0.0);
  if (!(n.scale_factor > -1.0))
    s.fail("scale_factor",
           "must be > -1 (the output is (1 + s) x), got " + text_of(n.scale_factor));
  n.quantisation = at_least(s, "quantisation", 0.0, 0.0);
  return n;
}

// A [min, max] range of a sensor: 0 <= min < max.
void parse_range(const YamlSection& s, const char* min_key, const char* max_key, double& min,
                 double& max) {
  min = at_least(s, min_key, min, 0.0);
  max = s.number_or_infinity(max_key, max);
  if (!(max > min))
    s.fail(max_key, "must be > " + std::string(min_key) + " (" + text_of(min) + ")");
}

ImuProfile parse_imu(const YamlSection& top, const Context& c) {
  const YamlSection s =
      top.section("imu", {"timing"}, {"gyro", "accelerometer", "roll_pitch", "yaw", "heading"});
  ImuProfile p;
  p.timing = parse_timing(s, c);
  p.gyro = parse_noise(s, "gyro");
  p.accelerometer = parse_noise(s, "accelerometer");
  p.roll_pitch = parse_noise(s, "roll_pitch");
  p.yaw = parse_noise(s, "yaw");
  p.heading = parse_noise(s, "heading");
  return p;
}

DepthProfile parse_depth(const YamlSection& top, const Context& c) {
  const YamlSection s = top.section(
      "depth", {"timing"}, {"pressure", "atmospheric_pressure_pa", "driver_water_density"});
  DepthProfile p;
  p.timing = parse_timing(s, c);
  p.pressure = parse_noise(s, "pressure");
  p.atmospheric_pressure_pa = positive(s, "atmospheric_pressure_pa", p.atmospheric_pressure_pa);
  p.driver_water_density = at_least(s, "driver_water_density", 0.0, 0.0);
  return p;
}

GpsProfile parse_gps(const YamlSection& top, const Context& c) {
  const YamlSection s =
      top.section("gps", {"timing"},
                  {"antenna_height_m", "max_antenna_depth_m", "time_to_first_fix_s", "satellites",
                   "hdop", "horizontal", "vertical", "speed", "course"});
  GpsProfile p;
  p.timing = parse_timing(s, c);
  p.antenna_height_m = s.number_or("antenna_height_m", p.antenna_height_m);
  p.max_antenna_depth_m = at_least(s, "max_antenna_depth_m", p.max_antenna_depth_m, 0.0);
  p.time_to_first_fix_s = at_least(s, "time_to_first_fix_s", p.time_to_first_fix_s, 0.0);
  const std::int64_t sats = s.integer_or("satellites", p.satellites);
  if (sats < 1 || sats > 255)
    s.fail("satellites", "must be in [1, 255], got " + std::to_string(sats));
  p.satellites = static_cast<std::uint32_t>(sats);
  p.hdop = positive(s, "hdop", p.hdop);
  p.horizontal = parse_noise(s, "horizontal");
  p.vertical = parse_noise(s, "vertical");
  p.speed = parse_noise(s, "speed");
  p.course = parse_noise(s, "course");
  return p;
}

LblProfile parse_lbl(const YamlSection& top, const Context& c) {
  const YamlSection s = top.section(
      "lbl", {"timing", "beacons"},
      {"sound_speed", "turnaround_s", "min_depth_m", "max_range_m", "reply_loss", "range"});
  LblProfile p;
  p.timing = parse_timing(s, c);
  std::set<std::int64_t> ids;
  for (const YamlSection& b : s.sections("beacons", {"id", "position_ned"})) {
    const std::int64_t id = b.integer("id");
    if (id < 0 || id > std::numeric_limits<std::uint32_t>::max())
      b.fail("id", "must be in [0, 4294967295], got " + std::to_string(id));
    if (!ids.insert(id).second)
      b.fail("id", "beacon id " + std::to_string(id) + " is given twice");
    p.beacons.push_back({static_cast<std::uint32_t>(id), b.vector3("position_ned")});
  }
  p.sound_speed = positive(s, "sound_speed", p.sound_speed);
  p.turnaround_s = at_least(s, "turnaround_s", p.turnaround_s, 0.0);
  p.min_depth_m = s.number_or("min_depth_m", p.min_depth_m);
  p.max_range_m = positive(s, "max_range_m", p.max_range_m);
  p.reply_loss = probability(s, "reply_loss", p.reply_loss);
  p.range = parse_noise(s, "range");
  return p;
}

DvlProfile parse_dvl(const YamlSection& top, const Context& c) {
  const YamlSection s =
      top.section("dvl", {"timing"}, {"min_altitude_m", "max_altitude_m", "velocity", "altitude"});
  DvlProfile p;
  p.timing = parse_timing(s, c);
  parse_range(s, "min_altitude_m", "max_altitude_m", p.min_altitude_m, p.max_altitude_m);
  p.velocity = parse_noise(s, "velocity");
  p.altitude = parse_noise(s, "altitude");
  return p;
}

AltimeterProfile parse_altimeter(const YamlSection& top, const Context& c) {
  const YamlSection s =
      top.section("altimeter", {"timing"}, {"min_range_m", "max_range_m", "altitude"});
  AltimeterProfile p;
  p.timing = parse_timing(s, c);
  parse_range(s, "min_range_m", "max_range_m", p.min_range_m, p.max_range_m);
  p.altitude = parse_noise(s, "altitude");
  return p;
}

ActuatorProfile parse_actuators(const YamlSection& top, const Context& c) {
  ActuatorProfile p;
  if (!top.has("actuators"))
    return p;
  const YamlSection s = top.section(
      "actuators", {}, {"command_timeout_s", "thruster_feedback_rate_hz", "fin_feedback_rate_hz"});
  const double timeout = at_least(s, "command_timeout_s", 0.5, 0.0);
  p.command_timeout = platform::Duration(std::llround(timeout * 1e9));
  p.thruster_feedback_rate_hz =
      s.number_or("thruster_feedback_rate_hz", p.thruster_feedback_rate_hz);
  ticks_per_sample(p.thruster_feedback_rate_hz, c.tick_ns, where(s, "thruster_feedback_rate_hz"));
  p.fin_feedback_rate_hz = s.number_or("fin_feedback_rate_hz", p.fin_feedback_rate_hz);
  ticks_per_sample(p.fin_feedback_rate_hz, c.tick_ns, where(s, "fin_feedback_rate_hz"));
  return p;
}

}  // namespace

model::YamlSection::Keys device_profile_keys() {
  return kTopKeys;
}

DeviceProfile parse_device_profile(const model::YamlSection& top,
                                   const std::filesystem::path& base_dir,
                                   platform::Duration tick_period) {
  const Context c{base_dir, tick_period.count()};
  DeviceProfile p;
  p.source = top.source();
  if (top.has("imu"))
    p.imu = parse_imu(top, c);
  if (top.has("depth"))
    p.depth = parse_depth(top, c);
  if (top.has("gps"))
    p.gps = parse_gps(top, c);
  if (top.has("lbl"))
    p.lbl = parse_lbl(top, c);
  if (top.has("dvl"))
    p.dvl = parse_dvl(top, c);
  if (top.has("altimeter"))
    p.altimeter = parse_altimeter(top, c);
  p.actuators = parse_actuators(top, c);
  return p;
}

DeviceProfile parse_device_profile(std::string_view text, const std::string& source,
                                   const std::filesystem::path& base_dir,
                                   platform::Duration tick_period) {
  const YamlSection top = YamlSection::parse(text, source, {}, kTopKeys);
  return parse_device_profile(top, base_dir, tick_period);
}

DeviceProfile load_device_profile(const std::filesystem::path& path,
                                  platform::Duration tick_period) {
  const std::string text = model::read_config_file(path, "device file");
  return parse_device_profile(text, path.string(), path.parent_path(), tick_period);
}

}  // namespace lauv::drivers
