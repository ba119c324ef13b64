#include "lauv/drivers/actuator_drivers.hpp"

#include "lauv/drivers/device_catalogue.hpp"

namespace lauv::drivers {

ActuatorDrivers::ActuatorDrivers(const ActuatorDriverConfig& config, int vehicle,
                                 const char* vehicle_name)
    : config_(config), vehicle_(vehicle), name_(vehicle_name) {
  thruster_.timeout = config.thruster_timeout;
  fins_.timeout = config.fin_timeout;
}

void ActuatorDrivers::on_command(const ActuatorCommandEvent& e, std::int64_t now_ns,
                                 model::ActuatorCommand& command) noexcept {
  if (e.abort) {
    thruster_.mode = lauv_msg_ACTUATOR_ABORTED;
    fins_.mode = lauv_msg_ACTUATOR_ABORTED;
    command.thruster = 0.0;
    command.fin_angle = {};
    return;
  }
  if (thruster_.mode == lauv_msg_ACTUATOR_ABORTED)
    return;  // both channels abort together: nothing moves until restart
  if (e.has_thruster) {
    command.thruster = e.thruster;
    thruster_.mode = lauv_msg_ACTUATOR_ACTIVE;
    thruster_.last_command_ns = now_ns;
  }
  if (e.has_fins) {
    command.fin_angle = e.fins;
    fins_.mode = lauv_msg_ACTUATOR_ACTIVE;
    fins_.last_command_ns = now_ns;
  }
}

bool ActuatorDrivers::expire(Channel& c, std::int64_t now_ns) noexcept {
  if (c.mode != lauv_msg_ACTUATOR_ACTIVE || c.timeout.count() <= 0)
    return false;
  if (now_ns - c.last_command_ns <= c.timeout.count())
    return false;
  c.mode = lauv_msg_ACTUATOR_FAILSAFE;
  ++engagements_;
  return true;
}

bool ActuatorDrivers::supervise(std::int64_t now_ns, model::ActuatorCommand& command) noexcept {
  const bool engaged_thruster = expire(thruster_, now_ns);
  const bool engaged_fins = expire(fins_, now_ns);
  if (thruster_.mode == lauv_msg_ACTUATOR_FAILSAFE || thruster_.mode == lauv_msg_ACTUATOR_ABORTED)
    command.thruster = 0.0;
  if (fins_.mode == lauv_msg_ACTUATOR_FAILSAFE || fins_.mode == lauv_msg_ACTUATOR_ABORTED)
    command.fin_angle = {};
  return engaged_thruster || engaged_fins;
}

int ActuatorDrivers::sample(std::int64_t tick, std::int64_t sim_time_ns,
                            const model::ActuatorState& state,
                            const model::ActuatorCommand& command, SampleSink& sink) noexcept {
  int refused = 0;
  if (config_.thruster_feedback_ticks > 0 && tick % config_.thruster_feedback_ticks == 0) {
    OutgoingSample s;
    s.stream = stream_id<lauv_msg_ThrusterState>;
    s.vehicle = vehicle_;
    s.release_ns = sim_time_ns;
    auto& m = s.as<lauv_msg_ThrusterState>();
    fill_header(m.header, name_, sim_time_ns);
    m.mode = thruster_.mode;
    m.command = command.thruster;
    m.rpm = state.rpm;
    // accepted/rejected are counted where commands are checked (the DDS
    // thread) and filled in at publication.
    refused += sink.push(s) ? 0 : 1;
  }
  if (config_.fin_feedback_ticks > 0 && tick % config_.fin_feedback_ticks == 0) {
    OutgoingSample s;
    s.stream = stream_id<lauv_msg_FinState>;
    s.vehicle = vehicle_;
    s.release_ns = sim_time_ns;
    auto& m = s.as<lauv_msg_FinState>();
    fill_header(m.header, name_, sim_time_ns);
    m.mode = fins_.mode;
    for (int i = 0; i < 4; ++i) {
      m.command[i] = command.fin_angle[static_cast<std::size_t>(i)];
      m.angle[i] = state.fin_angle[static_cast<std::size_t>(i)];
    }
    refused += sink.push(s) ? 0 : 1;
  }
  return refused;
}

}  // namespace lauv::drivers
