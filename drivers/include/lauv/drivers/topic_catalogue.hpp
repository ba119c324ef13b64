// The topic catalogue: every topic lauvsim publishes or subscribes, its
// name, type, kind of QoS and direction, in one table (docs/topics.md is its
// prose). It follows from the device catalogue (device_catalogue.hpp): first
// each device's stream, then the simulator's own topics (actuator feedback
// and commands, ground truth, clock, lock-step, telemetry, abort). Every
// type in it starts with a lauv::msg::Header (checked when this compiles),
// so code that forwards samples without knowing their type (lauvsim-bridge)
// may read the header at offset 0.
//
// It is its own library, lauv::topics, which the tools that speak DDS link.
#pragma once

#include <span>
#include <string>
#include <string_view>

#include "lauv/dds/topics.hpp"
#include "lauv/drivers/device_catalogue.hpp"

namespace lauv::drivers {

std::span<const dds::TopicSpec> topic_catalogue();
/// The entry called `name` ("imu", "lauvsim/clock"); nullptr if none.
const dds::TopicSpec* find_topic(std::string_view name);

/// "" if `name` can name a vehicle, else why not. A vehicle's name prefixes
/// its topics ("lauv_1/imu"), where Cyclone takes letters, digits and '_' and
/// no leading digit, and fills Header.vehicle (string<31>); the one rule of
/// every file and program is 1..31 letters, digits and '_', starting with a letter.
std::string vehicle_name_problem(std::string_view name);

namespace topic {  // the simulator's own topics; a device's is its catalogue name
inline constexpr const char* kThrusterCommand = "thruster/command";
inline constexpr const char* kFinCommand = "fins/command";
inline constexpr const char* kThrusterState = streams::ThrusterState::name;
inline constexpr const char* kFinState = streams::FinState::name;
inline constexpr const char* kGroundTruth = streams::GroundTruth::name;
inline constexpr const char* kClock = streams::Clock::name;
inline constexpr const char* kLockstepAck = "lauvsim/lockstep/ack";
inline constexpr const char* kTelemetry = "lauvsim/telemetry";
inline constexpr const char* kAbort = "abort";          // the operator's abort, from the shore
inline constexpr const char* kFault = "lauvsim/fault";  // fault injection at run time
}  // namespace topic

}  // namespace lauv::drivers
