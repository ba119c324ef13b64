// A ROS 2 node's middleware as most ROS 2 users run it: eProsima Fast DDS
// (rmw_fastrtps, ROS 2's default), with types fastddsgen made from the same
// ROS 2 IDL (ros2/idl). It reads every ROS 2 stream of one vehicle and, for
// the second half of the run, commands the thruster through the ROS 2
// command topic; it prints one JSON object: per topic the samples taken, the
// newest /clock, and the thruster's largest commanded value and rpm as its
// state reported them.
//
//   fastdds_ros2_node --domain N --vehicle V --seconds WALL_S --thrust X
//
// Its participant is what the environment's FASTRTPS_DEFAULT_PROFILES_FILE
// says, as a ROS 2 node's is: the test gives it config/fastdds/vehicle-local.xml
// (loopback only, no multicast). Without that variable it refuses to start:
// Fast DDS's defaults would send multicast on every interface.

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "geometry_msgsPubSubTypes.h"
#include "lauv_msgsPubSubTypes.h"
#include "nav_msgsPubSubTypes.h"
#include "rosgraph_msgsPubSubTypes.h"
#include "sensor_msgsPubSubTypes.h"
#include "tf2_msgsPubSubTypes.h"

using namespace eprosima::fastdds::dds;

namespace {

struct Stream {
  std::string ros_topic;
  DataReader* reader = nullptr;
  std::function<bool(DataReader*)> take_one;  // false when nothing was taken
  long taken = 0;
};

template <class PubSubType, class Message>
Stream subscribe(DomainParticipant* p, Subscriber* sub, const std::string& ros_topic,
                 std::function<void(const Message&)> on = {}) {
  TypeSupport type(new PubSubType());
  type.register_type(p);
  Topic* topic = p->create_topic("rt" + ros_topic, type.get_type_name(), TOPIC_QOS_DEFAULT);
  DataReaderQos rq = DATAREADER_QOS_DEFAULT;
  rq.reliability().kind = RELIABLE_RELIABILITY_QOS;  // a default ROS 2 subscriber
  rq.history().kind = KEEP_ALL_HISTORY_QOS;
  Stream s;
  s.ros_topic = ros_topic;
  s.reader = sub->create_datareader(topic, rq);
  s.take_one = [on](DataReader* r) {
    Message m;
    SampleInfo info;
    if (r->take_next_sample(&m, &info) != ReturnCode_t::RETCODE_OK)
      return false;
    if (info.valid_data && on)
      on(m);
    return true;
  };
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  std::uint32_t domain = 0;
  std::string vehicle;
  double seconds = 0, thrust = 0;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--domain")
      domain = static_cast<std::uint32_t>(std::stoul(v));
    else if (k == "--vehicle")
      vehicle = v;
    else if (k == "--seconds")
      seconds = std::stod(v);
    else if (k == "--thrust")
      thrust = std::stod(v);
  }
  if (vehicle.empty() || seconds <= 0) {
    std::fprintf(stderr,
                 "usage: fastdds_ros2_node --domain N --vehicle V --seconds S --thrust X\n");
    return 2;
  }
  const char* profile = std::getenv("FASTRTPS_DEFAULT_PROFILES_FILE");
  if (profile == nullptr || *profile == '\0') {
    std::fprintf(stderr,
                 "fastdds_ros2_node: set FASTRTPS_DEFAULT_PROFILES_FILE to a loopback profile "
                 "(config/fastdds/vehicle-local.xml)\n");
    return 2;
  }
  DomainParticipant* p =
      DomainParticipantFactory::get_instance()->create_participant(domain, PARTICIPANT_QOS_DEFAULT);
  if (p == nullptr) {
    std::fprintf(stderr, "fastdds_ros2_node: cannot create the participant\n");
    return 1;
  }
  Subscriber* sub = p->create_subscriber(SUBSCRIBER_QOS_DEFAULT);
  const std::string v = "/" + vehicle;
  double clock_s = -1, max_command = 0, max_rpm = 0;
  std::vector<Stream> streams;
  using namespace sensor_msgs::msg::dds_;
  streams.push_back(subscribe<Imu_PubSubType, Imu_>(p, sub, v + "/imu"));
  streams.push_back(subscribe<FluidPressure_PubSubType, FluidPressure_>(p, sub, v + "/pressure"));
  streams.push_back(subscribe<NavSatFix_PubSubType, NavSatFix_>(p, sub, v + "/gps/fix"));
  streams.push_back(subscribe<Range_PubSubType, Range_>(p, sub, v + "/echo_sounder"));
  streams.push_back(
      subscribe<geometry_msgs::msg::dds_::TwistWithCovarianceStamped_PubSubType,
                geometry_msgs::msg::dds_::TwistWithCovarianceStamped_>(p, sub, v + "/dvl/twist"));
  streams.push_back(subscribe<lauv_msgs::msg::dds_::Ctd_PubSubType, lauv_msgs::msg::dds_::Ctd_>(
      p, sub, v + "/ctd"));
  streams.push_back(
      subscribe<lauv_msgs::msg::dds_::LblRange_PubSubType, lauv_msgs::msg::dds_::LblRange_>(
          p, sub, v + "/lbl"));
  streams.push_back(subscribe<lauv_msgs::msg::dds_::ThrusterState_PubSubType,
                              lauv_msgs::msg::dds_::ThrusterState_>(
      p, sub, v + "/thruster/state", [&](const lauv_msgs::msg::dds_::ThrusterState_& m) {
        max_command = std::max(max_command, m.command());
        max_rpm = std::max(max_rpm, m.rpm());
      }));
  streams.push_back(
      subscribe<lauv_msgs::msg::dds_::FinState_PubSubType, lauv_msgs::msg::dds_::FinState_>(
          p, sub, v + "/fins/state"));
  streams.push_back(
      subscribe<nav_msgs::msg::dds_::Odometry_PubSubType, nav_msgs::msg::dds_::Odometry_>(
          p, sub, v + "/odometry/truth"));
  streams.push_back(
      subscribe<tf2_msgs::msg::dds_::TFMessage_PubSubType, tf2_msgs::msg::dds_::TFMessage_>(p, sub,
                                                                                            "/tf"));
  streams.push_back(
      subscribe<rosgraph_msgs::msg::dds_::Clock_PubSubType, rosgraph_msgs::msg::dds_::Clock_>(
          p, sub, "/clock", [&](const rosgraph_msgs::msg::dds_::Clock_& m) {
            clock_s = m.clock().sec() + m.clock().nanosec() * 1e-9;
          }));

  TypeSupport command_type(new lauv_msgs::msg::dds_::ThrusterCommand_PubSubType());
  command_type.register_type(p);
  Topic* command_topic = p->create_topic("rt" + v + "/thruster/command",
                                         command_type.get_type_name(), TOPIC_QOS_DEFAULT);
  Publisher* pub = p->create_publisher(PUBLISHER_QOS_DEFAULT);
  DataWriter* command = pub->create_datawriter(command_topic, DATAWRITER_QOS_DEFAULT);

  const auto start = std::chrono::steady_clock::now();
  auto next_command = start;
  for (;;) {
    const auto now = std::chrono::steady_clock::now();
    if (now - start > std::chrono::duration<double>(seconds))
      break;
    if (now - start > std::chrono::duration<double>(seconds / 2) && now >= next_command) {
      lauv_msgs::msg::dds_::ThrusterCommand_ c;
      c.command(thrust);
      command->write(&c);
      next_command = now + std::chrono::milliseconds(100);
    }
    for (Stream& s : streams)
      while (s.take_one(s.reader))
        ++s.taken;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  std::printf("{\"topics\": {");
  for (std::size_t i = 0; i < streams.size(); ++i)
    std::printf("%s\"%s\": %ld", i ? ", " : "", streams[i].ros_topic.c_str(), streams[i].taken);
  std::printf("}, \"clock_s\": %.9f, \"thruster_max_command\": %.6f, \"thruster_max_rpm\": %.3f}\n",
              clock_s, max_command, max_rpm);
  std::fflush(stdout);  // before Fast DDS's teardown
  p->delete_contained_entities();
  DomainParticipantFactory::get_instance()->delete_participant(p);
  return 0;
}
