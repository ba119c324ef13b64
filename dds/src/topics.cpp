#include "lauv/dds/topics.hpp"

#include <array>
#include <cstddef>

#include "lauv/dds/message_types.hpp"

namespace lauv::dds {
namespace {

using D = Direction;
using K = StreamKind;

// Every catalogue type starts with its Header (topics.hpp): code that handles
// samples without knowing their type reads it at offset 0.
template <class... T>
constexpr bool header_first() {
  return ((offsetof(T, header) == 0) && ...);
}
static_assert(
    header_first<lauv_msg_Abort, lauv_msg_Altimeter, lauv_msg_DaemonTelemetry, lauv_msg_DepthSensor,
                 lauv_msg_Dvl, lauv_msg_FinCommand, lauv_msg_FinState, lauv_msg_Gps,
                 lauv_msg_GroundTruth, lauv_msg_Imu, lauv_msg_LblRange, lauv_msg_LockstepAck,
                 lauv_msg_SimClock, lauv_msg_ThrusterCommand, lauv_msg_ThrusterState>(),
    "a catalogue type does not start with its lauv::msg::Header");

std::array<TopicSpec, 15> make_catalogue() {
  std::array<TopicSpec, 15> c{{
      {topic::kImu, MessageType<lauv_msg_Imu>::idl_name, &lauv_msg_Imu_desc, K::kSensor,
       D::kDaemonPublishes, true},
      {topic::kDepth, MessageType<lauv_msg_DepthSensor>::idl_name, &lauv_msg_DepthSensor_desc,
       K::kSensor, D::kDaemonPublishes, true},
      {topic::kGps, MessageType<lauv_msg_Gps>::idl_name, &lauv_msg_Gps_desc, K::kSensor,
       D::kDaemonPublishes, true},
      {topic::kLbl, MessageType<lauv_msg_LblRange>::idl_name, &lauv_msg_LblRange_desc, K::kSensor,
       D::kDaemonPublishes, true},
      {topic::kDvl, MessageType<lauv_msg_Dvl>::idl_name, &lauv_msg_Dvl_desc, K::kSensor,
       D::kDaemonPublishes, true},
      {topic::kAltimeter, MessageType<lauv_msg_Altimeter>::idl_name, &lauv_msg_Altimeter_desc,
       K::kSensor, D::kDaemonPublishes, true},
      {topic::kThrusterCommand, MessageType<lauv_msg_ThrusterCommand>::idl_name,
       &lauv_msg_ThrusterCommand_desc, K::kCommand, D::kDaemonSubscribes, true},
      {topic::kFinCommand, MessageType<lauv_msg_FinCommand>::idl_name, &lauv_msg_FinCommand_desc,
       K::kCommand, D::kDaemonSubscribes, true},
      {topic::kThrusterState, MessageType<lauv_msg_ThrusterState>::idl_name,
       &lauv_msg_ThrusterState_desc, K::kSensor, D::kDaemonPublishes, true},
      {topic::kFinState, MessageType<lauv_msg_FinState>::idl_name, &lauv_msg_FinState_desc,
       K::kSensor, D::kDaemonPublishes, true},
      {topic::kGroundTruth, MessageType<lauv_msg_GroundTruth>::idl_name, &lauv_msg_GroundTruth_desc,
       K::kSensor, D::kDaemonPublishes, true},
      {topic::kClock, MessageType<lauv_msg_SimClock>::idl_name, &lauv_msg_SimClock_desc,
       K::kLatched, D::kDaemonPublishes, false},
      {topic::kLockstepAck, MessageType<lauv_msg_LockstepAck>::idl_name, &lauv_msg_LockstepAck_desc,
       K::kProtocol, D::kDaemonSubscribes, false},
      {topic::kTelemetry, MessageType<lauv_msg_DaemonTelemetry>::idl_name,
       &lauv_msg_DaemonTelemetry_desc, K::kLatched, D::kDaemonPublishes, false},
      {topic::kAbort, MessageType<lauv_msg_Abort>::idl_name, &lauv_msg_Abort_desc, K::kLatched,
       D::kDaemonSubscribes, true},
  }};
  return c;
}

const std::array<TopicSpec, 15>& catalogue() {
  static const std::array<TopicSpec, 15> c = make_catalogue();
  return c;
}

}  // namespace

std::span<const TopicSpec> topic_catalogue() {
  return catalogue();
}

const TopicSpec* find_topic(std::string_view name) {
  for (const TopicSpec& s : catalogue()) {
    if (name == s.name)
      return &s;
  }
  return nullptr;
}

std::string vehicle_topic(std::string_view vehicle, std::string_view name) {
  std::string t(vehicle);
  t += '/';
  t += name;
  return t;
}

std::string topic_name(const TopicSpec& spec, std::string_view vehicle) {
  return spec.per_vehicle ? vehicle_topic(vehicle, spec.name) : std::string(spec.name);
}

}  // namespace lauv::dds
