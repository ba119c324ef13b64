// The bridge between the vehicle's DDS domain and the shore's: one
// participant in each, and per forwarded topic a reader on the source side,
// a writer on the other, the newest sample kept and sent on a timer at most
// rate_hz, and byte counters for the budget.
//
// Samples cross without the bridge knowing their C type: the reader takes the
// serialized sample (dds_takecdr), its CDR size is the payload size counted
// against the budget, and it is deserialized with the catalogue entry's
// descriptor into one buffer of the descriptor's size and written as a sample
// on the other side. (dds_writecdr of the same serdata is not used: in Cyclone
// 0.10 a serdata belongs to its domain's sertype, and the two sides are two
// domains.)
//
// A daemon-wide sample sent to the shore (lauvsim/telemetry) gets the
// bridge's vehicle name in its empty header.vehicle, so a shore console that
// sees several vehicles' bridges can tell whose daemon it describes.
//
// The bridge only reads on the vehicle side, except for the short to_vehicle
// list (the abort), written with the catalogue's keep-last QoS, so it never
// blocks the daemon; on the shore side its writers are keep-last 1, so a
// vanished shore never blocks it either.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "bridge_config.hpp"
#include "lauv/dds/endpoint.hpp"

namespace lauv::bridge {

struct RouteStats {
  std::string topic;
  ToWhere to = ToWhere::kShore;
  double rate_hz = 0;
  std::uint64_t received = 0;  // valid samples taken on the source side
  std::uint64_t sent = 0;      // written on the other side
  std::uint64_t bytes = 0;     // CDR payload of the samples sent
  std::uint32_t last_sample_bytes = 0;
  std::uint64_t write_errors = 0;
  std::uint64_t window_bytes = 0;  // since the last report
};

class Bridge {
 public:
  using Clock = std::chrono::steady_clock;
  /// Creates both participants and every reader and writer. Throws
  /// dds::DdsError or std::runtime_error.
  explicit Bridge(const BridgeConfig& config);
  ~Bridge();
  Bridge(const Bridge&) = delete;
  Bridge& operator=(const Bridge&) = delete;

  /// Takes what has arrived and sends what is due at `now`. Never blocks.
  void poll(Clock::time_point now) noexcept;
  /// The per-topic figures since the start.
  const std::vector<RouteStats>& stats() const noexcept { return stats_; }
  /// Zeroes the window counters (after a report).
  void reset_window() noexcept;

 private:
  struct Link;
  BridgeConfig config_;
  dds::Participant vehicle_;
  dds::Participant shore_;
  std::vector<std::unique_ptr<Link>> links_;
  std::vector<RouteStats> stats_;
};

}  // namespace lauv::bridge
