// The console's side of DDS: one participant on the shore domain (or a
// daemon's own), the vehicles found from what is published there, and one
// reader per stream the console shows. A vehicle is found by discovery
// (lauv/drivers/vehicle_discovery.hpp), so the console needs no list of
// vehicles and sees a vehicle whose bridge starts later.
//
// Readers are best-effort, volatile, keep-last: that matches every writer the
// console can meet (the bridge's latched or best-effort shore writers, the
// daemon's own), and the console only ever wants the newest sample.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <set>
#include <string>

#include "lauv/dds/endpoint.hpp"
#include "lauv/drivers/vehicle_discovery.hpp"
#include "vehicle_view.hpp"

namespace lauv::console {

class ShoreSubscriber {
 public:
  static constexpr std::size_t kMaxVehicles = 64;

  /// Throws dds::DdsError (e.g. the profile's interface does not exist).
  explicit ShoreSubscriber(const dds::DomainConfig& domain);
  ~ShoreSubscriber();
  ShoreSubscriber(const ShoreSubscriber&) = delete;
  ShoreSubscriber& operator=(const ShoreSubscriber&) = delete;

  /// Reads `vehicle`'s streams from now on, before it is discovered. False
  /// if the name cannot name DDS topics (letters, digits, _; ≤ 31) or the
  /// vehicle limit is reached.
  bool watch(const std::string& vehicle, ViewSet& views);
  /// Finds new vehicles and takes every sample that arrived into `views`.
  /// Never blocks. Returns the number of samples applied.
  std::size_t poll(ViewSet& views, Clock::time_point now);

  const dds::Participant& participant() const noexcept { return participant_; }
  /// Vehicles not followed because kMaxVehicles were already.
  std::size_t vehicles_refused() const noexcept { return refused_.size(); }

 private:
  struct VehicleReaders;
  void discover(ViewSet& views);

  dds::Participant participant_;
  drivers::VehicleDiscovery discovery_;
  dds::Reader<lauv_msg_DaemonTelemetry> telemetry_;
  std::map<std::string, std::unique_ptr<VehicleReaders>> readers_;
  std::set<std::string> refused_;
};

}  // namespace lauv::console
