// The daemon's step (design.md): one call advances every vehicle by one tick,
// always in the same order:
//   1. the actuator commands whose sim time has come: scenario first (time,
//      then file order), then those from the network through the actuator
//      drivers (arrival order), then each driver's failsafe, then what the
//      active faults leave the actuators and the hull (vehicle_faults.hpp);
//   2–3. actuator dynamics, hydrodynamic wrenches and one ODE step (model::World);
//   4–5. the faults due start or end; sensor drivers sample (through their
//      faults) and actuator drivers, and queue their outputs with their
//      release time, then ground truth and the end-of-tick clock mark;
//   6. the state of the tick is folded into the state hash.
// The run mode only decides when step() is called. Sim time is tick × period
// in integer nanoseconds, never read from a clock. No allocation in step().
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "lauv/daemon/daemon_config.hpp"
#include "lauv/daemon/fault_request.hpp"
#include "lauv/daemon/scenario.hpp"
#include "lauv/daemon/state_hash.hpp"
#include "lauv/drivers/actuator_command_event.hpp"
#include "lauv/drivers/actuator_drivers.hpp"
#include "lauv/drivers/outgoing_sample.hpp"
#include "lauv/drivers/vehicle_faults.hpp"
#include "lauv/drivers/vehicle_sensors.hpp"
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
  /// Throws std::invalid_argument for a fault shorter than one tick.
  Simulation(const DaemonConfig& config, const Scenario& scenario);
  /// A temporary scenario would not outlive it (a fuzz harness did this).
  Simulation(const DaemonConfig& config, Scenario&& scenario) = delete;

  /// Advances one tick; `external` commands (checked by the actuator drivers'
  /// command check) are applied in step 1 after the scenario's: they arrived
  /// before this tick boundary, so they are due. Samples go to `sink`
  /// (null: sampled and discarded, which keeps the random streams the same).
  void step(std::span<const ActuatorCommandEvent> external = {},
            drivers::SampleSink* sink = nullptr);

  /// A fault commanded at run time: it acts from the next tick boundary
  /// (sim_time_ns() + period, which is when its FaultState is published), or
  /// ends the fault it names there. False if refused: the vehicle has no
  /// room for another commanded fault, or there is no such fault to end.
  bool order_fault(const FaultOrder& order) noexcept;

  /// Queues the clock mark of the current tick (the loop does so once before
  /// the first step, so that tick 0 is announced).
  void mark_clock(drivers::SampleSink& sink);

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
  /// Vehicles whose actuator failsafe engaged in the last step.
  std::span<const int> failsafes_engaged() const { return failsafes_; }
  /// Samples the sink refused so far (its queue was full).
  std::int64_t samples_refused() const { return samples_refused_; }
  const drivers::ActuatorDrivers& actuators(int vehicle) const {
    return actuators_[static_cast<std::size_t>(vehicle)];
  }
  const drivers::VehicleFaults& faults(int vehicle) const {
    return faults_[static_cast<std::size_t>(vehicle)];
  }
  /// Faults active now, over every vehicle.
  int faults_active() const { return faults_active_; }
  /// A fault that started or ended in the last step.
  struct FaultEvent {
    int vehicle = 0;
    drivers::FaultChange change;
  };
  std::span<const FaultEvent> fault_events() const { return fault_events_; }

  /// The ground truth of `vehicle` now.
  TruthSample truth(int vehicle) const;

 private:
  void apply(const ActuatorCommandEvent& e);
  void apply_external(const ActuatorCommandEvent& e, std::int64_t now_ns);
  void sample(drivers::SampleSink& sink);
  void advance_faults(drivers::SampleSink& sink);
  void hash_state();

  std::int64_t period_ns_;
  std::int64_t truth_ticks_;
  lauv_msg_RunModeKind mode_;
  model::World world_;
  ScenarioPlayer scenario_;
  std::vector<std::string> names_;  // stable storage for the drivers' headers
  std::vector<drivers::ActuatorDrivers> actuators_;
  std::vector<drivers::VehicleSensors> sensors_;
  std::vector<drivers::VehicleFaults> faults_;
  int faults_active_ = 0;
  std::uint32_t next_fault_id_ = 0;       // a commanded fault's: after the scenario's
  std::vector<FaultEvent> fault_events_;  // capacity reserved: no allocation in step()
  std::vector<int> failsafes_;            // capacity: every vehicle, reserved at construction
  std::int64_t samples_refused_ = 0;
  StateHash hash_;
  std::int64_t commands_applied_ = 0;
  std::int64_t failed_tick_ = -1;
};

}  // namespace lauv::daemon
