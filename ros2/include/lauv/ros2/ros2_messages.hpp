// The ROS 2 form of each stream of the catalogue, in one place: its ROS 2
// topic (under "/<vehicle>/"), its message type, and the conversion from the
// native sample (docs/ros2.md has the table). Frames follow REP 103/105: the
// world is ENU ("world", origin at the configuration's NED origin), the body
// FLU ("<vehicle>/base_link"); stamps are sim time, the time of /clock.
//
// A stream of the catalogue without a Ros2Form here has no ROS 2 topic; one
// with it is published by the daemon when dds.ros2 is on (ros2_publisher.hpp),
// every sample for which ros2_publishes() is true.
// Covariances are each error's mean square from the device profile (white
// noise, bias and turn-on bias: error_variance()); the bias random walk grows
// with time and is not in them. The truth's are 0 (exact).
#pragma once

#include <cstdint>
#include <string>

#include "lauv/drivers/device_profile.hpp"
#include "lauv/msg/actuators.h"
#include "lauv/msg/sensors.h"
#include "lauv/msg/simulation.h"
#include "lauv/ros2_msg/lauv_msgs.h"
#include "lauv/ros2_msg/nav_msgs.h"
#include "lauv/ros2_msg/rosgraph_msgs.h"
#include "lauv/ros2_msg/sensor_msgs.h"
#include "lauv/ros2_msg/tf2_msgs.h"

namespace lauv::ros2 {

/// DDS topic of ROS 2 topic `ros_topic` ("/lauv_1/imu" -> "rt/lauv_1/imu"):
/// rmw_cyclonedds and rmw_fastrtps prefix every topic with "rt".
std::string dds_topic_name(const std::string& ros_topic);

/// builtin_interfaces/Time of a sim time (ns); negative times floor to the
/// second below, nanosec in [0, 1e9).
builtin_interfaces_msg_dds__Time_ ros_time(std::int64_t ns) noexcept;
/// Its inverse.
std::int64_t sim_time_ns(const builtin_interfaces_msg_dds__Time_& t) noexcept;

/// The mean square of an error as the device file models it at turn-on
/// (drivers/noise_model.hpp).
using drivers::error_variance;

/// Variance given to what a device does not measure (the DVL's rotation):
/// large enough that a filter gives it no weight. ROS has no "unknown" for
/// a twist, and robot_localization reads a negative variance as its magnitude.
inline constexpr double kNotMeasuredVariance = 1e6;

/// What a vehicle's conversions need besides the sample: its frame names
/// (the messages point into these strings: keep it alive while they are
/// written) and its devices' numbers.
struct VehicleContext {
  explicit VehicleContext(const std::string& vehicle, const drivers::DeviceProfile& devices);
  std::string world = "world";
  std::string base_link;  // "<vehicle>/base_link"
  double imu_gyro_var = 0, imu_accel_var = 0, imu_roll_pitch_var = 0, imu_yaw_var = 0;
  double pressure_var = 0;
  double gps_horizontal_var = 0, gps_vertical_var = 0;
  double dvl_velocity_var = 0;
  double altimeter_var = 0, altimeter_min_m = 0, altimeter_max_m = 0;
  double echo_sounder_var = 0, echo_sounder_min_m = 0, echo_sounder_max_m = 0;
  double echo_sounder_fov_rad = 0;
};

/// The ROS 2 form of native message type M; specialised below for each
/// stream that has one. `topic` is relative to "/<vehicle>/".
template <class M>
struct Ros2Form;

#define LAUV_ROS2_FORM(NATIVE, ROS_TYPE, TOPIC)                                    \
  template <>                                                                      \
  struct Ros2Form<NATIVE> {                                                        \
    using Message = ROS_TYPE;                                                      \
    static constexpr const char* topic = TOPIC;                                    \
    static const dds_topic_descriptor_t* descriptor() { return &ROS_TYPE##_desc; } \
  };                                                                               \
  void to_ros(const NATIVE& in, const VehicleContext& c, ROS_TYPE& out) noexcept

LAUV_ROS2_FORM(lauv_msg_Imu, sensor_msgs_msg_dds__Imu_, "imu");
LAUV_ROS2_FORM(lauv_msg_DepthSensor, sensor_msgs_msg_dds__FluidPressure_, "pressure");
LAUV_ROS2_FORM(lauv_msg_Gps, sensor_msgs_msg_dds__NavSatFix_, "gps/fix");
LAUV_ROS2_FORM(lauv_msg_LblRange, lauv_msgs_msg_dds__LblRange_, "lbl");
LAUV_ROS2_FORM(lauv_msg_Dvl, geometry_msgs_msg_dds__TwistWithCovarianceStamped_, "dvl/twist");
LAUV_ROS2_FORM(lauv_msg_Altimeter, sensor_msgs_msg_dds__Range_, "altimeter");
LAUV_ROS2_FORM(lauv_msg_Ctd, lauv_msgs_msg_dds__Ctd_, "ctd");
LAUV_ROS2_FORM(lauv_msg_EchoSounder, sensor_msgs_msg_dds__Range_, "echo_sounder");
LAUV_ROS2_FORM(lauv_msg_ThrusterState, lauv_msgs_msg_dds__ThrusterState_, "thruster/state");
LAUV_ROS2_FORM(lauv_msg_FinState, lauv_msgs_msg_dds__FinState_, "fins/state");
LAUV_ROS2_FORM(lauv_msg_GroundTruth, nav_msgs_msg_dds__Odometry_, "odometry/truth");
#undef LAUV_ROS2_FORM

template <class M>
concept HasRos2Form = requires {
  Ros2Form<M>::topic;
};

/// Whether sample `m` has a ROS 2 message: all do but a DVL sample without
/// bottom lock (its velocity is no measurement; a zero twist would be fused
/// as one). The native topic still carries it, with bottom_lock false.
template <class M>
bool ros2_publishes(const M&) noexcept {
  return true;
}
inline bool ros2_publishes(const lauv_msg_Dvl& m) noexcept {
  return m.bottom_lock;
}

/// The truth as the transform world -> <vehicle>/base_link, for /tf.
void to_ros_transform(const lauv_msg_GroundTruth& in, const VehicleContext& c,
                      geometry_msgs_msg_dds__TransformStamped_& out) noexcept;

/// The commands a ROS 2 node writes, as the native commands the actuator
/// drivers check (vehicle name and sequence number are the caller's).
void from_ros(const lauv_msgs_msg_dds__ThrusterCommand_& in,
              lauv_msg_ThrusterCommand& out) noexcept;
void from_ros(const lauv_msgs_msg_dds__FinCommand_& in, lauv_msg_FinCommand& out) noexcept;
void from_ros(const lauv_msgs_msg_dds__Abort_& in, lauv_msg_Abort& out) noexcept;

}  // namespace lauv::ros2
