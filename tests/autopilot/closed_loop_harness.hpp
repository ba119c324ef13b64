// The autopilot flying model::World in-process: perfect sensors built from the
// world's state (what the simulated drivers would publish without noise or
// latency), one control step every `control_period_ticks` world steps, as the
// lock-step protocol runs it. Shared by the closed-loop tests.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <string>

#include "lauv/autopilot/autopilot.hpp"
#include "lauv/model/vehicle_file.hpp"
#include "lauv/model/world.hpp"

namespace lauv::autopilot::testing {

struct FlightOptions {
  int control_period_ticks = 10;  // 10 Hz at the world's 100 Hz
  bool dvl_lock = false;          // speed from the DVL instead of the rpm
  double max_time = 300.0;        // s of sim time
  double start_depth = 0.5;       // m, at rest, as config/lauvsimd.yaml starts
  // Called at every control step (for tracing); may be empty.
  std::function<void(double t, const model::VehicleState&, const ControlOutput&)> on_control;
};

struct FlightResult {
  MissionStatus status = MissionStatus::kRunning;
  std::string failure;
  double mission_time = 0.0;
  ErrorStats depth, heading;
  std::vector<PhaseRecord> phases;
  double max_fin = 0.0;  // rad, largest |fin command|
  double max_abs_thruster = 0.0;
  double final_depth = 0.0;
  std::uint64_t hash = 0xCBF29CE484222325ULL;  // FNV-1a over every state and command
};

inline void fnv(std::uint64_t& h, double v) {
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  for (int i = 0; i < 8; ++i) {
    h ^= (bits >> (8 * i)) & 0xFFu;
    h *= 0x100000001B3ULL;
  }
}

inline FlightResult fly(const Mission& mission, const FlightOptions& o = {},
                        const ControlGains& gains = {}) {
  const model::VehicleParams params =
      model::load_vehicle_file(std::string(LAUV_SOURCE_DIR) + "/config/vehicles/lauv.yaml");
  model::World world(model::WorldConfig{});
  model::VehicleState start;
  start.position = model::Vector3(0.0, 0.0, o.start_depth);
  const model::VehicleId id = world.add_vehicle("lauv_1", params, start);
  const PlantModel plant = PlantModel::from_vehicle(params);
  Autopilot ap(mission, plant, gains);
  Estimator est(plant);
  FlightResult r;
  const std::int64_t period_ns = std::llround(world.config().step * 1e9);
  const auto max_ticks = static_cast<std::int64_t>(o.max_time / world.config().step);
  for (std::int64_t tick = 0; tick < max_ticks && !world.failed(); ++tick) {
    if (tick % o.control_period_ticks == 0) {
      const std::int64_t t_ns = tick * period_ns;
      const model::VehicleState& s = world.state(id);
      const model::Vector3 euler = model::euler_from_quaternion(s.attitude);
      ImuSample imu{t_ns,
                    {s.nu[3], s.nu[4], s.nu[5]},
                    {euler[0], euler[1], euler[2]},
                    std::fmod(euler[2] + 2.0 * M_PI, 2.0 * M_PI)};
      est.add(imu);
      est.add(DepthSample{t_ns, s.position.z()});
      est.add(ThrusterSample{t_ns, world.actuator_state(id).rpm});
      if (o.dvl_lock)
        est.add(DvlSample{t_ns, true, {s.nu[0], s.nu[1], s.nu[2]}});
      const ControlOutput c = ap.step(est.estimate(), t_ns);
      model::ActuatorCommand cmd;
      cmd.thruster = c.demand.thruster;
      for (int i = 0; i < 4; ++i) {
        cmd.fin_angle[static_cast<std::size_t>(i)] = c.demand.fins[static_cast<std::size_t>(i)];
        r.max_fin = std::max(r.max_fin, std::abs(c.demand.fins[static_cast<std::size_t>(i)]));
        fnv(r.hash, c.demand.fins[static_cast<std::size_t>(i)]);
      }
      r.max_abs_thruster = std::max(r.max_abs_thruster, std::abs(c.demand.thruster));
      fnv(r.hash, c.demand.thruster);
      world.set_command(id, cmd);
      if (o.on_control)
        o.on_control(static_cast<double>(t_ns) * 1e-9, s, c);
      if (ap.status() != MissionStatus::kRunning)
        break;
    }
    world.step();
    const model::VehicleState& s = world.state(id);
    for (int i = 0; i < 3; ++i)
      fnv(r.hash, s.position[i]);
    for (int i = 0; i < 6; ++i)
      fnv(r.hash, s.nu[i]);
  }
  r.status = ap.status();
  r.failure = ap.failure();
  r.mission_time = ap.mission_time();
  r.depth = ap.depth_error();
  r.heading = ap.heading_error();
  r.phases = ap.phases();
  r.final_depth = world.state(id).position.z();
  return r;
}

}  // namespace lauv::autopilot::testing
