#include "lauv/daemon/fault_request.hpp"

#include <cmath>
#include <cstring>

#include "lauv/drivers/fault_targets.hpp"
#include "lauv/idl/bounded_string.hpp"

namespace lauv::daemon {
namespace {

std::string field_names(const drivers::FaultTargets& t) {
  std::string names;
  for (const drivers::FaultField& f : t.fields)
    names += (names.empty() ? "" : ", ") + std::string(f.name);
  return names;
}

std::string device_names() {
  std::string names;
  for (drivers::StreamId id = 0; id < drivers::kStreamCount; ++id) {
    const char* d = drivers::fault_targets(id).device;
    if (d != nullptr)
      names += (names.empty() ? "" : ", ") + std::string(d);
  }
  return names;
}

}  // namespace

FaultRequestProblem resolve_fault(const FaultRequest& r, const std::vector<VehicleConfig>& vehicles,
                                  drivers::FaultSpec& out) {
  const std::string kind = drivers::fault_kind_name(r.kind);
  const VehicleConfig* it = find_vehicle(vehicles, r.vehicle);
  if (it == nullptr)
    return {"vehicle", "no vehicle named '" + r.vehicle + "' in the configuration"};
  drivers::FaultSpec spec;
  spec.id = out.id;
  spec.vehicle = static_cast<int>(it - vehicles.data());
  spec.kind = r.kind;
  spec.start_ns = r.start_ns;
  spec.end_ns = r.end_ns;
  if (drivers::is_sensor_fault(r.kind)) {
    if (r.device.empty())
      return {"kind", kind + " is a sensor fault: it needs a device"};
    const drivers::FaultTargets* targets = drivers::fault_targets(r.device);
    if (targets == nullptr)
      return {"device",
              "no device named '" + r.device + "' in the catalogue (" + device_names() + ")"};
    spec.stream = targets->stream;
    if (!it->devices.carries(spec.stream))
      return {"device", "vehicle '" + r.vehicle + "' carries no " + r.device +
                            " (its device file has no such section)"};
    if (!r.field.empty()) {
      if (!drivers::acts_on_a_field(r.kind))
        return {"field", kind + " acts on the whole sample: it takes no field"};
      spec.field = targets->field_index(r.field);
      if (spec.field < 0)
        return {"field", r.device + " has no field '" + r.field + "' (it has " +
                             field_names(*targets) + ")"};
    } else if (drivers::acts_on_a_field(r.kind)) {
      spec.field = 0;
    }
    spec.element = r.element;
  } else if (!r.device.empty()) {
    return {"device", kind + " is an actuator fault: it takes no device"};
  } else if (!r.field.empty()) {
    return {"field", kind + " is an actuator fault: it takes no field"};
  }
  spec.fin = r.fin;
  spec.has_value = r.has_value;
  spec.value = r.value;
  spec.rate = r.rate;
  const std::string problem = drivers::fault_problem(spec, it->params);
  if (!problem.empty())
    return {"kind", problem};
  out = spec;
  return {};
}

std::string fault_order_of(const lauv_msg_FaultCommand& c,
                           const std::vector<VehicleConfig>& vehicles, FaultOrder& out) {
  const std::string vehicle(idl::bounded_text(c.header.vehicle));
  FaultOrder order;
  const VehicleConfig* v = find_vehicle(vehicles, vehicle);
  if (v == nullptr)
    return "no vehicle named '" + vehicle + "' in the configuration";
  order.spec.vehicle = static_cast<int>(v - vehicles.data());
  if (c.clear_id >= 0) {
    order.clear = true;
    order.clear_id = static_cast<std::uint32_t>(c.clear_id);
    out = order;
    return "";
  }
  if (!(c.duration >= 0 && c.duration <= 1e7))
    return "duration must be in [0, 1e7] s (0: to the end of the run)";
  // The kind as it came from the wire: a value outside the enumeration may
  // not even be loaded as the enum type, so its bytes are read as what it is.
  static_assert(sizeof c.kind == sizeof(std::int32_t));
  std::int32_t raw_kind = 0;
  std::memcpy(&raw_kind, &c.kind, sizeof raw_kind);
  if (raw_kind < lauv_msg_FAULT_STUCK || raw_kind > lauv_msg_FAULT_LEAK)
    return "kind " + std::to_string(raw_kind) + " is not a FaultKind";
  FaultRequest r;
  r.vehicle = vehicle;
  r.kind = static_cast<drivers::FaultKind>(raw_kind);
  const std::string kind = drivers::fault_kind_name(r.kind);
  r.device = idl::bounded_text(c.device);
  r.field = idl::bounded_text(c.field);
  r.element = c.element;
  r.fin = c.fin;
  r.has_value = c.has_value;
  r.value = c.value;
  r.rate = c.rate;
  r.start_ns = 0;  // the loop sets start and end (Simulation::order_fault)
  if (const FaultRequestProblem p = resolve_fault(r, vehicles, order.spec))
    return vehicle + " " + kind + ": " + p.key + ": " + p.problem;
  order.duration_ns = std::llround(c.duration * 1e9);
  out = order;
  return "";
}

}  // namespace lauv::daemon
