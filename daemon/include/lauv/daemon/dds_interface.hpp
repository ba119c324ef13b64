// The daemon's DDS side, on threads of its own (the loop never touches DDS,
// design.md): one participant in the configured domain, the publisher thread
// (driver samples, ground truth, sim clock), the receiving thread (commands,
// lock-step acknowledgements) and the telemetry writer used by the supervisor.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <thread>

#include "lauv/daemon/command_counters.hpp"
#include "lauv/daemon/command_receiver.hpp"
#include "lauv/daemon/daemon_config.hpp"
#include "lauv/daemon/loop_runner.hpp"
#include "lauv/daemon/other_simulators.hpp"
#include "lauv/daemon/sample_publisher.hpp"
#include "lauv/daemon/telemetry.hpp"
#include "lauv/dds/domain.hpp"

namespace lauv::daemon {

class DdsInterface {
 public:
  /// Joins the domain and creates every reader and writer; throws
  /// dds::DdsError or std::runtime_error (e.g. an unreadable profile).
  DdsInterface(const DaemonConfig& config, platform::SpscQueue<drivers::OutgoingSample>& outgoing,
               platform::SpscQueue<drivers::ActuatorCommandEvent>& commands,
               platform::SpscQueue<FaultOrder>& fault_orders, LockstepGate* gate);
  ~DdsInterface();

  /// Starts the publisher and receiver threads; the publisher drains until
  /// `loop_finished`, sleeping on `sink`'s marks (which must outlive this).
  void start(const std::atomic<bool>& loop_finished, QueueSink& sink);
  /// Supervisor thread: one DaemonTelemetry sample.
  void publish_telemetry(const TelemetrySnapshot& t, std::int64_t ticks, int faults_active,
                         std::int64_t sim_time_ns, bool degraded);
  /// True if the run must stop (a lock-step controller missed its timeout).
  bool stop_requested() const noexcept { return receiver_.stop_requested(); }
  bool lockstep_failed() const noexcept { return receiver_.lockstep_failed(); }
  /// After the loop finished: joins both threads (the publisher writes what is pending).
  void join();

  const dds::Participant& participant() const noexcept { return participant_; }
  const PublisherStats& publisher_stats() const noexcept { return publisher_.stats(); }
  std::uint64_t commands_rejected() const noexcept;
  std::uint64_t commands_accepted() const noexcept;
  std::uint64_t commands_dropped() const noexcept;
  /// Other participants seen writing this daemon's topics (other_simulators.hpp).
  std::uint32_t other_publishers() const noexcept { return others_.seen(); }

 private:
  const DaemonConfig& config_;
  dds::Participant participant_;
  OtherSimulatorWatch others_;  // before any writer: looks for another simulator first
  std::unique_ptr<CommandCounters[]> counters_;
  SamplePublisher publisher_;
  CommandReceiver receiver_;
  dds::Writer<lauv_msg_DaemonTelemetry> telemetry_;
  std::thread publisher_thread_, receiver_thread_;
  QueueSink* sink_ = nullptr;
  std::int64_t total_misses_ = 0, total_overruns_ = 0;  // the telemetry reports totals
};

}  // namespace lauv::daemon
