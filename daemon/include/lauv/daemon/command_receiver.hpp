// The receiving thread of the daemon's DDS side: the thruster and fin
// commands of every vehicle, checked by the actuator drivers' command check
// (drivers/command_check.hpp) and handed to the loop through its SPSC queue,
// and, in lock-step mode, the controllers' acknowledgements, from which it
// grants the loop its next tick. A rejected command is counted and logged
// without flooding: the first of each kind at once, then a summary at most
// every few seconds. A controller late beyond the lock-step timeout stops the
// run with a report of who is late. With dds.ros2, the ROS 2 command topics
// (ros2/ros2_commands.hpp) go through the same check, counters and log.
// Faults commanded on lauvsim/fault are resolved as a scenario's are
// (fault_request.hpp) and handed to the loop through their own queue; one
// refused is counted and logged.
#pragma once

#include <atomic>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "lauv/daemon/command_counters.hpp"
#include "lauv/daemon/daemon_config.hpp"
#include "lauv/daemon/fault_request.hpp"
#include "lauv/daemon/lockstep_coordinator.hpp"
#include "lauv/daemon/lockstep_gate.hpp"
#include "lauv/dds/endpoint.hpp"
#include "lauv/drivers/actuator_command_event.hpp"
#include "lauv/platform/spsc_queue.hpp"

namespace lauv::daemon {

class CommandReceiver {
 public:
  /// Creates the readers (throws dds::DdsError). `gate` is used in lock-step
  /// mode only; `counters` has one entry per vehicle.
  CommandReceiver(const dds::Participant& participant, const DaemonConfig& config,
                  platform::SpscQueue<drivers::ActuatorCommandEvent>& commands,
                  platform::SpscQueue<FaultOrder>& fault_orders, CommandCounters* counters,
                  LockstepGate* gate);
  ~CommandReceiver();

  /// Thread body, until stop() (or a lock-step timeout).
  void run();
  /// Any thread.
  void stop();
  /// lauvsim/fault commands refused so far (any thread).
  std::uint64_t fault_commands_rejected() const noexcept { return faults_rejected_.load(); }
  /// True if a controller missed the lock-step timeout (the run stopped).
  bool lockstep_failed() const noexcept { return lockstep_failed_.load(); }
  /// Set when the run must stop: a lock-step failure, or every lock-step
  /// controller has left (a normal end). The supervisor polls it.
  bool stop_requested() const noexcept {
    return lockstep_failed_.load() || controllers_left_.load();
  }

 private:
  struct VehicleReaders;
  class RejectionLog;
  void take_commands(platform::MonotonicTime now);
  void on_thruster(const lauv_msg_ThrusterCommand& t, std::size_t vehicle, const std::string& topic,
                   bool native, platform::MonotonicTime now);
  void on_fins(const lauv_msg_FinCommand& f, std::size_t vehicle, const std::string& topic,
               bool native, platform::MonotonicTime now);
  void on_abort(const lauv_msg_Abort& a, std::size_t vehicle, const std::string& topic);
  void take_acks(platform::MonotonicTime now);
  void take_faults();
  void on_fault(const lauv_msg_FaultCommand& c);
  void supervise_lockstep(platform::MonotonicTime now);
  void queue(const drivers::ActuatorCommandEvent& e, std::size_t vehicle);

  const DaemonConfig& config_;
  platform::SpscQueue<drivers::ActuatorCommandEvent>& commands_;
  CommandCounters* counters_;
  LockstepGate* gate_;
  std::vector<std::unique_ptr<VehicleReaders>> readers_;
  dds::Reader<lauv_msg_LockstepAck> acks_;
  platform::SpscQueue<FaultOrder>& fault_orders_;
  dds::Reader<lauv_msg_FaultCommand> faults_;
  std::atomic<std::uint64_t> faults_rejected_{0};
  dds::WaitSet waitset_;
  std::unique_ptr<LockstepCoordinator> lockstep_;
  std::unique_ptr<RejectionLog> rejections_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> lockstep_failed_{false};
  std::atomic<bool> controllers_left_{false};
  platform::MonotonicTime next_wait_report_{};
  std::set<std::string> unknown_controllers_;  // each reported once
};

}  // namespace lauv::daemon
