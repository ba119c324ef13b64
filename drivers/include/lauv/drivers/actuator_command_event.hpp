// A command for one vehicle's actuators that takes effect at a given sim time.
// Scenario files and the actuator drivers (commands from DDS, once checked)
// produce them: both enter the step through the same path (design.md, step 1).
// Plain data, so it crosses threads through an SPSC queue.
#pragma once

#include <cstdint>

#include "lauv/model/types.hpp"

namespace lauv::drivers {

struct ActuatorCommandEvent {
  // Scenario commands: applied at the first tick boundary at or after it.
  // Commands from DDS: the sim time the controller decided at; they are
  // applied at the next tick boundary after their arrival.
  std::int64_t sim_time_ns = 0;
  int vehicle = 0;  // index in the configuration's vehicle list
  bool has_thruster = false;
  double thruster = 0.0;  // [-1, 1]
  bool has_fins = false;
  model::FinAngles fins{};  // rad
  bool abort = false;       // the operator's abort: thrust 0, fins neutral until restart
};

}  // namespace lauv::drivers
