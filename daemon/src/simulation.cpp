#include "lauv/daemon/simulation.hpp"

#include <cstdio>

namespace lauv::daemon {

std::string StateHash::hex() const {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h_));
  return buf;
}

Simulation::Simulation(const DaemonConfig& config, const Scenario& scenario)
    : period_ns_(config.loop.period.count()), world_(config.world), scenario_(scenario) {
  for (const VehicleConfig& v : config.vehicles) {
    const model::VehicleId id = world_.add_vehicle(v.name, v.params, v.initial);
    model::ActuatorState a;
    a.rpm = v.initial_rpm;
    world_.set_actuator_state(id, a);
    if (v.params.thruster.max_rpm > 0) {
      model::ActuatorCommand c;
      c.thruster = v.initial_rpm / v.params.thruster.max_rpm;  // keep the initial rpm
      world_.set_command(id, c);
    }
  }
}

void Simulation::apply(const ActuatorCommandEvent& e) {
  if (e.vehicle < 0 || e.vehicle >= world_.vehicle_count())
    return;
  model::ActuatorCommand c = world_.command(e.vehicle);
  if (e.has_thruster)
    c.thruster = e.thruster;
  if (e.has_fins)
    c.fin_angle = e.fins;
  world_.set_command(e.vehicle, c);
  ++commands_applied_;
}

void Simulation::step(std::span<const ActuatorCommandEvent> external) {
  for (const ActuatorCommandEvent& e : scenario_.due(sim_time_ns()))
    apply(e);
  for (const ActuatorCommandEvent& e : external)
    apply(e);
  world_.step();
  if (world_.failed()) {  // the world refused to advance on a non-finite state
    if (failed_tick_ < 0)
      failed_tick_ = world_.tick() + 1;
    return;
  }
  hash_state();
}

void Simulation::hash_state() {
  hash_.add(static_cast<std::uint64_t>(world_.tick()));
  for (model::VehicleId id = 0; id < world_.vehicle_count(); ++id) {
    const model::VehicleState& s = world_.state(id);
    if (failed_tick_ < 0 &&
        !(s.position.allFinite() && s.attitude.coeffs().allFinite() && s.nu.allFinite())) {
      failed_tick_ = world_.tick();
    }
    for (int i = 0; i < 3; ++i)
      hash_.add(s.position(i));
    for (int i = 0; i < 4; ++i)
      hash_.add(s.attitude.coeffs()(i));
    for (int i = 0; i < 6; ++i)
      hash_.add(s.nu(i));
    const model::ActuatorState& a = world_.actuator_state(id);
    hash_.add(a.rpm);
    for (double f : a.fin_angle)
      hash_.add(f);
  }
  const model::Vector3 current = world_.environment().current_ned();
  for (int i = 0; i < 3; ++i)
    hash_.add(current(i));
}

TruthSample Simulation::truth(int vehicle) const {
  TruthSample t;
  t.tick = world_.tick();
  t.sim_time_ns = sim_time_ns();
  t.vehicle = vehicle;
  const model::Vector6 eta = model::eta_of(world_.state(vehicle));
  const model::Vector6& nu = world_.state(vehicle).nu;
  for (int i = 0; i < 6; ++i) {
    t.eta[i] = eta(i);
    t.nu[i] = nu(i);
  }
  const model::ActuatorState& a = world_.actuator_state(vehicle);
  t.rpm = a.rpm;
  for (int i = 0; i < model::kFinCount; ++i)
    t.fins[i] = a.fin_angle[i];
  t.thruster_command = world_.command(vehicle).thruster;
  return t;
}

}  // namespace lauv::daemon
