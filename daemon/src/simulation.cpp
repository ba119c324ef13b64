#include "lauv/daemon/simulation.hpp"

#include <cstdio>
#include <stdexcept>

#include "lauv/drivers/device_catalogue.hpp"
#include "lauv/platform/tick_rate.hpp"

namespace lauv::daemon {

std::string StateHash::hex() const {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h_));
  return buf;
}

namespace {

// Discards samples: runs without DDS still draw every random number.
struct NullSink final : drivers::SampleSink {
  bool push(const drivers::OutgoingSample&) noexcept override { return true; }
};

// A vehicle's sensor samples on their way through its faults.
class FaultedSink final : public drivers::SampleSink {
 public:
  FaultedSink(drivers::VehicleFaults& faults, drivers::SampleSink& sink)
      : faults_(faults), sink_(sink) {}
  bool push(const drivers::OutgoingSample& s) noexcept override {
    drivers::OutgoingSample faulted = s;
    return !faults_.apply(faulted) || sink_.push(faulted);  // a dropout is not a refusal
  }

 private:
  drivers::VehicleFaults& faults_;
  drivers::SampleSink& sink_;
};

// The scenario's faults of vehicle `v`; each must cover a tick boundary.
std::vector<drivers::FaultSpec> faults_of(const Scenario& scenario, int v, std::int64_t period_ns) {
  std::vector<drivers::FaultSpec> out;
  for (const drivers::FaultSpec& f : scenario.faults()) {
    if (f.vehicle != v)
      continue;
    const auto first_tick = [&](std::int64_t t) { return (t + period_ns - 1) / period_ns; };
    if (f.end_ns >= 0 && first_tick(f.end_ns) <= first_tick(f.start_ns)) {
      throw std::invalid_argument("fault " + std::to_string(f.id) + " (" +
                                  drivers::fault_kind_name(f.kind) +
                                  ") is over before the next tick: it would never act");
    }
    out.push_back(f);
  }
  return out;
}

lauv_msg_RunModeKind mode_kind(RunMode m) {
  switch (m) {
    case RunMode::kRealtime:
      return lauv_msg_RUN_REALTIME;
    case RunMode::kFast:
      return lauv_msg_RUN_FAST;
    case RunMode::kLockstep:
      return lauv_msg_RUN_LOCKSTEP;
  }
  return lauv_msg_RUN_REALTIME;
}

}  // namespace

Simulation::Simulation(const DaemonConfig& config, const Scenario& scenario)
    : period_ns_(config.loop.period.count()),
      truth_ticks_(platform::ticks_per_event(config.dds.truth_rate_hz, config.loop.period)),
      mode_(mode_kind(config.mode)),
      world_(world_config(config)),
      scenario_(scenario) {
  names_.reserve(config.vehicles.size());
  sensors_.reserve(config.vehicles.size());
  actuators_.reserve(config.vehicles.size());
  failsafes_.reserve(config.vehicles.size());
  faults_.reserve(config.vehicles.size());
  // The first step advances twice; a commanded fault may come for every vehicle.
  fault_events_.reserve(2 * (scenario.faults().size() +
                             config.vehicles.size() * drivers::VehicleFaults::kCommandedCapacity));
  next_fault_id_ = static_cast<std::uint32_t>(scenario.faults().size());
  for (const VehicleConfig& v : config.vehicles) {
    names_.push_back(v.name);
    faults_.emplace_back(faults_of(scenario, static_cast<int>(faults_.size()), period_ns_),
                         static_cast<int>(faults_.size()), names_.back().c_str(), config.seed);
    actuators_.emplace_back(actuator_config(v, config.loop.period),
                            static_cast<int>(actuators_.size()), names_.back().c_str());
    sensors_.emplace_back(v.devices, static_cast<int>(sensors_.size()), v.name, v.origin,
                          config.seed, config.loop.period);
    const model::VehicleId id = world_.add_vehicle(v.name, v.params, v.initial.state());
    model::ActuatorState a;
    a.rpm = v.initial.rpm;
    world_.set_actuator_state(id, a);
    if (v.params.thruster.max_rpm > 0) {
      model::ActuatorCommand c;
      c.thruster = v.initial.rpm / v.params.thruster.max_rpm;  // keep the initial rpm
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

void Simulation::apply_external(const ActuatorCommandEvent& e, std::int64_t now_ns) {
  if (e.vehicle < 0 || e.vehicle >= world_.vehicle_count())
    return;
  model::ActuatorCommand c = world_.command(e.vehicle);
  actuators_[static_cast<std::size_t>(e.vehicle)].on_command(e, now_ns, c);
  world_.set_command(e.vehicle, c);
  ++commands_applied_;
}

void Simulation::step(std::span<const ActuatorCommandEvent> external, drivers::SampleSink* sink) {
  NullSink discard;
  fault_events_.clear();   // keeps its capacity: no allocation
  if (world_.tick() == 0)  // the faults due at t = 0 act in the first step
    advance_faults(sink ? *sink : discard);
  const std::int64_t now = sim_time_ns();
  for (const ActuatorCommandEvent& e : scenario_.due(now))
    apply(e);
  for (const ActuatorCommandEvent& e : external)
    apply_external(e, now);
  failsafes_.clear();  // keeps its capacity: no allocation
  for (int v = 0; v < world_.vehicle_count(); ++v) {
    model::ActuatorCommand c = world_.command(v);
    if (actuators_[static_cast<std::size_t>(v)].supervise(now, c))
      failsafes_.push_back(v);
    world_.set_command(v, c);
    const drivers::VehicleFaults& f = faults_[static_cast<std::size_t>(v)];
    if (!f.empty()) {
      world_.set_actuator_health(v, f.health());
      world_.set_buoyancy_loss(v, f.buoyancy_loss());
    }
  }
  world_.step();
  if (world_.failed()) {  // the world refused to advance on a non-finite state
    if (failed_tick_ < 0)
      failed_tick_ = world_.tick() + 1;
    return;
  }
  sample(sink ? *sink : discard);
  hash_state();
}

bool Simulation::order_fault(const FaultOrder& order) noexcept {
  const int v = order.spec.vehicle;
  if (v < 0 || v >= world_.vehicle_count())
    return false;
  drivers::VehicleFaults& faults = faults_[static_cast<std::size_t>(v)];
  const std::int64_t next_tick = sim_time_ns() + period_ns_;
  if (order.clear)
    return faults.end(order.clear_id, next_tick);
  drivers::FaultSpec f = order.spec;
  f.id = next_fault_id_;
  f.start_ns = next_tick;
  f.end_ns = order.duration_ns > 0 ? next_tick + order.duration_ns : -1;
  if (!faults.add(f))
    return false;
  ++next_fault_id_;
  return true;
}

void Simulation::advance_faults(drivers::SampleSink& sink) {
  faults_active_ = 0;
  for (int v = 0; v < world_.vehicle_count(); ++v) {
    drivers::VehicleFaults& f = faults_[static_cast<std::size_t>(v)];
    if (f.empty())
      continue;
    samples_refused_ += f.advance(sim_time_ns(), world_.actuator_state(v), sink);
    faults_active_ += f.active_count();
    for (const drivers::FaultChange& c : f.changes())
      fault_events_.push_back({v, c});
  }
}

void Simulation::sample(drivers::SampleSink& sink) {
  const std::int64_t tick = world_.tick();
  const std::int64_t t = sim_time_ns();
  advance_faults(sink);
  for (int v = 0; v < world_.vehicle_count(); ++v) {
    const auto i = static_cast<std::size_t>(v);
    drivers::SensorContext ctx;
    ctx.tick = tick;
    ctx.sim_time_ns = t;
    ctx.period_ns = period_ns_;
    ctx.vehicle = v;
    ctx.vehicle_name = names_[i].c_str();
    ctx.state = &world_.state(v);
    ctx.acceleration = &world_.last_acceleration(v);
    ctx.params = &world_.model(v).params();
    ctx.environment = &world_.environment();
    if (faults_[i].empty()) {
      samples_refused_ += sensors_[i].sample(ctx, sink);
    } else {
      FaultedSink faulted(faults_[i], sink);
      samples_refused_ += sensors_[i].sample(ctx, faulted);
    }
    samples_refused_ +=
        actuators_[i].sample(tick, t, world_.actuator_state(v), world_.command(v), sink);
    if (tick % truth_ticks_ == 0) {
      drivers::OutgoingSample s;
      s.stream = drivers::stream_id<lauv_msg_GroundTruth>;
      s.vehicle = v;
      s.release_ns = t;
      auto& m = s.as<lauv_msg_GroundTruth>();
      drivers::fill_header(m.header, names_[i].c_str(), t);
      const TruthSample truth_now = truth(v);
      for (int k = 0; k < 3; ++k) {
        m.position[k] = truth_now.eta[k];
        m.attitude[k] = truth_now.eta[k + 3];
        m.current[k] = world_.environment().current_ned()(k);
      }
      for (int k = 0; k < 6; ++k)
        m.velocity[k] = truth_now.nu[k];
      m.rpm = truth_now.rpm;
      for (int k = 0; k < model::kFinCount; ++k)
        m.fin_angle[k] = truth_now.fins[k];
      samples_refused_ += sink.push(s) ? 0 : 1;
    }
  }
  mark_clock(sink);
}

void Simulation::mark_clock(drivers::SampleSink& sink) {
  drivers::OutgoingSample s;
  s.stream = drivers::stream_id<lauv_msg_SimClock>;
  s.release_ns = sim_time_ns();
  auto& m = s.as<lauv_msg_SimClock>();
  drivers::fill_header(m.header, "", sim_time_ns());
  m.tick = world_.tick();
  m.period_ns = period_ns_;
  m.mode = mode_;
  samples_refused_ += sink.push(s) ? 0 : 1;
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
