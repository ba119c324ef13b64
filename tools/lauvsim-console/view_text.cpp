#include "view_text.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

namespace lauv::console {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

double sim_s(const lauv_msg_Header& h) {
  return static_cast<double>(h.sim_time_ns) * 1e-9;
}

// Heading in [0, 360).
double heading_deg(double yaw) {
  const double d = std::fmod(yaw * kDeg, 360.0);
  return d < 0 ? d + 360.0 : d;
}

double speed(const lauv_msg_GroundTruth& t) {
  return std::sqrt(t.velocity[0] * t.velocity[0] + t.velocity[1] * t.velocity[1] +
                   t.velocity[2] * t.velocity[2]);
}

// "t 12.30 s, 0.4 s ago" or, past the stale limit, "t 12.30 s, STALE 7.2 s".
template <class T>
TextLine line(const char* label, const Latest<T>& l, Clock::time_point now, bool stale,
              const std::string& body) {
  if (!l.has())
    return {fmt::format("{:<10} no data", label), false};
  const double age = age_s(l.received, now);
  return {fmt::format("{:<10} {}   (t {:.2f} s, {}{:.1f} s{})", label, body, sim_s(l.msg.header),
                      stale ? "STALE " : "", age, stale ? "" : " ago"),
          stale};
}

template <class T>
TextLine line(const char* label, const Latest<T>& l, Clock::time_point now, const StalePolicy& p,
              const std::string& body) {
  return line(label, l, now, is_stale(l, now, p), body);
}

std::string fin_degrees(const double (&a)[4]) {
  return fmt::format("{:+.1f} {:+.1f} {:+.1f} {:+.1f} deg", a[0] * kDeg, a[1] * kDeg, a[2] * kDeg,
                     a[3] * kDeg);
}

}  // namespace

const char* mode_name(lauv_msg_ActuatorMode m) noexcept {
  switch (m) {
    case lauv_msg_ACTUATOR_IDLE:
      return "IDLE";
    case lauv_msg_ACTUATOR_ACTIVE:
      return "ACTIVE";
    case lauv_msg_ACTUATOR_FAILSAFE:
      return "FAILSAFE";
    case lauv_msg_ACTUATOR_ABORTED:
      return "ABORTED";
  }
  return "?";
}

std::string list_row(const VehicleView& v, Clock::time_point now, const StalePolicy& p) {
  const double t = v.sim_time_s();
  const std::string stale = v.stale_streams(now, p);
  return fmt::format("{:<16} {:>10} {:<9} {:>9}  {}", v.name,
                     t < 0 ? std::string("no data") : fmt::format("t {:.1f} s", t),
                     v.thruster.has() ? mode_name(v.thruster.msg.mode) : "-",
                     v.depth.has() ? fmt::format("{:.2f} m", v.depth.msg.depth) : std::string("-"),
                     stale.empty() ? "" : "STALE: " + stale);
}

std::vector<TextLine> detail_lines(const VehicleView& v, Clock::time_point now,
                                   const StalePolicy& p) {
  std::vector<TextLine> out;
  const auto& t = v.truth.msg;
  out.push_back(line("Position", v.truth, now, p,
                     fmt::format("N {:.1f} m  E {:.1f} m  depth {:.3f} m (truth)", t.position[0],
                                 t.position[1], t.position[2])));
  out.push_back(
      line("Depth", v.depth, now, p,
           fmt::format("{:.3f} m (sensor), {:.0f} Pa", v.depth.msg.depth, v.depth.msg.pressure)));
  out.push_back(
      line("Attitude", v.truth, now, p,
           fmt::format("roll {:+.1f}  pitch {:+.1f}  heading {:.1f} deg", t.attitude[0] * kDeg,
                       t.attitude[1] * kDeg, heading_deg(t.attitude[2]))));
  out.push_back(line("Speed", v.truth, now, p,
                     fmt::format("{:.2f} m/s  (u {:+.2f}  v {:+.2f}  w {:+.2f} m/s)", speed(t),
                                 t.velocity[0], t.velocity[1], t.velocity[2])));
  const auto& th = v.thruster.msg;
  out.push_back(
      line("Thruster", v.thruster, now, p,
           fmt::format("{}  command {:+.2f}  {:.0f} rpm  accepted {}  rejected {}",
                       mode_name(th.mode), th.command, th.rpm, th.accepted, th.rejected)));
  const auto& f = v.fins.msg;
  out.push_back(line(
      "Fins", v.fins, now, p,
      fmt::format("{}  {}  rejected {}", mode_name(f.mode), fin_degrees(f.angle), f.rejected)));
  const auto& g = v.gps.msg;
  out.push_back(line("GPS", v.gps, now, p,
                     g.valid ? fmt::format("fix, {} satellites, HDOP {:.1f}, {:.6f} {:.6f} deg",
                                           g.satellites, g.hdop, g.latitude, g.longitude)
                             : std::string("no fix")));
  const auto& d = v.dvl.msg;
  out.push_back(line("DVL", v.dvl, now, p,
                     d.bottom_lock ? fmt::format("bottom lock, altitude {:.1f} m", d.altitude)
                                   : std::string("no bottom lock")));
  const auto& c = v.ctd.msg;
  out.push_back(line("CTD", v.ctd, now, p,
                     fmt::format("{:.3f} °C  salinity {:.3f}  {:.4f} S/m  sound {:.1f} m/s",
                                 c.temperature, c.salinity, c.conductivity, c.sound_speed)));
  if (v.lbl.empty())
    out.push_back({fmt::format("{:<10} no data", "LBL"), false});
  for (const auto& [id, l] : v.lbl) {
    const std::string label = fmt::format("LBL #{}", id);
    out.push_back(
        line(label.c_str(), l, now, v.lbl_stale(id, now, p),
             l.msg.valid ? fmt::format("range {:.1f} m", l.msg.range) : std::string("no reply")));
  }
  const auto& m = v.telemetry.msg;
  TextLine daemon =
      line("Daemon", v.telemetry, now, p,
           fmt::format("wake-up p50/p99/max {:.0f}/{:.0f}/{:.0f} us  exec {:.0f}/{:.0f}/{:.0f} us  "
                       "CPU {:.2f} %  deadline misses {}{}",
                       m.wakeup_p50, m.wakeup_p99, m.wakeup_max, m.exec_p50, m.exec_p99, m.exec_max,
                       m.cpu_load_pct, m.deadline_misses, m.degraded ? "  DEGRADED (no RT)" : ""));
  out.push_back(daemon);
  return out;
}

std::string update_line(const VehicleView& v, Clock::time_point now, const StalePolicy& p) {
  auto num = [](bool has, double x, int decimals) {
    return has ? fmt::format("{:.{}f}", x, decimals) : std::string("-");
  };
  const bool tr = v.truth.has();
  const auto& t = v.truth.msg;
  std::string lbl;
  for (const auto& [id, l] : v.lbl)
    lbl += fmt::format("{}{}:{}", lbl.empty() ? "" : ",", id,
                       l.msg.valid ? fmt::format("{:.1f}", l.msg.range) : std::string("none"));
  const auto& m = v.telemetry.msg;
  const bool te = v.telemetry.has();
  const double sim = v.sim_time_s();
  const std::string stale = v.stale_streams(now, p);
  return fmt::format(
      "vehicle={} t={} n={} e={} d={} depth={} depth_t={} roll={} pitch={} heading={} speed={} "
      "thruster={} rpm={} fins={} gps={} sats={} dvl={} lbl={} temp={} sal={} wake_p99_us={} "
      "exec_p99_us={} "
      "cpu_pct={} misses={} degraded={} stale={}",
      v.name, num(sim >= 0, sim, 2), num(tr, t.position[0], 2), num(tr, t.position[1], 2),
      num(tr, t.position[2], 3), num(v.depth.has(), v.depth.msg.depth, 3),
      num(v.depth.has(), sim_s(v.depth.msg.header), 2), num(tr, t.attitude[0] * kDeg, 1),
      num(tr, t.attitude[1] * kDeg, 1), num(tr, heading_deg(t.attitude[2]), 1),
      num(tr, speed(t), 2), v.thruster.has() ? mode_name(v.thruster.msg.mode) : "-",
      num(v.thruster.has(), v.thruster.msg.rpm, 0), v.fins.has() ? mode_name(v.fins.msg.mode) : "-",
      v.gps.has() ? (v.gps.msg.valid ? "fix" : "nofix") : "-",
      v.gps.has() ? std::to_string(v.gps.msg.satellites) : "-",
      v.dvl.has() ? (v.dvl.msg.bottom_lock ? "lock" : "nolock") : "-", lbl.empty() ? "-" : lbl,
      num(v.ctd.has(), v.ctd.msg.temperature, 3), num(v.ctd.has(), v.ctd.msg.salinity, 3),
      num(te, m.wakeup_p99, 0), num(te, m.exec_p99, 0), num(te, m.cpu_load_pct, 2),
      te ? std::to_string(m.deadline_misses) : "-", te ? (m.degraded ? "yes" : "no") : "-",
      stale.empty() ? "none" : stale);
}

}  // namespace lauv::console
