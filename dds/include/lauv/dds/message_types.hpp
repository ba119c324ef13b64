// Which Cyclone topic descriptor and IDL name belong to each generated message
// type, so that Writer<T> and Reader<T> need nothing else. The generated types
// (idl/) are plain C structs with fixed-size members: they cross threads
// through SPSC queues and are written to DDS as they are.
#pragma once

#include <dds/dds.h>

#include "lauv/msg/actuators.h"
#include "lauv/msg/header.h"
#include "lauv/msg/sensors.h"
#include "lauv/msg/simulation.h"

namespace lauv::dds {

template <class T>
struct MessageType;  // specialised for every message below

#define LAUV_DDS_MESSAGE_TYPE(C_TYPE, IDL_NAME)                                  \
  template <>                                                                    \
  struct MessageType<C_TYPE> {                                                   \
    static const dds_topic_descriptor_t* descriptor() { return &C_TYPE##_desc; } \
    static constexpr const char* idl_name = IDL_NAME;                            \
  }

LAUV_DDS_MESSAGE_TYPE(lauv_msg_Imu, "lauv::msg::Imu");
LAUV_DDS_MESSAGE_TYPE(lauv_msg_DepthSensor, "lauv::msg::DepthSensor");
LAUV_DDS_MESSAGE_TYPE(lauv_msg_Gps, "lauv::msg::Gps");
LAUV_DDS_MESSAGE_TYPE(lauv_msg_LblRange, "lauv::msg::LblRange");
LAUV_DDS_MESSAGE_TYPE(lauv_msg_Dvl, "lauv::msg::Dvl");
LAUV_DDS_MESSAGE_TYPE(lauv_msg_Altimeter, "lauv::msg::Altimeter");
LAUV_DDS_MESSAGE_TYPE(lauv_msg_ThrusterCommand, "lauv::msg::ThrusterCommand");
LAUV_DDS_MESSAGE_TYPE(lauv_msg_FinCommand, "lauv::msg::FinCommand");
LAUV_DDS_MESSAGE_TYPE(lauv_msg_ThrusterState, "lauv::msg::ThrusterState");
LAUV_DDS_MESSAGE_TYPE(lauv_msg_FinState, "lauv::msg::FinState");
LAUV_DDS_MESSAGE_TYPE(lauv_msg_GroundTruth, "lauv::msg::GroundTruth");
LAUV_DDS_MESSAGE_TYPE(lauv_msg_SimClock, "lauv::msg::SimClock");
LAUV_DDS_MESSAGE_TYPE(lauv_msg_LockstepAck, "lauv::msg::LockstepAck");
LAUV_DDS_MESSAGE_TYPE(lauv_msg_DaemonTelemetry, "lauv::msg::DaemonTelemetry");
LAUV_DDS_MESSAGE_TYPE(lauv_msg_Abort, "lauv::msg::Abort");

#undef LAUV_DDS_MESSAGE_TYPE

}  // namespace lauv::dds
