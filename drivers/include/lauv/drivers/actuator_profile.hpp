// The timing of the simulated actuator drivers of one vehicle, from the
// `actuators:` section of its device file (device_profile.hpp): how long a
// command stays in force without a new one before the failsafe stops the
// vehicle, and how often the thruster and fin state is reported.
#pragma once

#include <chrono>

#include "lauv/platform/clock.hpp"

namespace lauv::drivers {

struct ActuatorProfile {
  platform::Duration command_timeout = std::chrono::milliseconds(500);  // 0: no failsafe
  double thruster_feedback_rate_hz = 10.0;  // a whole number of ticks (checked on loading)
  double fin_feedback_rate_hz = 10.0;
};

}  // namespace lauv::drivers
