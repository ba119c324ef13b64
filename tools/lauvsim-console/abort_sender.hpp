// The operator's abort: a latched (reliable, transient-local) write of
// "<vehicle>/abort" on the console's domain, which the bridge forwards to the
// vehicle, where the thruster and fin drivers hold the actuators at rest and
// the autopilot ends its mission (docs/topics.md). Latched, so an abort sent
// while the link is down reaches the vehicle when the bridge matches again.
// It is confirmed when the vehicle's thruster reports ABORTED after it was
// sent; then the console's writer is deleted, so a bridge started later does
// not get it from the console again. (A bridge that forwarded it keeps it in
// its own latched writer until it restarts: docs/shore.md.) Until then the
// abort lives only as long as the console: quitting drops it.
#pragma once

#include <map>
#include <memory>
#include <string>

#include "lauv/dds/endpoint.hpp"
#include "vehicle_view.hpp"

namespace lauv::console {

enum class AbortState { kNone, kSent, kConfirmed, kFailed };

struct AbortStatus {
  AbortState state = AbortState::kNone;
  Clock::time_point sent{};
  std::uint32_t matched = 0;  // readers of the abort (a bridge, a daemon) when last looked
  std::string error;          // kFailed: why
};

class AbortSender {
 public:
  explicit AbortSender(const dds::Participant& p) : participant_(p) {}

  /// Writes the abort for `vehicle` now. Never throws: a DDS failure is
  /// reported in the status (kFailed).
  void send(const std::string& vehicle, const std::string& reason, Clock::time_point now);
  /// Confirms the aborts whose vehicle reports ABORTED since, and refreshes
  /// the matched counts.
  void update(const ViewSet& views);
  AbortStatus status(const std::string& vehicle) const;
  /// Aborts sent and not yet confirmed (quitting would drop them).
  std::size_t pending() const noexcept;

 private:
  struct Pending {
    std::unique_ptr<dds::Writer<lauv_msg_Abort>> writer;
    AbortStatus status;
  };
  const dds::Participant& participant_;
  std::map<std::string, Pending> pending_;
};

const char* abort_state_name(AbortState s) noexcept;

}  // namespace lauv::console
