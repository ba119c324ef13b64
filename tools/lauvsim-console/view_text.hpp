// The console's text, apart from any terminal: the vehicle list rows, the
// selected vehicle's panel, and the one-line-per-update form for scripts.
// Every value is printed with its unit; a stream without data reads "no
// data" and a stale one carries "STALE <age>", so the screen never shows an
// old value as if it were current.
#pragma once

#include <string>
#include <vector>

#include "vehicle_view.hpp"

namespace lauv::console {

struct TextLine {
  std::string text;
  bool stale = false;  // drawn dimmed
};

/// "ACTIVE", "FAILSAFE", ... (the thruster and fin driver modes).
const char* mode_name(lauv_msg_ActuatorMode m) noexcept;

/// One row of the vehicle list: name, sim time, thruster mode, depth, and
/// whether anything is stale.
std::string list_row(const VehicleView& v, Clock::time_point now, const StalePolicy& p);

/// The selected vehicle's panel, one line per subject: position, depth
/// sensor, attitude, speed, thruster, fins, GPS, DVL, LBL, daemon.
std::vector<TextLine> detail_lines(const VehicleView& v, Clock::time_point now,
                                   const StalePolicy& p);

/// One line of key=value pairs for scripts (docs/shore.md lists the keys):
/// "-" for a value never received; `stale=` names the stale streams.
std::string update_line(const VehicleView& v, Clock::time_point now, const StalePolicy& p);

}  // namespace lauv::console
