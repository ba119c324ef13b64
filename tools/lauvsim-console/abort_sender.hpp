// The operator's abort: a latched (reliable, transient-local) write of
// "<vehicle>/abort" on the console's domain, which the bridge forwards to the
// vehicle, where the thruster and fin drivers hold the actuators at rest and
// the autopilot ends its mission (docs/topics.md). Latched, so an abort sent
// while the link is down reaches the vehicle when the bridge matches again.
// It is confirmed when the vehicle's thruster reports ABORTED after it was
// sent; then the console's writer is deleted, so a bridge started later does
// not get it from the console again. (A bridge that forwarded it keeps it in
// its own latched writer until it restarts: docs/shore.md.) Until then the
// abort lives only as long as the console: quitting drops it. What it
// reports about who carries the abort is in abort_status.hpp.
#pragma once

#include <map>
#include <memory>
#include <string>

#include "abort_status.hpp"
#include "lauv/dds/endpoint.hpp"
#include "vehicle_view.hpp"

namespace lauv::console {

class AbortSender {
 public:
  explicit AbortSender(const dds::Participant& p) : participant_(p) {}

  /// Writes the abort for `vehicle` now. Never throws: a DDS failure is
  /// reported in the status (kFailed).
  void send(const std::string& vehicle, const std::string& reason, Clock::time_point now);
  /// Confirms the aborts whose vehicle reports ABORTED since, refreshes the
  /// matched counts and when each vehicle was last heard, and logs what
  /// changed: a reader found or gone, none within kMatchWait, the vehicle
  /// quiet for kQuietAfter while a reader is matched.
  void update(const ViewSet& views, Clock::time_point now);
  AbortStatus status(const std::string& vehicle) const;
  /// Aborts sent and not yet confirmed (quitting would drop them).
  std::size_t pending() const noexcept;

 private:
  struct Pending {
    std::unique_ptr<dds::Writer<lauv_msg_Abort>> writer;
    AbortStatus status;
    bool told_link = false;   // the first "who is there" line was logged
    bool told_quiet = false;  // the vehicle went quiet while matched: logged
  };
  void log_link_changes(const std::string& vehicle, Pending& p, std::uint32_t was,
                        Clock::time_point now);
  const dds::Participant& participant_;
  std::map<std::string, Pending> pending_;
};

}  // namespace lauv::console
