// The catalogue: every device a vehicle can carry, declared once, and the
// other streams of the loop. This is the one place a sensor is named. An
// entry (the PX4 habit: the message type carries its topic) says
//   name     its topic suffix ("<vehicle>/<name>"), its section of the device
//            file, and the name its random streams are seeded with
//   summary  one line, for the documentation and the device file's keys
//   Message  the IDL type it publishes (idl/lauv/msg/sensors.idl)
//   Profile  what the device file says of it (its fields: serialize())
//   Driver   the simulated driver, built from (Profile, SensorSetup)
//   fault_fields, valid_flag, lose_fix
//            what a sensor fault may act on (fault_targets.hpp)
// Everything else iterates the lists below: the stream ids and the sample
// payload, the device file's sections, the vehicle's sensors, the topic
// catalogue (topic_catalogue.hpp) and with it the daemon's writers, the
// recorder's channels and the rt_tests subscribers. docs/architecture.md
// says how to add a device.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>

#include "lauv/drivers/altimeter_driver.hpp"
#include "lauv/drivers/ctd_driver.hpp"
#include "lauv/drivers/depth_driver.hpp"
#include "lauv/drivers/dvl_driver.hpp"
#include "lauv/drivers/echo_sounder_driver.hpp"
#include "lauv/drivers/fault_targets.hpp"
#include "lauv/drivers/gps_driver.hpp"
#include "lauv/drivers/imu_driver.hpp"
#include "lauv/drivers/lbl_driver.hpp"
#include "lauv/drivers/outgoing_sample.hpp"
#include "lauv/drivers/type_list.hpp"
#include "lauv/msg/actuators.h"
#include "lauv/msg/sensors.h"
#include "lauv/msg/simulation.h"

namespace lauv::drivers {
namespace devices {

struct Imu {
  static constexpr const char* name = "imu";
  static constexpr const char* summary = "IMU/AHRS: angular velocity, specific force, attitude";
  using Message = lauv_msg_Imu;
  using Profile = ImuProfile;
  using Driver = ImuDriver;
  static constexpr FaultField fault_fields[] = {
      {"angular_velocity", offsetof(Message, angular_velocity), 3, "rad/s"},
      {"specific_force", offsetof(Message, specific_force), 3, "m/s²"},
      {"attitude", offsetof(Message, attitude), 3, "rad"},
      {"heading", offsetof(Message, heading), 1, "rad"},
  };
};
struct Depth {
  static constexpr const char* name = "depth";
  static constexpr const char* summary = "pressure sensor: absolute pressure and depth";
  using Message = lauv_msg_DepthSensor;
  using Profile = DepthProfile;
  using Driver = DepthDriver;
  static constexpr FaultField fault_fields[] = {
      {"depth", offsetof(Message, depth), 1, "m"},
      {"pressure", offsetof(Message, pressure), 1, "Pa"},
  };
};
struct Gps {
  static constexpr const char* name = "gps";
  static constexpr const char* summary = "GPS receiver: WGS-84 fix at the surface";
  using Message = lauv_msg_Gps;
  using Profile = GpsProfile;
  using Driver = GpsDriver;
  static constexpr FaultField fault_fields[] = {
      {"latitude", offsetof(Message, latitude), 1, "deg"},
      {"longitude", offsetof(Message, longitude), 1, "deg"},
      {"altitude", offsetof(Message, altitude), 1, "m"},
      {"speed_over_ground", offsetof(Message, speed_over_ground), 1, "m/s"},
      {"course_over_ground", offsetof(Message, course_over_ground), 1, "rad"},
      {"hdop", offsetof(Message, hdop), 1, ""},
  };
  static constexpr const char* valid_flag = "valid";
  static constexpr std::size_t valid_offset = offsetof(Message, valid);
  static void lose_fix(Message& m) noexcept { GpsDriver::without_fix(m); }
};
struct Lbl {
  static constexpr const char* name = "lbl";
  static constexpr const char* summary = "acoustic ranging to long-baseline transponders";
  using Message = lauv_msg_LblRange;
  using Profile = LblProfile;
  using Driver = LblDriver;
  static constexpr FaultField fault_fields[] = {
      {"range", offsetof(Message, range), 1, "m"},
      {"travel_time", offsetof(Message, travel_time), 1, "s"},
  };
  static constexpr const char* valid_flag = "valid";
  static constexpr std::size_t valid_offset = offsetof(Message, valid);
};
struct Dvl {
  static constexpr const char* name = "dvl";
  static constexpr const char* summary = "Doppler velocity log: velocity over ground, altitude";
  using Message = lauv_msg_Dvl;
  using Profile = DvlProfile;
  using Driver = DvlDriver;
  static constexpr FaultField fault_fields[] = {
      {"velocity", offsetof(Message, velocity), 3, "m/s"},
      {"altitude", offsetof(Message, altitude), 1, "m"},
  };
  static constexpr const char* valid_flag = "bottom_lock";
  static constexpr std::size_t valid_offset = offsetof(Message, bottom_lock);
  static void lose_fix(Message& m) noexcept { DvlDriver::without_lock(m); }
};
struct Altimeter {
  static constexpr const char* name = "altimeter";
  static constexpr const char* summary = "down-looking altimeter: altitude above the seabed";
  using Message = lauv_msg_Altimeter;
  using Profile = AltimeterProfile;
  using Driver = AltimeterDriver;
  static constexpr FaultField fault_fields[] = {
      {"altitude", offsetof(Message, altitude), 1, "m"},
  };
  static constexpr const char* valid_flag = "valid";
  static constexpr std::size_t valid_offset = offsetof(Message, valid);
};
struct EchoSounder {
  static constexpr const char* name = "echo_sounder";
  static constexpr const char* summary =
      "forward-looking echo sounder: range to the nearest echo in its beam";
  using Message = lauv_msg_EchoSounder;
  using Profile = EchoSounderProfile;
  using Driver = EchoSounderDriver;
  static constexpr FaultField fault_fields[] = {
      {"range", offsetof(Message, range), 1, "m"},
  };
  static constexpr const char* valid_flag = "valid";
  static constexpr std::size_t valid_offset = offsetof(Message, valid);
};
struct Ctd {
  static constexpr const char* name = "ctd";
  static constexpr const char* summary = "CTD: conductivity, temperature, pressure, salinity";
  using Message = lauv_msg_Ctd;
  using Profile = CtdProfile;
  using Driver = CtdDriver;
  static constexpr FaultField fault_fields[] = {
      {"temperature", offsetof(Message, temperature), 1, "°C"},
      {"conductivity", offsetof(Message, conductivity), 1, "S/m"},
      {"pressure", offsetof(Message, pressure), 1, "Pa"},
      {"salinity", offsetof(Message, salinity), 1, ""},
      {"sound_speed", offsetof(Message, sound_speed), 1, "m/s"},
  };
};

}  // namespace devices

/// Every device, in sampling order: the samples of a tick are queued in this
/// order. A new device goes at the end (the order of the others then stays).
using Devices = TypeList<devices::Imu, devices::Depth, devices::Gps, devices::Lbl, devices::Dvl,
                         devices::Altimeter, devices::Ctd, devices::EchoSounder>;

/// The loop's streams that are not devices: the actuator drivers' feedback,
/// the ground truth, the faults' starts and ends, and the end-of-tick clock
/// mark (per_vehicle false).
namespace streams {
struct ThrusterState {
  static constexpr const char* name = "thruster/state";
  static constexpr bool per_vehicle = true;
  using Message = lauv_msg_ThrusterState;
};
struct FinState {
  static constexpr const char* name = "fins/state";
  static constexpr bool per_vehicle = true;
  using Message = lauv_msg_FinState;
};
struct GroundTruth {
  static constexpr const char* name = "truth";
  static constexpr bool per_vehicle = true;
  using Message = lauv_msg_GroundTruth;
};
struct FaultState {  // fault injection: one sample as a fault starts, one as it ends
  static constexpr const char* name = "faults";
  static constexpr bool per_vehicle = true;
  static constexpr bool event = true;  // reliable and kept for late joiners
  using Message = lauv_msg_FaultState;
};
struct Clock {
  static constexpr const char* name = "lauvsim/clock";
  static constexpr bool per_vehicle = false;
  using Message = lauv_msg_SimClock;
};
}  // namespace streams

using SimulatorStreams = TypeList<streams::ThrusterState, streams::FinState, streams::GroundTruth,
                                  streams::FaultState, streams::Clock>;
/// Everything the loop queues for the publisher; a StreamId indexes this.
using Streams = concat_t<Devices, SimulatorStreams>;

inline constexpr std::size_t kStreamCount = Streams::size;
static_assert(kStreamCount <= 256, "StreamId is 8 bits");
static_assert(unique_messages(Streams{}), "two streams have the same message type");
static_assert(max_message_size(Streams{}) <= kMaxMessageBytes,
              "a message is larger than OutgoingSample's payload: raise kMaxMessageBytes");
static_assert(max_message_align(Streams{}) <= alignof(std::max_align_t));

/// The stream of message type M (each stream has a type of its own).
template <class M>
inline constexpr StreamId stream_id = [] {
  constexpr std::size_t i = index_of_message<M>(Streams{});
  static_assert(i < kStreamCount, "not a message of the catalogue");
  return static_cast<StreamId>(i);
}();

/// What the driver of device D on vehicle `vehicle` is built with (the
/// catalogue's name and stream id of D among it).
template <class D>
SensorSetup sensor_setup(std::string vehicle, std::uint64_t master_seed,
                         std::int64_t tick_period_ns, const GeodeticOrigin& origin = {}) {
  return {std::move(vehicle),
          master_seed,
          tick_period_ns,
          origin,
          D::name,
          stream_id<typename D::Message>};
}

/// The name of stream `id` ("imu", "truth", "lauvsim/clock"); "" if none.
const char* stream_name(StreamId id) noexcept;

}  // namespace lauv::drivers
