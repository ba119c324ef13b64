// The daemon's step (design.md): one call advances every vehicle by one tick,
// always in the same order:
//   1. the actuator commands whose sim time has come: scenario first (time,
//      then file order), then those from outside (arrival order);
//   2–3. actuator dynamics, hydrodynamic wrenches and one ODE step (model::World);
//   4–5. sensor drivers sample and queue their outputs (the DDS drivers issue);
//   6. the state of the tick is folded into the state hash.
// The run mode only decides when step() is called. Sim time is tick × period
// in integer nanoseconds, never read from a clock. No allocation in step().
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "lauv/daemon/daemon_config.hpp"
#include "lauv/daemon/scenario.hpp"
#include "lauv/daemon/state_hash.hpp"
#include "lauv/drivers/actuator_command_event.hpp"
#include "lauv/model/world.hpp"

namespace lauv::daemon {

/// Ground truth of one vehicle after one tick: what the trace records.
struct TruthSample {
  std::int64_t tick = 0;
  std::int64_t sim_time_ns = 0;
  int vehicle = 0;
  double eta[6] = {};
  double nu[6] = {};
  double rpm = 0.0;
  double fins[model::kFinCount] = {};
  double thruster_command = 0.0;
};

class Simulation {
 public:
  /// Builds the world from the configuration. `scenario` must outlive this.
  Simulation(const DaemonConfig& config, const Scenario& scenario);

  /// Advances one tick; `external` commands are applied in step 1 after the
  /// scenario's (their sim_time_ns is not consulted: they are due now).
  void step(std::span<const ActuatorCommandEvent> external = {});

  std::int64_t tick() const { return world_.tick(); }
  std::int64_t sim_time_ns() const { return world_.tick() * period_ns_; }
  std::int64_t period_ns() const { return period_ns_; }
  const model::World& world() const { return world_; }
  int vehicle_count() const { return world_.vehicle_count(); }
  const StateHash& state_hash() const { return hash_; }
  /// True once a tick produced a non-finite state (then `failed_tick()` says
  /// which); the loop stops there rather than run on NaN.
  bool failed() const { return failed_tick_ >= 0; }
  std::int64_t failed_tick() const { return failed_tick_; }
  /// Commands applied so far (scenario and external).
  std::int64_t commands_applied() const { return commands_applied_; }

  /// The ground truth of `vehicle` now.
  TruthSample truth(int vehicle) const;

 private:
  void apply(const ActuatorCommandEvent& e);
  void hash_state();

  std::int64_t period_ns_;
  model::World world_;
  ScenarioPlayer scenario_;
  StateHash hash_;
  std::int64_t commands_applied_ = 0;
  std::int64_t failed_tick_ = -1;
};

}  // namespace lauv::daemon
