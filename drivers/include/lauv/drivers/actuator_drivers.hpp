// The loop side of one vehicle's thruster and fin drivers (design.md, steps 1
// and 4–5). Commands reach it already checked (command_check.hpp); it applies
// them at the tick boundary, and like the real drivers it goes to a failsafe
// (thrust 0, fins neutral) when commands stop for longer than the timeout. The
// timeout runs in sim time, so that a lock-step or fast run fails safe at the
// same tick as a real-time one, and it is armed by the first command: before
// that the actuators are at rest anyway, and scenario runs without a
// controller are not cut off. It also publishes the feedback (rpm, servo
// positions, mode). An abort (from the operator, through the shore bridge)
// holds both at failsafe, ignoring every later command, until the daemon is
// restarted: the mode reads ACTUATOR_ABORTED. Loop thread: no allocation, no
// blocking.
#pragma once

#include <cstdint>

#include "lauv/drivers/actuator_command_event.hpp"
#include "lauv/drivers/outgoing_sample.hpp"
#include "lauv/model/actuator_dynamics.hpp"
#include "lauv/msg/actuators.h"
#include "lauv/platform/clock.hpp"

namespace lauv::drivers {

struct ActuatorDriverConfig {
  platform::Duration thruster_timeout = std::chrono::milliseconds(500);  // 0: no failsafe
  platform::Duration fin_timeout = std::chrono::milliseconds(500);
  std::int64_t thruster_feedback_ticks = 10;  // feedback every this many ticks
  std::int64_t fin_feedback_ticks = 10;
};

class ActuatorDrivers {
 public:
  /// `vehicle_name` must outlive this (it fills the feedback headers).
  ActuatorDrivers(const ActuatorDriverConfig& config, int vehicle, const char* vehicle_name);

  /// Step 1: a checked command from the network takes effect now.
  void on_command(const ActuatorCommandEvent& e, std::int64_t now_ns,
                  model::ActuatorCommand& command) noexcept;
  /// Step 1, after the commands: overrides `command` while in failsafe.
  /// Returns true at the tick the failsafe engages (thruster or fins).
  bool supervise(std::int64_t now_ns, model::ActuatorCommand& command) noexcept;
  /// Steps 4–5: feedback on its schedule. Returns samples the sink refused.
  int sample(std::int64_t tick, std::int64_t sim_time_ns, const model::ActuatorState& state,
             const model::ActuatorCommand& command, SampleSink& sink) noexcept;

  lauv_msg_ActuatorMode thruster_mode() const noexcept { return thruster_.mode; }
  lauv_msg_ActuatorMode fin_mode() const noexcept { return fins_.mode; }
  std::int64_t failsafe_engagements() const noexcept { return engagements_; }

 private:
  struct Channel {
    lauv_msg_ActuatorMode mode = lauv_msg_ACTUATOR_IDLE;
    std::int64_t last_command_ns = 0;
    platform::Duration timeout;
  };
  bool expire(Channel& c, std::int64_t now_ns) noexcept;

  ActuatorDriverConfig config_;
  int vehicle_;
  const char* name_;
  Channel thruster_, fins_;
  std::int64_t engagements_ = 0;
};

}  // namespace lauv::drivers
