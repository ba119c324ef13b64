// The topic catalogue: every topic lauvsim publishes or subscribes, its name,
// type and kind of QoS, in one table (docs/topics.md is its prose). Device
// topics are per vehicle, "<vehicle>/<device>", as the real drivers of each
// vehicle publish them; daemon-wide topics live under "lauvsim/". Every
// type in it starts with a lauv::msg::Header (checked when this compiles),
// so code that forwards samples without knowing their type (lauvsim-bridge)
// may read the header at offset 0.
#pragma once

#include <dds/dds.h>

#include <span>
#include <string>
#include <string_view>

#include "lauv/dds/qos.hpp"

namespace lauv::dds {

enum class Direction { kDaemonPublishes, kDaemonSubscribes };

struct TopicSpec {
  const char* name;  // per vehicle: the part after "<vehicle>/"
  const char* idl_name;
  const dds_topic_descriptor_t* descriptor;
  StreamKind kind;
  Direction direction;
  bool per_vehicle;
};

std::span<const TopicSpec> topic_catalogue();
/// The entry called `name` ("imu", "lauvsim/clock"); nullptr if none.
const TopicSpec* find_topic(std::string_view name);

/// "<vehicle>/<name>" for a per-vehicle topic, `name` otherwise.
std::string topic_name(const TopicSpec& spec, std::string_view vehicle);

namespace topic {  // names, to avoid typos at call sites
inline constexpr const char* kImu = "imu";
inline constexpr const char* kDepth = "depth";
inline constexpr const char* kGps = "gps";
inline constexpr const char* kLbl = "lbl";
inline constexpr const char* kDvl = "dvl";
inline constexpr const char* kAltimeter = "altimeter";
inline constexpr const char* kThrusterCommand = "thruster/command";
inline constexpr const char* kFinCommand = "fins/command";
inline constexpr const char* kThrusterState = "thruster/state";
inline constexpr const char* kFinState = "fins/state";
inline constexpr const char* kGroundTruth = "truth";
inline constexpr const char* kClock = "lauvsim/clock";
inline constexpr const char* kLockstepAck = "lauvsim/lockstep/ack";
inline constexpr const char* kTelemetry = "lauvsim/telemetry";
inline constexpr const char* kAbort = "abort";  // the operator's abort, from the shore
}  // namespace topic

/// "<vehicle>/<name>" (the per-vehicle form).
std::string vehicle_topic(std::string_view vehicle, std::string_view name);

}  // namespace lauv::dds
