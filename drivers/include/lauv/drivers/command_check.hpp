// The actuator drivers' check of a command from the network, done where it
// arrives (the DDS thread, not the loop): a non-finite or out-of-range value,
// or a command for another vehicle, is rejected whole and never applied. The
// real drivers clamp nothing either: a controller that sends 1.2 has a bug
// worth seeing in the counters.
#pragma once

#include <optional>
#include <string_view>

#include "lauv/drivers/actuator_command_event.hpp"
#include "lauv/msg/actuators.h"

namespace lauv::drivers {

enum class Rejection {
  kNone,
  kWrongVehicle,  // header.vehicle is not this driver's vehicle
  kNonFinite,     // NaN or ±infinity
  kOutOfRange,    // |thruster| > 1, |fin| > the vehicle's fin limit, negative sim time
};
const char* to_string(Rejection r) noexcept;

struct CommandLimits {
  double thruster = 1.0;   // |command| ≤ this
  double fin_angle = 0.0;  // rad, |angle| ≤ this (the vehicle file's servo limit)
};

struct CheckedCommand {
  Rejection rejection = Rejection::kNone;
  ActuatorCommandEvent event;  // valid only if rejection == kNone
};

CheckedCommand check_command(const lauv_msg_ThrusterCommand& c, std::string_view vehicle,
                             int vehicle_index, const CommandLimits& limits) noexcept;
CheckedCommand check_command(const lauv_msg_FinCommand& c, std::string_view vehicle,
                             int vehicle_index, const CommandLimits& limits) noexcept;

}  // namespace lauv::drivers
