#include "summary_report.hpp"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace lauv::autopilot {
namespace {

constexpr double kDeg = 180.0 / M_PI;

nlohmann::json stats_json(const ErrorStats& s, double scale) {
  return {{"rms", s.rms() * scale}, {"max", s.max_abs * scale}, {"samples", s.samples}};
}

}  // namespace

void print_summary(std::ostream& out, const Autopilot& ap, const RunSummary& run) {
  const Mission& m = ap.mission();
  const ErrorStats d = ap.depth_error();
  const ErrorStats h = ap.heading_error();
  out << std::fixed << std::setprecision(3);
  out << "mission '" << m.name << "': " << run.result;
  if (!run.reason.empty())
    out << " (" << run.reason << ")";
  out << "\n  mission time: " << std::setprecision(2) << ap.mission_time() << " s of sim time, "
      << ap.steps() << " control steps, " << run.mode << "\n";
  out << std::setprecision(3) << "  depth error (scored phases after " << m.settle_time
      << " s settling): RMS " << d.rms() << " m, max " << d.max_abs << " m (" << d.samples
      << " samples)\n";
  out << "  heading error: RMS " << h.rms() * kDeg << " deg, max " << h.max_abs * kDeg << " deg ("
      << h.samples << " samples)\n";
  for (const PhaseRecord& p : ap.phases()) {
    out << std::setprecision(2) << "  phase " << p.name << ": " << p.start << " .. ";
    if (p.end >= 0.0)
      out << p.end << " s";
    else
      out << "(not finished)";
    if (p.depth.samples > 0) {
      out << std::setprecision(3) << ", depth RMS " << p.depth.rms() << " m max " << p.depth.max_abs
          << " m, heading RMS " << p.heading.rms() * kDeg << " deg max " << p.heading.max_abs * kDeg
          << " deg";
    }
    out << "\n";
  }
  out << "  commands: thruster " << run.thruster_commands << ", fins " << run.fin_commands;
  if (run.mode == "lockstep")
    out << ", acks " << run.acks << " (last tick " << run.last_tick << ")";
  out << "\n  samples:";
  for (const auto& [name, c] : run.topics) {
    out << " " << name << " " << c.samples;
    if (c.lost > 0)
      out << " (" << c.lost << " lost)";
    if (c.ignored > 0)
      out << " (" << c.ignored << " from a second writer, ignored)";
  }
  out << "\n";
}

void write_json_summary(const std::filesystem::path& path, const Autopilot& ap,
                        const RunSummary& run) {
  nlohmann::json j;
  j["mission"] = ap.mission().name;
  j["result"] = run.result;
  j["reason"] = run.reason;
  j["mode"] = run.mode;
  j["mission_time_s"] = ap.mission_time();
  j["control_steps"] = ap.steps();
  j["settle_time_s"] = ap.mission().settle_time;
  j["depth_error_m"] = stats_json(ap.depth_error(), 1.0);
  j["heading_error_deg"] = stats_json(ap.heading_error(), kDeg);
  nlohmann::json phases = nlohmann::json::array();
  for (const PhaseRecord& p : ap.phases()) {
    phases.push_back({{"name", p.name},
                      {"start_s", p.start},
                      {"end_s", p.end},
                      {"depth_error_m", stats_json(p.depth, 1.0)},
                      {"heading_error_deg", stats_json(p.heading, kDeg)}});
  }
  j["phases"] = phases;
  j["commands"] = {{"thruster", run.thruster_commands}, {"fins", run.fin_commands}};
  if (run.mode == "lockstep")
    j["lockstep"] = {{"acks", run.acks}, {"last_tick", run.last_tick}};
  nlohmann::json topics = nlohmann::json::object();
  for (const auto& [name, c] : run.topics)
    topics[name] = {{"samples", c.samples}, {"lost", c.lost}, {"ignored", c.ignored}};
  j["topics"] = topics;
  std::ofstream f(path);
  f << j.dump(2) << "\n";
  if (!f)
    throw std::runtime_error("cannot write the JSON summary '" + path.string() + "'");
}

}  // namespace lauv::autopilot
