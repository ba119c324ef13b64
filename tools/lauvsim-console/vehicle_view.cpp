#include "vehicle_view.hpp"

#include <algorithm>
#include <cctype>
#include <cstring>

namespace lauv::console {

double age_s(Clock::time_point received, Clock::time_point now) noexcept {
  return std::chrono::duration<double>(now - received).count();
}

bool is_stale(std::uint64_t count, double mean_interval_s, double age,
              const StalePolicy& p) noexcept {
  if (count == 0)
    return false;
  const double limit = count < 2 ? p.first_s : std::max(p.min_s, p.factor * mean_interval_s);
  return age > limit;
}

void VehicleView::apply(const lauv_msg_GroundTruth& m, Clock::time_point now) {
  note(truth, m, now);
}
void VehicleView::apply(const lauv_msg_DepthSensor& m, Clock::time_point now) {
  note(depth, m, now);
}
void VehicleView::apply(const lauv_msg_Gps& m, Clock::time_point now) {
  note(gps, m, now);
}
void VehicleView::apply(const lauv_msg_Dvl& m, Clock::time_point now) {
  note(dvl, m, now);
}
void VehicleView::apply(const lauv_msg_Ctd& m, Clock::time_point now) {
  note(ctd, m, now);
}
void VehicleView::apply(const lauv_msg_LblRange& m, Clock::time_point now) {
  if (lbl.count(m.beacon_id) == 0 && lbl.size() >= kMaxBeacons) {
    ++beacons_refused;
    return;
  }
  lbl[m.beacon_id].update(m, now);
  note(lbl_any, m, now);
}
void VehicleView::apply(const lauv_msg_ThrusterState& m, Clock::time_point now) {
  note(thruster, m, now);
}
void VehicleView::apply(const lauv_msg_FinState& m, Clock::time_point now) {
  note(fins, m, now);
}
void VehicleView::apply(const lauv_msg_DaemonTelemetry& m, Clock::time_point now) {
  note(telemetry, m, now);
}

bool VehicleView::lbl_stale(std::uint32_t beacon, Clock::time_point now,
                            const StalePolicy& p) const noexcept {
  const auto it = lbl.find(beacon);
  if (it == lbl.end())
    return false;
  const double beacons = static_cast<double>(lbl.size());
  return is_stale(lbl_any, now, p) || is_stale(lbl_any.count, lbl_any.mean_interval_s * beacons,
                                               age_s(it->second.received, now), p);
}

double VehicleView::sim_time_s() const noexcept {
  std::int64_t ns = -1;
  auto newest = [&](const auto& l) {
    if (l.has())
      ns = std::max<std::int64_t>(ns, l.msg.header.sim_time_ns);
  };
  newest(truth);
  newest(depth);
  newest(gps);
  newest(dvl);
  newest(ctd);
  newest(thruster);
  newest(fins);
  for (const auto& [id, l] : lbl)
    newest(l);
  return ns < 0 ? -1.0 : static_cast<double>(ns) * 1e-9;
}

std::string VehicleView::stale_streams(Clock::time_point now, const StalePolicy& p) const {
  std::string out;
  auto check = [&](const auto& l, const std::string& what) {
    if (is_stale(l, now, p))
      out += (out.empty() ? "" : ",") + what;
  };
  check(truth, "truth");
  check(depth, "depth");
  check(gps, "gps");
  check(dvl, "dvl");
  check(ctd, "ctd");
  for (const auto& [id, l] : lbl)
    if (lbl_stale(id, now, p))
      out += (out.empty() ? "lbl" : ",lbl") + std::to_string(id);
  check(thruster, "thruster");
  check(fins, "fins");
  check(telemetry, "telemetry");
  return out;
}

VehicleView& ViewSet::vehicle(const std::string& name) {
  auto [it, added] = vehicles_.try_emplace(name);
  if (added)
    it->second.name = name;
  return it->second;
}

const VehicleView* ViewSet::find(const std::string& name) const {
  const auto it = vehicles_.find(name);
  return it == vehicles_.end() ? nullptr : &it->second;
}

void ViewSet::apply_telemetry(const lauv_msg_DaemonTelemetry& m, Clock::time_point now) {
  const std::string_view named(m.header.vehicle,
                               strnlen(m.header.vehicle, sizeof m.header.vehicle));
  if (!named.empty()) {
    const auto it = vehicles_.find(std::string(named));
    if (it == vehicles_.end())
      ++telemetry_unmatched_;
    else
      it->second.apply(m, now);
    return;
  }
  for (auto& [name, v] : vehicles_)
    v.apply(m, now);
}

}  // namespace lauv::console
