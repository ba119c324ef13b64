// The catalogue: every device declared once, and everything that follows
// from it. Each test iterates the device list rather than naming a device,
// so a device added to the catalogue is checked without touching this file.
#include "lauv/drivers/topic_catalogue.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "lauv/drivers/device_profile.hpp"
#include "lauv/drivers/vehicle_sensors.hpp"
#include "lauv/model/config_reader.hpp"

namespace lauv::drivers {
namespace {

TEST(TopicCatalogue, NamesEveryTopicOnce) {
  std::set<std::string> names;
  for (const dds::TopicSpec& s : topic_catalogue()) {
    EXPECT_NE(s.descriptor, nullptr) << s.name;
    EXPECT_TRUE(names.insert(s.name).second) << s.name;
  }
  ASSERT_NE(find_topic("imu"), nullptr);
  EXPECT_EQ(dds::topic_name(*find_topic("imu"), "lauv_1"), "lauv_1/imu");
  EXPECT_EQ(dds::topic_name(*find_topic(topic::kClock), "lauv_1"), "lauvsim/clock");
  EXPECT_EQ(find_topic("nope"), nullptr);
}

TEST(TopicCatalogue, EveryDeviceIsAPerVehicleSensorTopicOfItsType) {
  for_each_type(Devices{}, [&]<class D>(std::type_identity<D>) {
    const dds::TopicSpec* spec = find_topic(D::name);
    ASSERT_NE(spec, nullptr) << D::name;
    EXPECT_EQ(spec->descriptor, dds::MessageType<typename D::Message>::descriptor()) << D::name;
    EXPECT_STREQ(spec->idl_name, dds::MessageType<typename D::Message>::idl_name);
    EXPECT_EQ(spec->kind, dds::StreamKind::kSensor);
    EXPECT_EQ(spec->direction, dds::Direction::kDaemonPublishes);
    EXPECT_TRUE(spec->per_vehicle);
  });
}

TEST(TopicCatalogue, EveryStreamHasItsOwnIdNameAndTopic) {
  std::set<std::string> names;
  for (StreamId id = 0; id < kStreamCount; ++id) {
    const std::string name = stream_name(id);
    EXPECT_FALSE(name.empty()) << int(id);
    EXPECT_TRUE(names.insert(name).second) << name;
    const dds::TopicSpec* spec = find_topic(name);
    ASSERT_NE(spec, nullptr) << name;
    EXPECT_EQ(spec->direction, dds::Direction::kDaemonPublishes) << name;
  }
  EXPECT_STREQ(stream_name(stream_id<lauv_msg_SimClock>), topic::kClock);
  EXPECT_STREQ(stream_name(kStreamCount), "");
}

TEST(DeviceCatalogue, EveryDeviceHasItsSectionInTheDeviceFile) {
  std::set<std::string> keys;
  for (const auto& k : model::keys_of<DeviceProfile>())
    keys.insert(k.key);
  for_each_type(Devices{}, [&]<class D>(std::type_identity<D>) {
    EXPECT_EQ(keys.count(D::name), 1u) << D::name;
  });
  EXPECT_EQ(keys.size(), Devices::size + 1);  // and the actuators
}

TEST(DeviceCatalogue, EveryDeviceBuildsItsDriverWithItsNameAndStream) {
  DeviceProfile p;
  for_each_type(Devices{}, [&]<class D>(std::type_identity<D>) {
    typename D::Profile profile;
    if constexpr (requires { profile.beacons; })
      profile.beacons.push_back({});  // a device that needs a list of something gets one
    p.sensor<D>() = profile;
  });
  const VehicleSensors sensors(p, 0, "v", GeodeticOrigin{}, 1, std::chrono::milliseconds(10));
  ASSERT_EQ(sensors.drivers().size(), Devices::size);
  std::size_t i = 0;
  for_each_type(Devices{}, [&]<class D>(std::type_identity<D>) {
    const SampledSensor& s = *sensors.drivers()[i++];
    EXPECT_EQ(s.topic(), D::name);
    EXPECT_EQ(s.stream(), stream_id<typename D::Message>);
    EXPECT_EQ(sensors.find(stream_id<typename D::Message>), &s);
  });
}

}  // namespace
// One rule for every file and program (the daemon's vehicles, the bridge's,
// the autopilot's and the console's options): what Cyclone takes as a topic
// prefix and Header.vehicle holds.
TEST(VehicleName, LettersDigitsAndUnderscoreFromALetterUpTo31) {
  EXPECT_EQ(vehicle_name_problem("lauv_1"), "");
  EXPECT_EQ(vehicle_name_problem("L"), "");
  EXPECT_EQ(vehicle_name_problem(std::string(31, 'a')), "");
  for (const std::string& bad : {std::string(32, 'a'), std::string(), std::string("lauv-1"),
                                 std::string("lauv/1"), std::string("1bad"), std::string("_x"),
                                 std::string("lauv 1"), std::string("lauv\xc3\xa9")}) {
    EXPECT_NE(vehicle_name_problem(bad).find("starting with a letter"), std::string::npos)
        << "'" << bad << "'";
  }
}

}  // namespace lauv::drivers
