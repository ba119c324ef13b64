// The systemd service-manager protocol (sd_notify(3)): tell systemd when the
// daemon is ready (Type=notify), what it is doing (STATUS=, shown by
// `systemctl status`), that it is alive (WATCHDOG=1, when the unit has
// WatchdogSec=) and that it is stopping. Outside systemd (NOTIFY_SOCKET unset)
// every call does nothing and succeeds, so the daemon needs no special case.
//
// The calls send a datagram on a unix socket: quick, but a system call that can
// block, so the loop thread never calls them itself; a supervisor thread feeds
// the watchdog after checking the loop's heartbeat.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "lauv/platform/clock.hpp"
#include "lauv/platform/result.hpp"

namespace lauv::platform {

class SystemdNotifier {
 public:
  /// Reads NOTIFY_SOCKET and the watchdog settings (WATCHDOG_USEC, and
  /// WATCHDOG_PID, which must name this process if set) from the environment,
  /// leaving it unchanged. Fails with a clear message if WATCHDOG_USEC is set
  /// but not a valid positive number of microseconds.
  static Result<SystemdNotifier> from_environment();

  /// True if NOTIFY_SOCKET was set, i.e. a service manager listens.
  bool enabled() const noexcept { return enabled_; }
  /// The NOTIFY_SOCKET address ("" when disabled), for log messages.
  const std::string& socket() const noexcept { return socket_; }

  /// WatchdogSec= of the unit, if the watchdog is on for this process.
  std::optional<Duration> watchdog_timeout() const noexcept { return watchdog_; }
  /// How often to send WATCHDOG=1: half the timeout, as sd_watchdog_enabled(3) advises.
  std::optional<Duration> watchdog_ping_interval() const noexcept;

  Status ready() const { return notify("READY=1"); }
  /// STATUS=<text>; line breaks become spaces (a newline would end the assignment).
  Status status(std::string_view text) const;
  Status watchdog() const { return notify("WATCHDOG=1"); }
  Status stopping() const { return notify("STOPPING=1"); }
  /// Any newline-separated assignments, sent as one datagram.
  Status notify(std::string_view assignments) const;

 private:
  SystemdNotifier() = default;

  bool enabled_ = false;
  std::string socket_;
  std::optional<Duration> watchdog_;
};

}  // namespace lauv::platform
