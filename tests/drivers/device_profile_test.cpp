// The device file loader: the shipped LAUV file, then one test per kind of
// bad file. Bad files are the shipped one with one edit; the expected line is
// found in the edited text, not taken from the loader.
#include "lauv/drivers/device_profile.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "lauv/drivers/vehicle_sensors.hpp"
#include "lauv/model/yaml_reader.hpp"

namespace lauv::drivers {
namespace {

namespace fs = std::filesystem;
using model::ConfigFileError;

const fs::path kShipped = fs::path(LAUV_SOURCE_DIR) / "config/devices/lauv.yaml";

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t count(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (auto pos = text.find(needle); pos != std::string::npos; pos = text.find(needle, pos + 1))
    ++n;
  return n;
}

int line_of(const std::string& text, const std::string& needle) {
  EXPECT_EQ(count(text, needle), 1u) << needle;
  const auto pos = text.find(needle);
  return 1 +
         static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
}

std::string replace_once(const std::string& text, const std::string& from, const std::string& to) {
  EXPECT_EQ(count(text, from), 1u) << "'" << from << "' must occur once in the shipped file";
  std::string out = text;
  const auto pos = out.find(from);
  if (pos != std::string::npos)
    out.replace(pos, from.size(), to);
  return out;
}

class DeviceProfileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("lauv_device_profile_test_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    good_ = read_text(kShipped);
    ASSERT_FALSE(good_.empty());
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& text, const std::string& name = "bad.yaml") {
    const fs::path path = dir_ / name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  ConfigFileError error_of(const std::string& text) {
    const fs::path path = write(text);
    try {
      load_device_profile(path);
    } catch (const ConfigFileError& e) {
      EXPECT_EQ(e.file(), path.string());
      return e;
    }
    ADD_FAILURE() << "the bad file was accepted";
    return ConfigFileError("", 0, "", "");
  }
  // The edit `from` → `to` is refused at the line of `to`, with `key`.
  // `at` (default: `to`) is the text whose line the error must name.
  void expect_refused(const std::string& from, const std::string& to, const std::string& key,
                      const std::string& words, const std::string& at = "") {
    const std::string bad = replace_once(good_, from, to);
    const ConfigFileError e = error_of(bad);
    EXPECT_EQ(e.line(), line_of(bad, at.empty() ? to : at)) << e.what();
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }

  fs::path dir_;
  std::string good_;
};

TEST_F(DeviceProfileTest, ShippedFileHasEveryDevice) {
  const DeviceProfile p = load_device_profile(kShipped);
  ASSERT_TRUE(p.sensor<devices::Imu>() && p.sensor<devices::Depth>() && p.sensor<devices::Gps>() &&
              p.sensor<devices::Lbl>() && p.sensor<devices::Dvl>() &&
              p.sensor<devices::EchoSounder>() && p.sensor<devices::Ctd>());
  EXPECT_FALSE(p.sensor<devices::Altimeter>());  // the LAUV's altitude is the DVL's
  EXPECT_EQ(p.sensor<devices::Imu>()->timing.rate_hz, 50.0);
  EXPECT_EQ(p.sensor<devices::Imu>()->timing.jitter, JitterKind::kNormal);
  EXPECT_DOUBLE_EQ(p.sensor<devices::Lbl>()->timing.rate_hz, 1.0 / 3.0);  // period_s: 3.0
  ASSERT_EQ(p.sensor<devices::Lbl>()->beacons.size(), 2u);
  EXPECT_EQ(p.sensor<devices::Lbl>()->beacons[1].id, 2u);
  EXPECT_EQ(p.sensor<devices::Lbl>()->beacons[1].position_ned, model::Vector3(0.0, 100.0, 3.0));
  EXPECT_EQ(p.sensor<devices::Gps>()->max_antenna_depth_m, 0.5);
  EXPECT_EQ(p.actuators.command_timeout, std::chrono::milliseconds(500));
  EXPECT_EQ(p.actuators.thruster_feedback_rate_hz, 10.0);
  EXPECT_EQ(p.source, kShipped.string());

  const VehicleSensors sensors(p, 0, "lauv_1", GeodeticOrigin{41.185, -8.706, 0.0}, 1,
                               std::chrono::milliseconds(10));
  std::vector<std::string> topics;
  for (const auto& d : sensors.drivers())
    topics.emplace_back(d->topic());
  EXPECT_EQ(topics,
            (std::vector<std::string>{"imu", "depth", "gps", "lbl", "dvl", "ctd", "echo_sounder"}));
}

TEST_F(DeviceProfileTest, AbsentSectionsAreNotSimulated) {
  const DeviceProfile p = load_device_profile(write("depth:\n  timing:\n    rate_hz: 20\n"));
  EXPECT_FALSE(p.sensor<devices::Imu>());
  ASSERT_TRUE(p.sensor<devices::Depth>());
  EXPECT_EQ(p.sensor<devices::Depth>()->pressure.white_sigma, 0.0);
  EXPECT_EQ(p.sensor<devices::Depth>()->atmospheric_pressure_pa, 101325.0);
  EXPECT_EQ(p.actuators.command_timeout, std::chrono::milliseconds(500));
  const VehicleSensors sensors(p, 0, "v", GeodeticOrigin{}, 1, std::chrono::milliseconds(10));
  ASSERT_EQ(sensors.drivers().size(), 1u);
  EXPECT_NE(sensors.find(stream_id<lauv_msg_DepthSensor>), nullptr);
  EXPECT_EQ(sensors.find(stream_id<lauv_msg_Imu>), nullptr);
}

TEST_F(DeviceProfileTest, UnknownKey) {
  expect_refused("  min_range_m: 0.15", "  min_rnage_m: 0.15", "echo_sounder.min_rnage_m",
                 "unknown key");
}

TEST_F(DeviceProfileTest, WrongType) {
  expect_refused("    white_sigma: 0.0049", "    white_sigma: \"0.0049\"",
                 "imu.accelerometer.white_sigma", "expected a number");
}

TEST_F(DeviceProfileTest, NegativeSigma) {
  expect_refused("    white_sigma: 0.3\n", "    white_sigma: -0.3\n", "lbl.range.white_sigma",
                 ">= 0");
}

TEST_F(DeviceProfileTest, RateThatIsNotAWholeNumberOfTicks) {
  expect_refused("    rate_hz: 1  ", "    rate_hz: 3  ", "gps.timing.rate_hz", "whole number");
}

// A serial device cannot deliver before its bytes have crossed the line: the
// IMU's 1 + 79 bytes at 115200 baud take 6.9 ms.
TEST_F(DeviceProfileTest, ALatencyShorterThanTheSerialWireTimeIsRefused) {
  const DeviceProfile p = load_device_profile(kShipped);
  ASSERT_TRUE(p.sensor<devices::Imu>()->timing.link);
  EXPECT_NEAR(p.sensor<devices::Imu>()->timing.link->wire_time_s(), 80 * 10 / 115200.0, 1e-15);
  expect_refused("    latency_s: 0.008 ", "    latency_s: 0.002 ", "imu.timing.latency_s",
                 "shorter than the wire time of its serial link, 0.00694 s (80 bytes x 10 bits "
                 "at 115200 baud)");
  // A slower line makes the shipped latency too short as well.
  expect_refused("      baud: 115200\n      mode: poll\n      request_bytes: 1 ",
                 "      baud: 57600\n      mode: poll\n      request_bytes: 1 ",
                 "imu.timing.latency_s", "0.0139 s", "    latency_s: 0.008 ");
}

TEST_F(DeviceProfileTest, AStreamingDeviceIsNotAsked) {
  // The GPS streams: its wire time is its message alone, and a request is an error.
  const DeviceProfile p = load_device_profile(kShipped);
  ASSERT_TRUE(p.sensor<devices::Gps>()->timing.link);
  EXPECT_EQ(p.sensor<devices::Gps>()->timing.link->mode, LinkMode::kStream);
  EXPECT_NEAR(p.sensor<devices::Gps>()->timing.link->wire_time_s(), 1900 / 57600.0, 1e-15);
  expect_refused("      reply_bytes: 190 ", "      request_bytes: 4\n      reply_bytes: 190 ",
                 "gps.timing.link.request_bytes", "is for mode poll");
}

TEST_F(DeviceProfileTest, RateCheckedAgainstTheLoopPeriod) {
  // 50 Hz is 2 ticks at 100 Hz but not a whole number of 30 ms ticks.
  try {
    load_device_profile(kShipped, std::chrono::milliseconds(30));
    ADD_FAILURE() << "accepted";
  } catch (const ConfigFileError& e) {
    EXPECT_EQ(e.key(), "imu.timing.rate_hz");
    EXPECT_EQ(e.line(), line_of(good_, "    rate_hz: 50"));
  }
}

TEST_F(DeviceProfileTest, ProbabilityOutsideZeroOne) {
  expect_refused("  reply_loss: 0.05", "  reply_loss: 1.5", "lbl.reply_loss", "[0, 1]");
}

TEST_F(DeviceProfileTest, DropoutOutsideZeroOne) {
  expect_refused("    dropout: 0.01             # pings without a valid return",
                 "    dropout: -0.01", "dvl.timing.dropout", "[0, 1]");
}

TEST_F(DeviceProfileTest, MissingHistogramFile) {
  expect_refused("    jitter: uniform\n    jitter_s: 0.002\n",
                 "    jitter: histogram\n    histogram: nowhere.hist\n", "depth.timing.histogram",
                 "nowhere.hist", "    histogram: nowhere.hist");
}

TEST_F(DeviceProfileTest, HistogramRelativeToTheFile) {
  write("# latency_us count\n1000 3\n2000 1\n", "depth.hist");
  const fs::path file = write(replace_once(good_, "    jitter: uniform\n    jitter_s: 0.002\n",
                                           "    jitter: histogram\n    histogram: depth.hist\n"),
                              "lauv.yaml");
  const DeviceProfile p = load_device_profile(file);
  EXPECT_EQ(p.sensor<devices::Depth>()->timing.jitter, JitterKind::kHistogram);
  EXPECT_EQ(p.sensor<devices::Depth>()->timing.histogram.total(), 4u);
  EXPECT_EQ(p.sensor<devices::Depth>()->timing.histogram.latency_s[1], 2000e-6);
}

TEST_F(DeviceProfileTest, JitterParameterWithoutItsKind) {
  expect_refused("    jitter: none\n", "    jitter: none\n    jitter_s: 0.1\n",
                 "lbl.timing.jitter_s", "jitter is none", "    jitter_s: 0.1");
}

TEST_F(DeviceProfileTest, UnknownJitterKind) {
  expect_refused("    jitter: normal\n    jitter_s: 0.01\n",
                 "    jitter: gaussian\n    jitter_s: 0.01\n", "gps.timing.jitter", "one of");
}

TEST_F(DeviceProfileTest, RateAndPeriodTogether) {
  expect_refused("    period_s: 3.0 ", "    rate_hz: 0.5\n    period_s: 3.0 ", "lbl.timing.rate_hz",
                 "exactly one");
}

TEST_F(DeviceProfileTest, PhaseBeyondThePeriod) {
  expect_refused("    phase_ticks: 9\n", "    phase_ticks: 20\n", "echo_sounder.timing.phase_ticks",
                 "[0, 20)");
}

// The modem reports when its listening window closes: a window longer than
// the ping period (a sound speed in km/s by mistake) is refused.
TEST_F(DeviceProfileTest, AListeningWindowLongerThanThePingPeriod) {
  expect_refused("  sound_speed: 1500.0 ", "  sound_speed: 1.5 ", "lbl.max_range_m",
                 "must be shorter than the ping period, 3 s", "  max_range_m: 1485.0");
}

TEST_F(DeviceProfileTest, DuplicateBeaconId) {
  expect_refused("    - id: 2\n", "    - id: 1 \n", "lbl.beacons[1].id", "given twice");
}

TEST_F(DeviceProfileTest, EmptyRangeWindow) {
  expect_refused("  max_altitude_m: 110.0", "  max_altitude_m: 0.2", "dvl.max_altitude_m",
                 "must be >");
}

TEST_F(DeviceProfileTest, MissingTiming) {
  const ConfigFileError e = error_of("imu:\n  gyro:\n    white_sigma: 0.1\n");
  EXPECT_EQ(e.key(), "imu.timing");
  EXPECT_EQ(e.line(), 1);
}

TEST_F(DeviceProfileTest, ActuatorFeedbackRate) {
  expect_refused("  fin_feedback_rate_hz: 10", "  fin_feedback_rate_hz: 7",
                 "actuators.fin_feedback_rate_hz", "whole number");
  expect_refused("  command_timeout_s: 0.5", "  command_timeout_s: -1",
                 "actuators.command_timeout_s", ">= 0");
}

TEST_F(DeviceProfileTest, MissingFile) {
  try {
    load_device_profile(dir_ / "none.yaml");
    ADD_FAILURE() << "accepted";
  } catch (const ConfigFileError& e) {
    EXPECT_NE(std::string(e.what()).find("device file"), std::string::npos);
  }
}

}  // namespace
}  // namespace lauv::drivers
