// The catalogue: every device a vehicle can carry, declared once, and the
// other streams of the loop. This is the one place a sensor is named. An
// entry (the PX4 habit: the message type carries its topic) says
//   name     its topic suffix ("<vehicle>/<name>"), its section of the device
//            file, and the name its random streams are seeded with
//   summary  one line, for the documentation and the device file's keys
//   Message  the IDL type it publishes (idl/lauv/msg/sensors.idl)
//   Profile  what the device file says of it (its fields: serialize())
//   Driver   the simulated driver, built from (Profile, SensorSetup)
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
};
struct Depth {
  static constexpr const char* name = "depth";
  static constexpr const char* summary = "pressure sensor: absolute pressure and depth";
  using Message = lauv_msg_DepthSensor;
  using Profile = DepthProfile;
  using Driver = DepthDriver;
};
struct Gps {
  static constexpr const char* name = "gps";
  static constexpr const char* summary = "GPS receiver: WGS-84 fix at the surface";
  using Message = lauv_msg_Gps;
  using Profile = GpsProfile;
  using Driver = GpsDriver;
};
struct Lbl {
  static constexpr const char* name = "lbl";
  static constexpr const char* summary = "acoustic ranging to long-baseline transponders";
  using Message = lauv_msg_LblRange;
  using Profile = LblProfile;
  using Driver = LblDriver;
};
struct Dvl {
  static constexpr const char* name = "dvl";
  static constexpr const char* summary = "Doppler velocity log: velocity over ground, altitude";
  using Message = lauv_msg_Dvl;
  using Profile = DvlProfile;
  using Driver = DvlDriver;
};
struct Altimeter {
  static constexpr const char* name = "altimeter";
  static constexpr const char* summary = "echo sounder: altitude above the seabed";
  using Message = lauv_msg_Altimeter;
  using Profile = AltimeterProfile;
  using Driver = AltimeterDriver;
};
struct Ctd {
  static constexpr const char* name = "ctd";
  static constexpr const char* summary = "CTD: conductivity, temperature, pressure, salinity";
  using Message = lauv_msg_Ctd;
  using Profile = CtdProfile;
  using Driver = CtdDriver;
};

}  // namespace devices

/// Every device, in sampling order: the samples of a tick are queued in this
/// order. A new device goes at the end (the order of the others then stays).
using Devices = TypeList<devices::Imu, devices::Depth, devices::Gps, devices::Lbl, devices::Dvl,
                         devices::Altimeter, devices::Ctd>;

/// The loop's streams that are not devices: the actuator drivers' feedback,
/// the ground truth and the end-of-tick clock mark (per_vehicle false).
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
struct Clock {
  static constexpr const char* name = "lauvsim/clock";
  static constexpr bool per_vehicle = false;
  using Message = lauv_msg_SimClock;
};
}  // namespace streams

using SimulatorStreams =
    TypeList<streams::ThrusterState, streams::FinState, streams::GroundTruth, streams::Clock>;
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
