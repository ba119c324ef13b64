// No second simulator on the daemon's domain: another participant writing
// any of its topics (a vehicle's streams, the sim clock, the telemetry) would
// mix its samples with ours, and a controller that follows the newest clock
// would follow it. Before the daemon publishes, it looks (dds.discovery_wait_s)
// and refuses to start naming the other (unless dds.refuse_other_publishers
// is false); while it runs, the supervisor polls, logs each newcomer and
// counts it in the telemetry (DaemonTelemetry.other_publishers).
#pragma once

#include <atomic>
#include <stdexcept>
#include <string>
#include <vector>

#include "lauv/daemon/daemon_config.hpp"
#include "lauv/dds/discovery.hpp"

namespace lauv::daemon {

/// Another participant writes this daemon's topics; what() names it.
class OtherSimulatorError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The topics a daemon with `config` writes: each vehicle's streams of the
/// topic catalogue, the sim clock and the telemetry.
std::vector<std::string> daemon_topics(const DaemonConfig& config);

class OtherSimulatorWatch {
 public:
  /// Looks for dds.discovery_wait_s; throws OtherSimulatorError if another
  /// participant writes one of the topics and dds.refuse_other_publishers,
  /// else logs each one as a warning. Throws dds::DdsError.
  OtherSimulatorWatch(const dds::Participant& participant, const DaemonConfig& config);

  /// Supervisor thread: logs the participants that started writing the
  /// daemon's topics since the last call; how many there have been.
  std::uint32_t poll();
  std::uint32_t seen() const noexcept { return seen_.load(std::memory_order_relaxed); }

 private:
  /// The participants found writing our topics since the last call, as
  /// "<who> writes <topic>".
  std::vector<std::string> newcomers();

  dds::PublicationWatch watch_;
  std::uint32_t domain_;
  std::atomic<std::uint32_t> seen_{0};  // watch_.participants_seen(), for other threads
};

}  // namespace lauv::daemon
