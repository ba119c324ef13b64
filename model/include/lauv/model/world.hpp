// The simulated world: any number of vehicles in one body of water, advanced
// one fixed step at a time. This is the physics half of the daemon's step
// (design.md, steps 2–3): actuator dynamics, then each vehicle's hydrodynamic
// wrench, then one ODE dWorldStep for all of them. A step is computed for
// every vehicle before it is committed for any (see step()).
//
// Determinism: dWorldStep (not QuickStep, which draws random numbers), ODE's
// random seed set at construction, single-threaded, vehicles stepped in the
// order they were added, -ffp-contract=off. The same configuration and
// commands give the same bits.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "lauv/model/actuator_dynamics.hpp"
#include "lauv/model/environment.hpp"
#include "lauv/model/hydrodynamics.hpp"
#include "lauv/model/ode_coupling.hpp"
#include "lauv/model/types.hpp"
#include "lauv/model/vehicle_params.hpp"

namespace lauv::model {

enum class Integrator {
  kOde,  // ODE's dWorldStep with the spec §7 coupling (the paper's method, the default)
  kRk4,  // the RK4 reference on the same right-hand side (no contacts)
};

struct WorldConfig {
  double step = 0.01;  // s (100 Hz, the paper's step)
  Integrator integrator = Integrator::kOde;
  bool seabed_collision = false;   // through ODE's collision engine; off as in the paper
  bool vehicle_collision = false;  // between vehicles
  EnvironmentParams environment;
  std::uint64_t seed = 0;  // master seed: ODE's dRandSetSeed and the current's stream
};

using VehicleId = int;

class World {
 public:
  /// Throws std::invalid_argument for an unusable configuration (step <= 0 or
  /// not finite, collisions with the RK4 integrator, a bad current).
  explicit World(const WorldConfig& config);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// Adds a vehicle (before the first step; throws std::logic_error after).
  /// `params` must be valid (validate_vehicle_params); `initial` is at the CB.
  /// Throws std::invalid_argument if the state is not finite or if ODE
  /// refuses the rigid body (its dMassCheck, or an assertion it raises).
  VehicleId add_vehicle(const std::string& name, const VehicleParams& params,
                        const VehicleState& initial);

  /// The actuator command in force from the next step on (see ActuatorDynamics).
  void set_command(VehicleId id, const ActuatorCommand& command);
  /// Sets the actuator state directly (e.g. a vehicle already at cruise rpm).
  void set_actuator_state(VehicleId id, const ActuatorState& state);
  /// What the actuators can still do, from the next step on (ActuatorDynamics).
  void set_actuator_health(VehicleId id, const ActuatorHealth& health);
  /// Buoyancy lost to a leak, N, from the next step on (HydrodynamicModel).
  void set_buoyancy_loss(VehicleId id, double newtons);

  /// Advances every vehicle by one step, all or nothing (update, then commit).
  /// First, for every vehicle in the order added and without changing anything
  /// visible, it computes the actuator state at the end of the step, ν̇ and
  /// either the next state (RK4) or the wrench for ODE, and checks that each is
  /// finite (for ODE also that the step's rotation, |ω + dt·ω̇|·dt, is at most
  /// 1e150 rad, near where ODE's quaternion update overflows and ODE aborts).
  /// For ODE, dWorldStep runs only once every vehicle passed, and the states
  /// it gives are checked too (finite, non-zero quaternion) before any is
  /// committed. Only if everything passed are all of them committed, the
  /// current advanced and tick() counted. Without vehicle collisions, each
  /// vehicle's step gives the bits it would give in a world of its own.
  ///
  /// Otherwise (a state the model cannot carry, e.g. an absurd speed, or an
  /// error or assertion ODE raised in dWorldStep: ode_error()) nothing
  /// is committed: every vehicle's state(), actuator_state(), command() and
  /// last_acceleration(), the environment's current, tick() and
  /// last_contact_count() are bit for bit what they were before the call, and
  /// if dWorldStep ran, ODE's bodies are put back to their position,
  /// quaternion and velocities from before it (ODE never keeps a non-finite
  /// result, and is never handed a non-finite wrench). failed() becomes true,
  /// failed_vehicle() is the first vehicle found failing (one that failed
  /// before dWorldStep if any did, else the first whose ODE result failed the
  /// check), and every later step() does nothing.
  void step();
  bool failed() const { return failed_vehicle_ >= 0; }
  VehicleId failed_vehicle() const { return failed_vehicle_; }
  /// Why ODE refused the failing step, if it raised an error or an assertion
  /// in dWorldStep (ode_error.hpp; failed_vehicle() is then 0, as ODE does
  /// not say which body); empty otherwise.
  const std::string& ode_error() const { return ode_error_; }
  /// ODE's messages (warnings it continues after) raised in this world's
  /// steps, and the last one ("" if none).
  std::uint64_t ode_message_count() const { return ode_messages_; }
  const char* last_ode_message() const { return last_ode_message_.data(); }

  std::int64_t tick() const { return tick_; }
  double time() const { return static_cast<double>(tick_) * config_.step; }
  const WorldConfig& config() const { return config_; }
  const Environment& environment() const { return environment_; }

  int vehicle_count() const { return static_cast<int>(vehicles_.size()); }
  const std::string& name(VehicleId id) const;
  const VehicleState& state(VehicleId id) const;
  const ActuatorState& actuator_state(VehicleId id) const;
  const ActuatorCommand& command(VehicleId id) const;
  const HydrodynamicModel& model(VehicleId id) const;
  /// ν̇ the model gave in the last step (zero before the first): what an IMU feels.
  const Vector6& last_acceleration(VehicleId id) const;
  /// Contact points ODE created in the last step.
  int last_contact_count() const { return last_contacts_; }

 private:
  struct Vehicle;
  struct Ode;
  static void near_callback(void* data, void* geom_a, void* geom_b);
  void collide_pair(void* geom_a, void* geom_b);  // dGeomIDs: ODE stays out of this header
  void collide();
  /// ODE's body (and hull geom) of a vehicle being added; throws OdeError.
  void add_body(Vehicle& vehicle, const VehicleParams& params);
  /// Computes `v.next` from its committed state; false if any of it is not
  /// finite (or, for ODE, a rotation ODE cannot take). Changes nothing else.
  bool prepare(Vehicle& v, const Vector3& current) const;
  /// Hands ODE the prepared wrenches, runs dWorldStep and reads the result into
  /// each `next.state`. If a result is not finite, puts every ODE body back as
  /// it was, sets `failing` to the first such vehicle and returns false.
  bool step_ode(VehicleId& failing);
  Vehicle& vehicle(VehicleId id);
  const Vehicle& vehicle(VehicleId id) const;

  WorldConfig config_;
  Environment environment_;
  std::unique_ptr<Ode> ode_;
  std::vector<std::unique_ptr<Vehicle>> vehicles_;
  std::int64_t tick_ = 0;
  int last_contacts_ = 0;
  VehicleId failed_vehicle_ = -1;
  std::string ode_error_;
  std::string collision_error_;  // an ODE error raised inside dSpaceCollide's callback
  std::uint64_t ode_messages_ = 0;
  std::array<char, 256> last_ode_message_{};  // copied, not allocated, on the loop thread
};

}  // namespace lauv::model
