#include "abort_status.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace lauv::console {

const char* abort_state_name(AbortState s) noexcept {
  switch (s) {
    case AbortState::kNone:
      return "none";
    case AbortState::kSent:
      return "sent, not yet confirmed";
    case AbortState::kConfirmed:
      return "confirmed (thruster ABORTED)";
    case AbortState::kFailed:
      return "FAILED";
  }
  return "?";
}

bool abort_link_quiet(const AbortStatus& s, Clock::time_point now) noexcept {
  const Clock::time_point since = s.heard == Clock::time_point{} ? s.sent : s.heard;
  return s.matched > 0 && now - since >= kQuietAfter;
}

std::string abort_link_text(const AbortStatus& s, Clock::time_point now) {
  if (s.matched == 0) {
    if (s.ever_matched)
      return "NO BRIDGE any more: the abort's reader has gone";
    if (now - s.sent < kMatchWait)
      return "looking for a bridge (no reader of the abort yet)";
    return "NO BRIDGE: no reader of the abort matched";
  }
  const std::string readers = fmt::format("{} reader(s) matched", s.matched);
  const bool never = s.heard == Clock::time_point{};
  if (!abort_link_quiet(s, now))
    return never ? readers + ", nothing heard from the vehicle yet"
                 : fmt::format("{}, vehicle heard {:.1f} s ago", readers, age_s(s.heard, now));
  return fmt::format(
      "{}, but nothing heard from the vehicle for {:.1f} s{}: the bridge or the link may be down "
      "(a killed bridge stays matched up to {} s)",
      readers, age_s(never ? s.sent : s.heard, now), never ? ", since the abort was sent" : "",
      kPeerLease.count());
}

Clock::time_point last_heard(const VehicleView& v) noexcept {
  Clock::time_point t{};
  for (const Clock::time_point r :
       {v.truth.received, v.depth.received, v.gps.received, v.dvl.received, v.ctd.received,
        v.lbl_any.received, v.thruster.received, v.fins.received, v.telemetry.received})
    t = std::max(t, r);
  return t;
}

}  // namespace lauv::console
