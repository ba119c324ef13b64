// What the console knows of each vehicle: the newest sample of every stream
// it shows, when that sample arrived here, and how often the stream has been
// arriving, so that a stream which stops (a lost radio link, a stopped
// bridge, a failed sensor) is marked stale by its own rhythm. Pure data: no
// DDS entities, no terminal (tested on its own).
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>

#include "lauv/msg/actuators.h"
#include "lauv/msg/sensors.h"
#include "lauv/msg/simulation.h"

namespace lauv::console {

using Clock = std::chrono::steady_clock;

/// A stream is stale once its newest sample is older than `factor` times the
/// mean interval between its arrivals, but never sooner than `min_s`; until
/// an interval is known (one sample so far), after `first_s`.
struct StalePolicy {
  double factor = 3.0;
  double min_s = 1.0;
  double first_s = 5.0;
};

/// The newest sample of one stream.
template <class T>
struct Latest {
  T msg{};
  Clock::time_point received{};
  double mean_interval_s = 0;  // of arrivals, exponentially weighted
  std::uint64_t count = 0;

  bool has() const noexcept { return count > 0; }
  void update(const T& m, Clock::time_point now) noexcept {
    if (count > 0) {
      const double dt = std::chrono::duration<double>(now - received).count();
      // α = 0.25: follows a rate change within a few samples, steady against jitter.
      mean_interval_s = count == 1 ? dt : 0.75 * mean_interval_s + 0.25 * dt;
    }
    msg = m;
    received = now;
    ++count;
  }
};

/// Age of the newest sample, s (0 if none).
double age_s(Clock::time_point received, Clock::time_point now) noexcept;
/// False when there is no sample at all (that is "no data", not stale).
bool is_stale(std::uint64_t count, double mean_interval_s, double age,
              const StalePolicy& p) noexcept;

template <class T>
bool is_stale(const Latest<T>& l, Clock::time_point now, const StalePolicy& p) noexcept {
  return is_stale(l.count, l.mean_interval_s, age_s(l.received, now), p);
}

struct VehicleView {
  /// Beacon ids come from the wire: more distinct ones than any LBL network
  /// has are refused (counted), so bad samples cannot grow the view.
  static constexpr std::size_t kMaxBeacons = 16;

  std::string name;
  Latest<lauv_msg_GroundTruth> truth;
  Latest<lauv_msg_DepthSensor> depth;
  Latest<lauv_msg_Gps> gps;
  Latest<lauv_msg_Dvl> dvl;
  Latest<lauv_msg_Ctd> ctd;
  std::map<std::uint32_t, Latest<lauv_msg_LblRange>> lbl;  // by beacon id
  Latest<lauv_msg_LblRange> lbl_any;  // the newest of any beacon: the stream's rhythm
  Latest<lauv_msg_ThrusterState> thruster;
  Latest<lauv_msg_FinState> fins;
  Latest<lauv_msg_DaemonTelemetry> telemetry;  // of the daemon that simulates it
  std::uint64_t updates = 0;                   // samples applied, all streams
  std::uint64_t beacons_refused = 0;           // LBL samples of a 17th beacon id

  // Samples read from this vehicle's topics ("<name>/<device>").
  void apply(const lauv_msg_GroundTruth& m, Clock::time_point now);
  void apply(const lauv_msg_DepthSensor& m, Clock::time_point now);
  void apply(const lauv_msg_Gps& m, Clock::time_point now);
  void apply(const lauv_msg_Dvl& m, Clock::time_point now);
  void apply(const lauv_msg_Ctd& m, Clock::time_point now);
  void apply(const lauv_msg_LblRange& m, Clock::time_point now);
  void apply(const lauv_msg_ThrusterState& m, Clock::time_point now);
  void apply(const lauv_msg_FinState& m, Clock::time_point now);
  void apply(const lauv_msg_DaemonTelemetry& m, Clock::time_point now);

  /// Beacons reply in turn, so one beacon's range is stale by the LBL
  /// stream's interval times the number of beacons seen, or when the whole
  /// stream is.
  bool lbl_stale(std::uint32_t beacon, Clock::time_point now, const StalePolicy& p) const noexcept;

  /// The newest sim time among its streams, s (−1 if nothing arrived).
  double sim_time_s() const noexcept;
  /// Every stream that has data and is stale at `now`, comma-separated
  /// ("depth,gps,lbl2"); empty when all are fresh.
  std::string stale_streams(Clock::time_point now, const StalePolicy& p) const;

 private:
  template <class T>
  void note(Latest<T>& l, const T& m, Clock::time_point now) noexcept {
    l.update(m, now);
    ++updates;
  }
};

/// All vehicles seen, by name, in name order (the list's order).
class ViewSet {
 public:
  /// The vehicle `name`, added if new.
  VehicleView& vehicle(const std::string& name);
  const VehicleView* find(const std::string& name) const;
  const std::map<std::string, VehicleView>& vehicles() const noexcept { return vehicles_; }
  std::size_t size() const noexcept { return vehicles_.size(); }

  /// Daemon telemetry goes to the vehicle its header names (a bridge fills
  /// it in), if that vehicle is followed; with an empty name (read on a
  /// daemon's own domain, not through a bridge) it describes the daemon of
  /// every vehicle followed. Telemetry naming a vehicle that is not followed
  /// is counted, never added as a vehicle.
  void apply_telemetry(const lauv_msg_DaemonTelemetry& m, Clock::time_point now);
  std::uint64_t telemetry_unmatched() const noexcept { return telemetry_unmatched_; }

 private:
  std::map<std::string, VehicleView> vehicles_;
  std::uint64_t telemetry_unmatched_ = 0;
};

}  // namespace lauv::console
