#include "lauv/drivers/command_check.hpp"

#include <cmath>
#include <cstring>

namespace lauv::drivers {
namespace {

bool same_vehicle(const lauv_msg_Header& h, std::string_view vehicle) noexcept {
  const std::size_t n = strnlen(h.vehicle, sizeof h.vehicle);
  return std::string_view(h.vehicle, n) == vehicle;
}

Rejection check_header(const lauv_msg_Header& h, std::string_view vehicle) noexcept {
  if (!same_vehicle(h, vehicle))
    return Rejection::kWrongVehicle;
  if (h.sim_time_ns < 0)
    return Rejection::kOutOfRange;
  return Rejection::kNone;
}

Rejection check_value(double v, double limit) noexcept {
  if (!std::isfinite(v))
    return Rejection::kNonFinite;
  if (std::fabs(v) > limit)
    return Rejection::kOutOfRange;
  return Rejection::kNone;
}

}  // namespace

const char* to_string(Rejection r) noexcept {
  switch (r) {
    case Rejection::kNone:
      return "accepted";
    case Rejection::kWrongVehicle:
      return "addressed to another vehicle";
    case Rejection::kNonFinite:
      return "not finite (NaN or infinity)";
    case Rejection::kOutOfRange:
      return "out of range";
  }
  return "?";
}

CheckedCommand check_command(const lauv_msg_ThrusterCommand& c, std::string_view vehicle,
                             int vehicle_index, const CommandLimits& limits) noexcept {
  CheckedCommand out;
  out.rejection = check_header(c.header, vehicle);
  if (out.rejection == Rejection::kNone)
    out.rejection = check_value(c.command, limits.thruster);
  if (out.rejection != Rejection::kNone)
    return out;
  out.event.sim_time_ns = c.header.sim_time_ns;
  out.event.vehicle = vehicle_index;
  out.event.has_thruster = true;
  out.event.thruster = c.command;
  return out;
}

CheckedCommand check_command(const lauv_msg_FinCommand& c, std::string_view vehicle,
                             int vehicle_index, const CommandLimits& limits) noexcept {
  CheckedCommand out;
  out.rejection = check_header(c.header, vehicle);
  // Non-finite is reported before out-of-range, whichever fin comes first.
  for (int i = 0; i < 4 && out.rejection == Rejection::kNone; ++i) {
    if (!std::isfinite(c.angle[i]))
      out.rejection = Rejection::kNonFinite;
  }
  for (int i = 0; i < 4 && out.rejection == Rejection::kNone; ++i)
    out.rejection = check_value(c.angle[i], limits.fin_angle);
  if (out.rejection != Rejection::kNone)
    return out;
  out.event.sim_time_ns = c.header.sim_time_ns;
  out.event.vehicle = vehicle_index;
  out.event.has_fins = true;
  for (int i = 0; i < 4; ++i)
    out.event.fins[static_cast<std::size_t>(i)] = c.angle[i];
  return out;
}

}  // namespace lauv::drivers
