#include "lauv/ros2/ros2_messages.hpp"

#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>

#include "lauv/drivers/device_catalogue.hpp"
#include "lauv/ros2/frames.hpp"

namespace lauv::ros2 {
namespace {

constexpr std::int64_t kNsPerSecond = 1'000'000'000;

void set_header(const lauv_msg_Header& in, const std::string& frame,
                std_msgs_msg_dds__Header_& out) noexcept {
  out.stamp = ros_time(in.sim_time_ns);
  out.frame_id = const_cast<char*>(frame.c_str());  // only read by the writer
}

geometry_msgs_msg_dds__Vector3_ vector3(const Vec3& v) noexcept {
  return {v[0], v[1], v[2]};
}

geometry_msgs_msg_dds__Quaternion_ quaternion(const Quaternion& q) noexcept {
  return {q.x, q.y, q.z, q.w};
}

void diagonal(double* m, int n, int from, int count, double value) noexcept {
  for (int i = from; i < from + count; ++i)
    m[i * n + i] = value;
}

std::uint8_t actuator_mode(lauv_msg_ActuatorMode m) noexcept {
  // lauv_msgs' MODE_* constants are the native enum's values, in its order.
  return static_cast<std::uint8_t>(m);
}

}  // namespace

std::string dds_topic_name(const std::string& ros_topic) {
  return ros_topic.starts_with('/') ? "rt" + ros_topic : "rt/" + ros_topic;
}

builtin_interfaces_msg_dds__Time_ ros_time(std::int64_t ns) noexcept {
  std::int64_t sec = ns / kNsPerSecond, rest = ns % kNsPerSecond;
  if (rest < 0) {
    --sec;
    rest += kNsPerSecond;
  }
  return {static_cast<std::int32_t>(sec), static_cast<std::uint32_t>(rest)};
}

std::int64_t sim_time_ns(const builtin_interfaces_msg_dds__Time_& t) noexcept {
  return static_cast<std::int64_t>(t.sec) * kNsPerSecond + t.nanosec;
}

VehicleContext::VehicleContext(const std::string& vehicle, const drivers::DeviceProfile& devices)
    : base_link(vehicle + "/base_link") {
  if (const auto& p = devices.sensor<drivers::devices::Imu>()) {
    imu_gyro_var = error_variance(p->gyro);
    imu_accel_var = error_variance(p->accelerometer);
    imu_roll_pitch_var = error_variance(p->roll_pitch);
    imu_yaw_var = error_variance(p->yaw);
  }
  if (const auto& p = devices.sensor<drivers::devices::Depth>())
    pressure_var = error_variance(p->pressure);
  if (const auto& p = devices.sensor<drivers::devices::Gps>()) {
    gps_horizontal_var = error_variance(p->horizontal);
    gps_vertical_var = error_variance(p->vertical);
  }
  if (const auto& p = devices.sensor<drivers::devices::Dvl>())
    dvl_velocity_var = error_variance(p->velocity);
  if (const auto& p = devices.sensor<drivers::devices::Altimeter>()) {
    altimeter_var = error_variance(p->altitude);
    altimeter_min_m = p->min_range_m;
    altimeter_max_m = p->max_range_m;
  }
  if (const auto& p = devices.sensor<drivers::devices::EchoSounder>()) {
    echo_sounder_var = error_variance(p->range);
    echo_sounder_min_m = p->min_range_m;
    echo_sounder_max_m = p->max_range_m;
    echo_sounder_fov_rad = p->beam_width_deg * std::numbers::pi / 180.0;
  }
}

void to_ros(const lauv_msg_Imu& in, const VehicleContext& c,
            sensor_msgs_msg_dds__Imu_& out) noexcept {
  out = {};
  set_header(in.header, c.base_link, out.header);
  out.orientation = quaternion(enu_flu_orientation(in.attitude[0], in.attitude[1], in.attitude[2]));
  // Roll and pitch keep their axes' variances; about FLU's z the yaw's.
  diagonal(out.orientation_covariance, 3, 0, 2, c.imu_roll_pitch_var);
  diagonal(out.orientation_covariance, 3, 2, 1, c.imu_yaw_var);
  out.angular_velocity = vector3(
      flu_from_frd({in.angular_velocity[0], in.angular_velocity[1], in.angular_velocity[2]}));
  diagonal(out.angular_velocity_covariance, 3, 0, 3, c.imu_gyro_var);
  // ROS's linear_acceleration is the accelerometer's output (REP 145: +g up
  // at rest), which is the specific force.
  out.linear_acceleration =
      vector3(flu_from_frd({in.specific_force[0], in.specific_force[1], in.specific_force[2]}));
  diagonal(out.linear_acceleration_covariance, 3, 0, 3, c.imu_accel_var);
}

void to_ros(const lauv_msg_DepthSensor& in, const VehicleContext& c,
            sensor_msgs_msg_dds__FluidPressure_& out) noexcept {
  out = {};
  set_header(in.header, c.base_link, out.header);
  out.fluid_pressure = in.pressure;
  out.variance = c.pressure_var;
}

void to_ros(const lauv_msg_Gps& in, const VehicleContext& c,
            sensor_msgs_msg_dds__NavSatFix_& out) noexcept {
  out = {};
  set_header(in.header, c.base_link, out.header);
  out.status.status = in.valid ? 0 : -1;  // STATUS_FIX : STATUS_NO_FIX
  out.status.service = 1;                 // SERVICE_GPS
  out.latitude = in.latitude;
  out.longitude = in.longitude;
  out.altitude = in.altitude;
  if (in.valid) {
    // ENU order: east, north (both the horizontal σ), up.
    out.position_covariance[0] = out.position_covariance[4] = c.gps_horizontal_var;
    out.position_covariance[8] = c.gps_vertical_var;
    out.position_covariance_type = 2;  // COVARIANCE_TYPE_DIAGONAL_KNOWN
  }
}

void to_ros(const lauv_msg_LblRange& in, const VehicleContext& c,
            lauv_msgs_msg_dds__LblRange_& out) noexcept {
  out = {};
  set_header(in.header, c.base_link, out.header);
  out.valid = in.valid;
  out.beacon_id = in.beacon_id;
  out.range = in.range;
  out.travel_time = in.travel_time;
}

void to_ros(const lauv_msg_Dvl& in, const VehicleContext& c,
            geometry_msgs_msg_dds__TwistWithCovarianceStamped_& out) noexcept {
  out = {};
  set_header(in.header, c.base_link, out.header);
  // Without bottom lock there is no message (ros2_publishes). The DVL
  // measures no rotation: its angular part gets kNotMeasuredVariance.
  out.twist.twist.linear = vector3(flu_from_frd({in.velocity[0], in.velocity[1], in.velocity[2]}));
  diagonal(out.twist.covariance, 6, 0, 3, c.dvl_velocity_var);
  diagonal(out.twist.covariance, 6, 3, 3, kNotMeasuredVariance);
}

void to_ros(const lauv_msg_Altimeter& in, const VehicleContext& c,
            sensor_msgs_msg_dds__Range_& out) noexcept {
  out = {};
  set_header(in.header, c.base_link, out.header);
  out.radiation_type = 0;  // ULTRASOUND; field_of_view 0: the device file has no beam width
  out.min_range = static_cast<float>(c.altimeter_min_m);
  out.max_range = static_cast<float>(c.altimeter_max_m);
  // REP 117: +inf when nothing is detected within the range window.
  out.range = in.valid ? static_cast<float>(in.altitude) : std::numeric_limits<float>::infinity();
  out.variance = static_cast<float>(c.altimeter_var);
}

void to_ros(const lauv_msg_EchoSounder& in, const VehicleContext& c,
            sensor_msgs_msg_dds__Range_& out) noexcept {
  out = {};
  set_header(in.header, c.base_link, out.header);
  out.radiation_type = 0;  // ULTRASOUND
  out.field_of_view = static_cast<float>(c.echo_sounder_fov_rad);
  out.min_range = static_cast<float>(c.echo_sounder_min_m);
  out.max_range = static_cast<float>(c.echo_sounder_max_m);
  // The device reads its range setting when nothing returns; REP 117 says
  // +inf for that. An invalid reading is NaN.
  const bool nothing = in.range >= c.echo_sounder_max_m;
  out.range = !in.valid ? std::numeric_limits<float>::quiet_NaN()
              : nothing ? std::numeric_limits<float>::infinity()
                        : static_cast<float>(in.range);
  out.variance = static_cast<float>(c.echo_sounder_var);
}

void to_ros(const lauv_msg_Ctd& in, const VehicleContext& c,
            lauv_msgs_msg_dds__Ctd_& out) noexcept {
  out = {};
  set_header(in.header, c.base_link, out.header);
  out.conductivity = in.conductivity;
  out.temperature = in.temperature;
  out.pressure = in.pressure;
  out.salinity = in.salinity;
  out.sound_speed = in.sound_speed;
}

void to_ros(const lauv_msg_ThrusterState& in, const VehicleContext& c,
            lauv_msgs_msg_dds__ThrusterState_& out) noexcept {
  out = {};
  set_header(in.header, c.base_link, out.header);
  out.mode = actuator_mode(in.mode);
  out.command = in.command;
  out.rpm = in.rpm;
  out.accepted = in.accepted;
  out.rejected = in.rejected;
}

void to_ros(const lauv_msg_FinState& in, const VehicleContext& c,
            lauv_msgs_msg_dds__FinState_& out) noexcept {
  out = {};
  set_header(in.header, c.base_link, out.header);
  out.mode = actuator_mode(in.mode);
  for (int i = 0; i < 4; ++i) {
    out.command[i] = in.command[i];
    out.angle[i] = in.angle[i];
  }
  out.accepted = in.accepted;
  out.rejected = in.rejected;
}

void to_ros(const lauv_msg_GroundTruth& in, const VehicleContext& c,
            nav_msgs_msg_dds__Odometry_& out) noexcept {
  out = {};
  set_header(in.header, c.world, out.header);
  out.child_frame_id = const_cast<char*>(c.base_link.c_str());
  const Vec3 p = enu_from_ned({in.position[0], in.position[1], in.position[2]});
  out.pose.pose.position = {p[0], p[1], p[2]};
  out.pose.pose.orientation =
      quaternion(enu_flu_orientation(in.attitude[0], in.attitude[1], in.attitude[2]));
  out.twist.twist.linear = vector3(flu_from_frd({in.velocity[0], in.velocity[1], in.velocity[2]}));
  out.twist.twist.angular = vector3(flu_from_frd({in.velocity[3], in.velocity[4], in.velocity[5]}));
  // The truth is exact: covariances 0.
}

void to_ros_transform(const lauv_msg_GroundTruth& in, const VehicleContext& c,
                      geometry_msgs_msg_dds__TransformStamped_& out) noexcept {
  out = {};
  set_header(in.header, c.world, out.header);
  out.child_frame_id = const_cast<char*>(c.base_link.c_str());
  out.transform.translation =
      vector3(enu_from_ned({in.position[0], in.position[1], in.position[2]}));
  out.transform.rotation =
      quaternion(enu_flu_orientation(in.attitude[0], in.attitude[1], in.attitude[2]));
}

void from_ros(const lauv_msgs_msg_dds__ThrusterCommand_& in,
              lauv_msg_ThrusterCommand& out) noexcept {
  out = {};
  out.header.sim_time_ns = sim_time_ns(in.header.stamp);
  out.command = in.command;
}

void from_ros(const lauv_msgs_msg_dds__FinCommand_& in, lauv_msg_FinCommand& out) noexcept {
  out = {};
  out.header.sim_time_ns = sim_time_ns(in.header.stamp);
  for (int i = 0; i < 4; ++i)
    out.angle[i] = in.angle[i];
}

void from_ros(const lauv_msgs_msg_dds__Abort_& in, lauv_msg_Abort& out) noexcept {
  out = {};
  out.header.sim_time_ns = sim_time_ns(in.header.stamp);
  std::memcpy(out.reason, in.reason, sizeof out.reason);
  out.reason[sizeof out.reason - 1] = '\0';
}

}  // namespace lauv::ros2
