// Cost of the sensor drivers on the loop thread: VehicleSensors::sample() per
// tick with the shipped LAUV device file (averaged over the 200-tick LBL
// cycle, so each sensor fires at its own rate), and each sensor alone with
// a sample due every tick (the cost of one sample). Figures only.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>

#include "lauv/drivers/vehicle_sensors.hpp"

namespace lauv::drivers {
namespace {

struct CountingSink final : SampleSink {
  long n = 0;
  bool push(const OutgoingSample& s) noexcept override {
    benchmark::DoNotOptimize(s.release_ns);
    ++n;
    return true;
  }
};

struct Truth {
  model::VehicleState state;
  model::Vector6 acceleration = model::Vector6::Zero();
  model::VehicleParams params;
  model::Environment environment{[] {
                                   model::EnvironmentParams p;
                                   p.seabed_depth = 40.0;
                                   return p;
                                 }(),
                                 0};
  Truth() {
    params.water_density = 1000.0;
    params.gravity = 9.81;
    state.position = {10.0, 5.0, 8.0};
    state.attitude = model::quaternion_from_euler(0.05, -0.1, 0.3);
    state.nu << 1.4, 0.1, -0.05, 0.02, -0.01, 0.03;
    acceleration << 0.01, 0.0, 0.02, 0.0, 0.0, 0.0;
  }
  SensorContext at(std::int64_t tick) const {
    SensorContext c;
    c.tick = tick;
    c.sim_time_ns = tick * 10'000'000;
    c.period_ns = 10'000'000;
    c.vehicle_name = "lauv_1";
    c.state = &state;
    c.acceleration = &acceleration;
    c.params = &params;
    c.environment = &environment;
    return c;
  }
};

const DeviceProfile& shipped() {
  static const DeviceProfile p = load_device_profile(LAUV_SOURCE_DIR "/config/devices/lauv.yaml");
  return p;
}

void BM_VehicleSensorsPerTick(benchmark::State& st) {
  VehicleSensors sensors(shipped(), 0, "lauv_1", GeodeticOrigin{41.185, -8.706, 0.0}, 1,
                         std::chrono::milliseconds(10));
  Truth truth;
  CountingSink sink;
  std::int64_t tick = 0;
  for (auto _ : st)
    benchmark::DoNotOptimize(sensors.sample(truth.at(tick++), sink));
  st.counters["samples_per_tick"] =
      benchmark::Counter(static_cast<double>(sink.n) / static_cast<double>(tick));
}
BENCHMARK(BM_VehicleSensorsPerTick);

// One sensor alone at 100 Hz: the cost of one sample.
void BM_OneSample(benchmark::State& st, StreamId which) {
  DeviceProfile p;
  const DeviceProfile& s = shipped();
  auto every_tick = [](auto profile) {
    profile.timing.rate_hz = 100.0;
    profile.timing.phase_ticks = 0;
    return profile;
  };
  switch (which) {
    case stream_id<lauv_msg_Imu>:
      p.sensor<devices::Imu>() = every_tick(*s.sensor<devices::Imu>());
      break;
    case stream_id<lauv_msg_DepthSensor>:
      p.sensor<devices::Depth>() = every_tick(*s.sensor<devices::Depth>());
      break;
    case stream_id<lauv_msg_Gps>:
      p.sensor<devices::Gps>() = every_tick(*s.sensor<devices::Gps>());
      break;
    case stream_id<lauv_msg_LblRange>:
      p.sensor<devices::Lbl>() = every_tick(*s.sensor<devices::Lbl>());
      break;
    case stream_id<lauv_msg_Dvl>:
      p.sensor<devices::Dvl>() = every_tick(*s.sensor<devices::Dvl>());
      break;
    case stream_id<lauv_msg_EchoSounder>:
      p.sensor<devices::EchoSounder>() = every_tick(*s.sensor<devices::EchoSounder>());
      break;
    default:
      p.sensor<devices::Ctd>() = every_tick(*s.sensor<devices::Ctd>());
      break;
  }
  VehicleSensors sensors(p, 0, "lauv_1", GeodeticOrigin{41.185, -8.706, 0.0}, 1,
                         std::chrono::milliseconds(10));
  Truth truth;
  truth.state.position.z() =
      which == stream_id<lauv_msg_Gps> ? 0.1 : 8.0;  // GPS: at the surface, with fix
  CountingSink sink;
  std::int64_t tick = 0;
  for (auto _ : st)
    benchmark::DoNotOptimize(sensors.sample(truth.at(tick++), sink));
}
BENCHMARK_CAPTURE(BM_OneSample, imu, stream_id<lauv_msg_Imu>);
BENCHMARK_CAPTURE(BM_OneSample, depth, stream_id<lauv_msg_DepthSensor>);
BENCHMARK_CAPTURE(BM_OneSample, gps, stream_id<lauv_msg_Gps>);
BENCHMARK_CAPTURE(BM_OneSample, lbl, stream_id<lauv_msg_LblRange>);
BENCHMARK_CAPTURE(BM_OneSample, dvl, stream_id<lauv_msg_Dvl>);
BENCHMARK_CAPTURE(BM_OneSample, echo_sounder, stream_id<lauv_msg_EchoSounder>);
BENCHMARK_CAPTURE(BM_OneSample, ctd, stream_id<lauv_msg_Ctd>);

}  // namespace
}  // namespace lauv::drivers

BENCHMARK_MAIN();
