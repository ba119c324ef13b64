// The sensors of a vehicle together: determinism (the same seed gives the
// same bits; adding a sensor or a vehicle changes no other sensor's samples;
// a different seed or vehicle name gives other numbers) and the real-time rule
// that sample() does not allocate.
#include "lauv/drivers/vehicle_sensors.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <new>

#include "sensor_test_support.hpp"

// Counts allocations while `g_counting` is set (global replacement of operator new).
namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed))
    g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size))
    return p;
  throw std::bad_alloc();
}
// GCC cannot see that the replaced operator new above uses malloc.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
#pragma GCC diagnostic pop

namespace lauv::drivers {
namespace {

using testing::kDeg;
using testing::kTickNs;
using testing::Truth;
using testing::VectorSink;

const std::filesystem::path kShipped =
    std::filesystem::path(LAUV_SOURCE_DIR) / "config/devices/lauv.yaml";
const GeodeticOrigin kOrigin{41.185, -8.706, 0.0};

// A path that surfaces, dives below the LBL depth and through the DVL and
// altimeter windows, turning: every validity branch is taken.
void move(Truth& truth, std::int64_t tick) {
  const double t = static_cast<double>(tick) * 1e-2;
  truth.state.position = {1.4 * t, 5.0 * std::sin(0.01 * t), 12.0 - 12.0 * std::cos(0.02 * t)};
  truth.set_euler(0.1 * std::sin(0.3 * t), -0.2 * std::sin(0.02 * t), 0.05 * t);
  truth.state.nu << 1.4, 0.02, -0.01, 0.03 * std::cos(0.3 * t), 0.01, 0.05;
  truth.acceleration << 0.01 * std::sin(t), 0.0, 0.02, 0.0, 0.0, 0.0;
}

constexpr double kSeabed = 7.5;  // reached near the end of a 60 s run: the DVL loses lock

std::vector<OutgoingSample> run(VehicleSensors& sensors, std::int64_t ticks, const char* name) {
  VectorSink sink;
  Truth truth(kSeabed);
  for (std::int64_t k = 0; k < ticks; ++k) {
    move(truth, k);
    EXPECT_EQ(sensors.sample(truth.at(k, name), sink), 0);
  }
  return sink.samples;
}

std::vector<OutgoingSample> run_profile(const DeviceProfile& p, std::uint64_t seed,
                                        const char* name = "lauv_1", std::int64_t ticks = 6000) {
  VehicleSensors sensors(p, 0, name, kOrigin, seed, std::chrono::milliseconds(10));
  return run(sensors, ticks, name);
}

std::vector<OutgoingSample> only(const std::vector<OutgoingSample>& s, StreamId stream) {
  std::vector<OutgoingSample> out;
  for (const auto& x : s) {
    if (x.stream == stream)
      out.push_back(x);
  }
  return out;
}

bool same_bits(const std::vector<OutgoingSample>& a, const std::vector<OutgoingSample>& b) {
  if (a.size() != b.size())
    return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].stream != b[i].stream || a[i].release_ns != b[i].release_ns ||
        std::memcmp(a[i].payload, b[i].payload, sizeof a[i].payload) != 0)
      return false;
  }
  return true;
}

constexpr StreamId kSensors[] = {stream_id<lauv_msg_Imu>, stream_id<lauv_msg_DepthSensor>,
                                 stream_id<lauv_msg_Gps>, stream_id<lauv_msg_LblRange>,
                                 stream_id<lauv_msg_Dvl>, stream_id<lauv_msg_EchoSounder>,
                                 stream_id<lauv_msg_Ctd>};

TEST(VehicleSensors, EveryBranchIsExercised) {
  const auto s = run_profile(load_device_profile(kShipped), 1);
  int gps_valid = 0, gps_invalid = 0, lbl = 0, lock = 0, no_lock = 0;
  for (const auto& x : s) {
    if (x.stream == stream_id<lauv_msg_Gps>)
      (x.as<lauv_msg_Gps>().valid ? gps_valid : gps_invalid)++;
    if (x.stream == stream_id<lauv_msg_LblRange>)
      lbl += x.as<lauv_msg_LblRange>().valid ? 1 : 0;
    if (x.stream == stream_id<lauv_msg_Dvl>)
      (x.as<lauv_msg_Dvl>().bottom_lock ? lock : no_lock)++;
  }
  EXPECT_GT(gps_valid, 0);
  EXPECT_GT(gps_invalid, 0);
  EXPECT_GT(lbl, 0);
  EXPECT_GT(lock, 0);
  EXPECT_GT(no_lock, 0);
  for (StreamId id : kSensors)
    EXPECT_FALSE(only(s, id).empty()) << static_cast<int>(id);
}

TEST(VehicleSensors, SameSeedSameBits) {
  const DeviceProfile p = load_device_profile(kShipped);
  const auto a = run_profile(p, 42);
  const auto b = run_profile(p, 42);
  ASSERT_GT(a.size(), 3000u);
  EXPECT_TRUE(same_bits(a, b));
  const auto c = run_profile(p, 43);
  for (StreamId id : kSensors)
    EXPECT_FALSE(same_bits(only(a, id), only(c, id))) << static_cast<int>(id);
}

TEST(VehicleSensors, AddingASensorChangesNoOtherSensor) {
  const DeviceProfile full = load_device_profile(kShipped);
  const auto all = run_profile(full, 7);
  for (StreamId removed : kSensors) {
    DeviceProfile fewer = full;
    switch (removed) {
      case stream_id<lauv_msg_Imu>:
        fewer.sensor<devices::Imu>().reset();
        break;
      case stream_id<lauv_msg_DepthSensor>:
        fewer.sensor<devices::Depth>().reset();
        break;
      case stream_id<lauv_msg_Gps>:
        fewer.sensor<devices::Gps>().reset();
        break;
      case stream_id<lauv_msg_LblRange>:
        fewer.sensor<devices::Lbl>().reset();
        break;
      case stream_id<lauv_msg_Dvl>:
        fewer.sensor<devices::Dvl>().reset();
        break;
      case stream_id<lauv_msg_EchoSounder>:
        fewer.sensor<devices::EchoSounder>().reset();
        break;
      default:
        fewer.sensor<devices::Ctd>().reset();
        break;
    }
    const auto some = run_profile(fewer, 7);
    EXPECT_TRUE(only(some, removed).empty());
    for (StreamId id : kSensors) {
      if (id != removed) {
        EXPECT_TRUE(same_bits(only(all, id), only(some, id)))
            << "removing " << static_cast<int>(removed) << " changed " << static_cast<int>(id);
      }
    }
  }
}

TEST(VehicleSensors, ChangingALatencyProfileChangesNoMeasurement) {
  const DeviceProfile p = load_device_profile(kShipped);
  DeviceProfile q = p;
  q.sensor<devices::Imu>()->timing.jitter = JitterKind::kExponential;
  q.sensor<devices::Imu>()->timing.jitter_s = 0.004;
  const auto a = only(run_profile(p, 3), stream_id<lauv_msg_Imu>);
  const auto b = only(run_profile(q, 3), stream_id<lauv_msg_Imu>);
  ASSERT_EQ(a.size(), b.size());
  bool release_differs = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(std::memcmp(&a[i].as<lauv_msg_Imu>(), &b[i].as<lauv_msg_Imu>(),
                          sizeof a[i].as<lauv_msg_Imu>()),
              0)
        << i;
    release_differs |= a[i].release_ns != b[i].release_ns;
  }
  EXPECT_TRUE(release_differs);
}

TEST(VehicleSensors, EachVehicleHasItsOwnStreams) {
  const DeviceProfile p = load_device_profile(kShipped);
  const auto a = only(run_profile(p, 5, "lauv_1", 1000), stream_id<lauv_msg_Imu>);
  const auto b = only(run_profile(p, 5, "lauv_2", 1000), stream_id<lauv_msg_Imu>);
  ASSERT_EQ(a.size(), b.size());
  int same = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    same += a[i].as<lauv_msg_Imu>().specific_force[0] == b[i].as<lauv_msg_Imu>().specific_force[0]
                ? 1
                : 0;
  EXPECT_EQ(same, 0);
}

TEST(VehicleSensors, SampleDoesNotAllocate) {
  VehicleSensors sensors(load_device_profile(kShipped), 0, "lauv_1", kOrigin, 1,
                         std::chrono::milliseconds(10));
  VectorSink sink;  // reserved: push never grows it
  Truth truth(kSeabed);
  g_allocations = 0;
  for (std::int64_t k = 0; k < 6000; ++k) {
    move(truth, k);
    const SensorContext ctx = truth.at(k, "lauv_1");
    g_counting = true;
    sensors.sample(ctx, sink);
    g_counting = false;
  }
  EXPECT_GT(sink.samples.size(), 3000u);
  EXPECT_EQ(g_allocations.load(), 0);
}

}  // namespace
}  // namespace lauv::drivers
