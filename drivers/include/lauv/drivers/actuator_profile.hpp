// The timing of the simulated actuator drivers of one vehicle, from the
// `actuators:` section of its device file (device_profile.hpp): how long a
// command stays in force without a new one before the failsafe stops the
// vehicle, and how often the thruster and fin state is reported.
#pragma once

#include <chrono>

#include "lauv/model/config_field.hpp"
#include "lauv/platform/clock.hpp"

namespace lauv::drivers {

struct ActuatorProfile {
  platform::Duration command_timeout = std::chrono::milliseconds(500);  // 0: no failsafe
  double thruster_feedback_rate_hz = 10.0;                              // a whole number of ticks
  double fin_feedback_rate_hz = 10.0;
};

template <class A>
void serialize(A& a, ActuatorProfile& p) {
  a.field("command_timeout_s", p.command_timeout,
          {.unit = "s",
           .range = model::at_least(0),
           .doc = "no command for this long: the failsafe stops the thruster and centres the "
                  "fins; 0: no failsafe"});
  a.field("thruster_feedback_rate_hz", p.thruster_feedback_rate_hz,
          {.unit = "Hz", .whole_ticks = true, .doc = "thruster state (rpm) publication rate"});
  a.field("fin_feedback_rate_hz", p.fin_feedback_rate_hz,
          {.unit = "Hz", .whole_ticks = true, .doc = "fin state (angles) publication rate"});
}

}  // namespace lauv::drivers
