// What the console knows of an abort it sent, and how it says so: whether a
// reader of "<vehicle>/abort" (a bridge, or a daemon on its own domain) is
// matched, and when the vehicle was last heard, so that the operator is told
// whether anyone is there to carry the abort, not just a count. Pure data and
// text: no DDS entities (AbortSender fills it in), tested on its own.
//
// Two things make the bare matched count mislead. Matching is asynchronous:
// a writer made a moment ago has no reader yet although a bridge is running,
// so "no bridge" is only said after kMatchWait. And a bridge that was killed
// (SIGKILL, a crash, power) stays matched until its participant's lease ends:
// Cyclone's Discovery/LeaseDuration, 10 s by default, which our profiles do
// not change (a shorter lease needs more frequent participant announcements,
// air time the radio link's budget pays, docs/shore.md). So a matched reader
// with nothing heard from the vehicle for kQuietAfter is reported as such.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

#include "vehicle_view.hpp"

namespace lauv::console {

enum class AbortState { kNone, kSent, kConfirmed, kFailed };

/// How long after the abort's writer is made a reader may take to match
/// before the console says there is no bridge (discovery on loopback or a
/// link that is up takes well under a second).
inline constexpr std::chrono::seconds kMatchWait{3};
/// Nothing heard from the vehicle for this long while a reader is matched:
/// the reader is likely a bridge that is gone. The bridge forwards the
/// vehicle's state at 1 Hz (config/bridge/shore-link.yaml), so 3 s is three
/// missed samples.
inline constexpr std::chrono::seconds kQuietAfter{3};
/// A killed bridge's reader stays matched this long (Cyclone's default
/// participant lease, Discovery/LeaseDuration).
inline constexpr std::chrono::seconds kPeerLease{10};

struct AbortStatus {
  AbortState state = AbortState::kNone;
  Clock::time_point sent{};
  std::uint32_t matched = 0;  // readers of the abort matched now (current count)
  bool ever_matched = false;  // some reader matched since it was sent
  Clock::time_point heard{};  // the vehicle's newest sample, any stream; {}: none yet
  std::string error;          // kFailed: why
};

/// "none", "sent, not yet confirmed", "confirmed (thruster ABORTED)", "FAILED".
const char* abort_state_name(AbortState s) noexcept;

/// Who is there to carry a sent abort, at `now`:
///   "looking for a bridge (no reader of the abort yet)"         before kMatchWait
///   "NO BRIDGE: no reader of the abort matched"                  after it
///   "NO BRIDGE any more: the abort's reader has gone"            matched once, not now
///   "1 reader(s) matched, vehicle heard 0.4 s ago" (or "nothing heard from the vehicle yet")
///   "1 reader(s) matched, but nothing heard from the vehicle for 4.2 s: the bridge or the
///    link may be down (a killed bridge stays matched up to 10 s)"   see abort_link_quiet
std::string abort_link_text(const AbortStatus& s, Clock::time_point now);
/// A reader is matched but the vehicle has not been heard for kQuietAfter
/// (since the abort was sent, if never).
bool abort_link_quiet(const AbortStatus& s, Clock::time_point now) noexcept;

/// The newest arrival of any of the vehicle's streams; {} if none.
Clock::time_point last_heard(const VehicleView& v) noexcept;

}  // namespace lauv::console
