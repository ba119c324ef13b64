// A fault as a scenario file or a fault command (lauvsim/fault) asks for it,
// by names, and its resolution against the configuration: the vehicle by
// name, the device by its catalogue name and whether the vehicle carries it,
// the field by name, and the checks of drivers::fault_problem(). Both the
// scenario file and the daemon's fault receiver go through resolve_fault(),
// so a fault is refused for the same reasons wherever it comes from.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "lauv/daemon/daemon_config.hpp"
#include "lauv/drivers/fault.hpp"
#include "lauv/msg/simulation.h"

namespace lauv::daemon {

struct FaultRequest {
  std::string vehicle;
  drivers::FaultKind kind = lauv_msg_FAULT_STUCK;
  std::string device;  // sensor faults
  std::string field;   // "": the device's first field, for the kinds that take one
  int element = -1;
  int fin = -1;
  bool has_value = false;
  double value = 0.0;  // SI (drivers::FaultSpec)
  double rate = 0.0;
  std::int64_t start_ns = 0;
  std::int64_t end_ns = -1;
};

/// What is wrong with a request: the key at fault ("device", "field",
/// "kind", ...) and why. Empty `problem`: nothing.
struct FaultRequestProblem {
  std::string key;
  std::string problem;
  explicit operator bool() const { return !problem.empty(); }
};

/// A fault commanded at run time, resolved, on its way from the DDS thread to
/// the loop (plain data, through an SPSC queue). The loop gives it its id and
/// its start, the next tick boundary (Simulation::order_fault).
struct FaultOrder {
  drivers::FaultSpec spec;       // vehicle, kind, target, parameter
  std::int64_t duration_ns = 0;  // 0: to the end of the run
  bool clear = false;            // end fault `clear_id` of spec.vehicle instead
  std::uint32_t clear_id = 0;
};

/// Fills `out` (id as given in it) from `r`, or says what is wrong.
FaultRequestProblem resolve_fault(const FaultRequest& r, const std::vector<VehicleConfig>& vehicles,
                                  drivers::FaultSpec& out);

/// A fault command as it came from lauvsim/fault, resolved into `out`, or
/// why it is refused ("" if taken). What the daemon's receiver does with one.
std::string fault_order_of(const lauv_msg_FaultCommand& c,
                           const std::vector<VehicleConfig>& vehicles, FaultOrder& out);

}  // namespace lauv::daemon
