// Past the readers: a fuzzed vehicle file (and, after a line "#devices", a
// fuzzed device file) that the readers accept must build a world and its
// sensors, and step them for a few ticks at full thrust and full fins without
// a crash, an ODE abort or a NaN state (issue: a vehicle file that
// --check-config called OK killed the daemon with SIGABRT inside ODE). A
// vehicle within every range can still be dynamically unstable at the fixed
// step (docs/reliability.md): then the world refuses the step, keeps its last
// finite state and stays stopped, which the daemon reports as an error.
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz_check.hpp"
#include "lauv/drivers/device_profile.hpp"
#include "lauv/drivers/vehicle_sensors.hpp"
#include "lauv/model/vehicle_file.hpp"
#include "lauv/model/world.hpp"

namespace {

using namespace lauv;

constexpr std::string_view kSeparator = "\n#devices\n";
constexpr int kTicks = 50;

class CountingSink : public drivers::SampleSink {
 public:
  bool push(const drivers::OutgoingSample&) noexcept override {
    ++count;
    return true;
  }
  long count = 0;
};

bool finite(const model::VehicleState& s) {
  return s.position.allFinite() && s.attitude.coeffs().allFinite() && s.nu.allFinite();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const std::size_t cut = input.find(kSeparator);
  const std::string_view vehicle_text = input.substr(0, cut);
  model::VehicleParams params;
  drivers::DeviceProfile devices;
  try {
    params = model::parse_vehicle_yaml(vehicle_text, "fuzz-vehicle");
    if (cut != std::string_view::npos) {
      devices = drivers::parse_device_profile(input.substr(cut + kSeparator.size()), "fuzz-devices",
                                              LAUV_SOURCE_DIR "/config/devices");
    }
  } catch (const model::ConfigFileError&) {
    return 0;  // refused with file, line and key: what bad input must get
  }

  model::World world{model::WorldConfig{}};
  const model::VehicleId id = world.add_vehicle("fuzz", params, model::VehicleState{});
  drivers::VehicleSensors sensors(devices, 0, "fuzz", drivers::GeodeticOrigin{}, 1,
                                  std::chrono::milliseconds(10));
  model::ActuatorCommand full;
  full.thruster = 1.0;
  for (double& a : full.fin_angle)
    a = params.fins.max_angle;
  world.set_command(id, full);
  CountingSink sink;
  for (int i = 0; i < kTicks && !world.failed(); ++i) {
    world.step();
    // Stepped or refused, the committed state is finite: a failed step
    // commits nothing (World::step) and the daemon stops on it with an error.
    FUZZ_CHECK(finite(world.state(id)));
    if (world.failed())
      break;
    drivers::SensorContext ctx;
    ctx.tick = world.tick();
    ctx.sim_time_ns = world.tick() * 10'000'000;
    ctx.period_ns = 10'000'000;
    ctx.vehicle_name = "fuzz";
    ctx.state = &world.state(id);
    ctx.acceleration = &world.last_acceleration(id);
    ctx.params = &world.model(id).params();
    ctx.environment = &world.environment();
    (void)sensors.sample(ctx, sink);
  }
  // A failed step leaves the world where it was, and it stays failed.
  if (world.failed()) {
    const std::int64_t tick = world.tick();
    world.step();
    FUZZ_CHECK(world.tick() == tick && world.failed());
  }
  return 0;
}
