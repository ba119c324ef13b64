#include "lauv/drivers/fault.hpp"

#include <cmath>
#include <sstream>

#include "lauv/drivers/fault_targets.hpp"

namespace lauv::drivers {

const char* fault_kind_name(FaultKind kind) noexcept {
  static constexpr std::pair<const char*, FaultKind> kNames[] = LAUV_FAULT_KIND_NAMES;
  for (const auto& [name, k] : kNames) {
    if (k == kind)
      return name;
  }
  return "?";
}

std::span<const FaultParameter> fault_parameters() noexcept {
  static constexpr double kDeg = M_PI / 180.0;
  static constexpr FaultParameter kParameters[] = {
      {"bias", lauv_msg_FAULT_BIAS, false, false, 1.0, "bias: added to the field, its unit"},
      {"drift", lauv_msg_FAULT_DRIFT, false, false, 1.0, "drift: added per second, field unit/s"},
      {"sigma", lauv_msg_FAULT_NOISE, false, false, 1.0, "noise: sigma, the field's unit"},
      {"magnitude", lauv_msg_FAULT_SPIKES, false, false, 1.0, "spikes: +- this, the field's unit"},
      {"spike_rate", lauv_msg_FAULT_SPIKES, true, false, 1.0, "spikes: outliers per second, Hz"},
      {"delay", lauv_msg_FAULT_DELAY, false, false, 1.0, "delay: extra latency, s"},
      {"angle_deg", lauv_msg_FAULT_FIN_STUCK, false, true, kDeg,
       "fin_stuck: the angle it holds, deg (default: where it is)"},
      {"max_angle_deg", lauv_msg_FAULT_FIN_RANGE, false, false, kDeg,
       "fin_range: the range left, +- deg"},
      {"max_rate_deg_s", lauv_msg_FAULT_FIN_SLOW, false, false, kDeg,
       "fin_slow: the rate left, deg/s"},
      {"efficiency", lauv_msg_FAULT_THRUSTER_EFFICIENCY, false, false, 1.0,
       "thruster_efficiency: thrust x this, [0, 1)"},
      {"rpm", lauv_msg_FAULT_THRUSTER_STUCK, false, true, 1.0,
       "thruster_stuck: the rpm held (default: its rpm)"},
      {"leak_rate", lauv_msg_FAULT_LEAK, false, false, 1.0, "leak: buoyancy lost, N/s"},
  };
  return kParameters;
}

bool acts_on_a_field(FaultKind kind) noexcept {
  return kind == lauv_msg_FAULT_BIAS || kind == lauv_msg_FAULT_DRIFT ||
         kind == lauv_msg_FAULT_NOISE || kind == lauv_msg_FAULT_SPIKES;
}

bool is_sensor_fault(FaultKind kind) noexcept {
  return kind <= lauv_msg_FAULT_NO_FIX;
}

const char* fault_target_name(const FaultSpec& f) noexcept {
  if (is_sensor_fault(f.kind)) {
    const char* device = fault_targets(f.stream).device;
    return device ? device : "";
  }
  static constexpr const char* kFins[model::kFinCount] = {"fin0", "fin1", "fin2", "fin3"};
  switch (f.kind) {
    case lauv_msg_FAULT_FIN_STUCK:
    case lauv_msg_FAULT_FIN_RANGE:
    case lauv_msg_FAULT_FIN_SLOW:
      return f.fin >= 0 && f.fin < model::kFinCount ? kFins[f.fin] : "fin?";
    case lauv_msg_FAULT_LEAK:
      return "hull";
    default:
      return "thruster";
  }
}

namespace {

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// What `kind` asks of value and rate.
enum class Needs { kNothing, kValue, kOptionalValue, kValueAndRate };

Needs needs(FaultKind kind) {
  switch (kind) {
    case lauv_msg_FAULT_BIAS:
    case lauv_msg_FAULT_DRIFT:
    case lauv_msg_FAULT_NOISE:
    case lauv_msg_FAULT_DELAY:
    case lauv_msg_FAULT_FIN_RANGE:
    case lauv_msg_FAULT_FIN_SLOW:
    case lauv_msg_FAULT_THRUSTER_EFFICIENCY:
    case lauv_msg_FAULT_LEAK:
      return Needs::kValue;
    case lauv_msg_FAULT_SPIKES:
      return Needs::kValueAndRate;
    case lauv_msg_FAULT_FIN_STUCK:
    case lauv_msg_FAULT_THRUSTER_STUCK:
      return Needs::kOptionalValue;
    default:
      return Needs::kNothing;
  }
}

std::string sensor_problem(const FaultSpec& f) {
  const FaultTargets& t = fault_targets(f.stream);
  if (t.device == nullptr)
    return "a sensor fault needs a device of the catalogue";
  if (f.fin >= 0)
    return "a sensor fault has no fin";
  const bool per_field = acts_on_a_field(f.kind);
  if (!per_field && (f.field >= 0 || f.element >= 0))
    return std::string(fault_kind_name(f.kind)) + " acts on the whole sample: it takes no field";
  if (per_field) {
    if (f.field < 0 || f.field >= static_cast<int>(t.fields.size()))
      return std::string(t.device) + " has no such field";
    const FaultField& field = t.fields[static_cast<std::size_t>(f.field)];
    if (f.element >= field.count)
      return std::string(t.device) + "." + field.name + " has " + std::to_string(field.count) +
             " element(s): element " + std::to_string(f.element) + " is not one of them";
  }
  if (f.kind == lauv_msg_FAULT_INVALID && t.valid_flag == nullptr)
    return std::string(t.device) + "'s message has no validity flag to clear";
  if (f.kind == lauv_msg_FAULT_NO_FIX && t.lose_fix == nullptr)
    return std::string(t.device) + " has no fix or bottom lock to lose (only gps and dvl do)";
  switch (f.kind) {
    case lauv_msg_FAULT_NOISE:
      return f.value > 0 ? "" : "the noise's sigma must be > 0";
    case lauv_msg_FAULT_SPIKES:
      if (!(f.value > 0))
        return "the spikes' magnitude must be > 0";
      return f.rate > 0 && f.rate <= 1e4 ? "" : "the spikes' rate must be in (0, 10000] Hz";
    case lauv_msg_FAULT_DELAY:
      return f.value > 0 && f.value <= 60 ? "" : "the delay must be in (0, 60] s";
    default:
      return "";
  }
}

std::string actuator_problem(const FaultSpec& f, const model::VehicleParams& p) {
  if (f.field >= 0 || f.element >= 0)
    return std::string(fault_kind_name(f.kind)) + " acts on an actuator: it takes no field";
  const bool fin_fault = f.kind == lauv_msg_FAULT_FIN_STUCK || f.kind == lauv_msg_FAULT_FIN_RANGE ||
                         f.kind == lauv_msg_FAULT_FIN_SLOW;
  if (fin_fault != (f.fin >= 0))
    return fin_fault ? std::string(fault_kind_name(f.kind)) + " needs a fin (0..3)"
                     : std::string(fault_kind_name(f.kind)) + " takes no fin";
  if (f.fin >= model::kFinCount)
    return "fin " + std::to_string(f.fin) + " is not one of 0..3";
  const double max_deg = p.fins.max_angle * 180.0 / M_PI;
  switch (f.kind) {
    case lauv_msg_FAULT_FIN_STUCK:
      return !f.has_value || std::abs(f.value) <= p.fins.max_angle + 1e-12
                 ? ""
                 : "the angle is beyond the servo limit of ±" + number(max_deg) + "°";
    case lauv_msg_FAULT_FIN_RANGE:
      return f.value >= 0 && f.value < p.fins.max_angle
                 ? ""
                 : "the reduced range must be in [0, " + number(max_deg) + ")° (the servo limit)";
    case lauv_msg_FAULT_FIN_SLOW:
      return f.value > 0 && f.value < p.fins.max_rate
                 ? ""
                 : "the reduced rate must be in (0, " + number(p.fins.max_rate * 180.0 / M_PI) +
                       ")°/s (the servo's rate)";
    case lauv_msg_FAULT_THRUSTER_EFFICIENCY:
      return f.value >= 0 && f.value < 1 ? "" : "the efficiency must be in [0, 1)";
    case lauv_msg_FAULT_THRUSTER_STUCK:
      return !f.has_value || std::abs(f.value) <= p.thruster.max_rpm
                 ? ""
                 : "the rpm is beyond the thruster's ±" + number(p.thruster.max_rpm);
    case lauv_msg_FAULT_LEAK:
      return f.value > 0 && f.value <= p.mass.buoyancy
                 ? ""
                 : "the leak rate must be in (0, " + number(p.mass.buoyancy) +
                       "] N/s (the whole buoyancy in a second)";
    default:
      return "";
  }
}

}  // namespace

std::string fault_problem(const FaultSpec& f, const model::VehicleParams& params) {
  if (f.start_ns < 0)
    return "a fault cannot start before 0 s";
  if (f.end_ns >= 0 && f.end_ns <= f.start_ns)
    return "a fault must end after it starts";
  if (!std::isfinite(f.value) || !std::isfinite(f.rate))
    return "its parameters must be finite numbers";
  const Needs n = needs(f.kind);
  if (n == Needs::kNothing && (f.has_value || f.rate != 0))
    return std::string(fault_kind_name(f.kind)) + " takes no parameter";
  if ((n == Needs::kValue || n == Needs::kValueAndRate) && !f.has_value)
    return std::string(fault_kind_name(f.kind)) + " needs its parameter";
  if (n != Needs::kValueAndRate && f.rate != 0)
    return std::string(fault_kind_name(f.kind)) + " takes no rate";
  return is_sensor_fault(f.kind) ? sensor_problem(f) : actuator_problem(f, params);
}

}  // namespace lauv::drivers
