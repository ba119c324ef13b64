#include "lauv/platform/systemd_notify.hpp"

#include <systemd/sd-daemon.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>

#include "privileges.hpp"

namespace lauv::platform {

Result<SystemdNotifier> SystemdNotifier::from_environment() {
  SystemdNotifier n;
  if (const char* s = std::getenv("NOTIFY_SOCKET"); s != nullptr && *s != '\0') {
    n.enabled_ = true;
    n.socket_ = s;
  }
  std::uint64_t usec = 0;
  const int rc = sd_watchdog_enabled(/*unset_environment=*/0, &usec);
  if (rc < 0) {
    const char* value = std::getenv("WATCHDOG_USEC");
    const char* pid = std::getenv("WATCHDOG_PID");
    return Error{
        ErrorCode::kInvalidArgument, -rc,
        std::string("invalid systemd watchdog settings in the environment: WATCHDOG_USEC='") +
            (value ? value : "") + "' WATCHDOG_PID='" + (pid ? pid : "") +
            "' (WATCHDOG_USEC must be a positive number of microseconds): " +
            detail::errno_text(-rc)};
  }
  if (rc > 0)
    n.watchdog_ = Duration{static_cast<std::int64_t>(usec) * 1000};
  return n;
}

std::optional<Duration> SystemdNotifier::watchdog_ping_interval() const noexcept {
  if (!watchdog_)
    return std::nullopt;
  return *watchdog_ / 2;
}

Status SystemdNotifier::status(std::string_view text) const {
  std::string line = "STATUS=";
  line += text;
  std::replace(line.begin(), line.end(), '\n', ' ');
  return notify(line);
}

Status SystemdNotifier::notify(std::string_view assignments) const {
  if (!enabled_)
    return {};
  const std::string message(assignments);
  // unset_environment = 0: later calls (and the watchdog) still find NOTIFY_SOCKET.
  const int rc = sd_notify(0, message.c_str());
  if (rc < 0) {
    return Error{ErrorCode::kSystemError, -rc,
                 "sd_notify(\"" + message + "\") to NOTIFY_SOCKET=" + socket_ +
                     " failed: " + detail::errno_text(-rc)};
  }
  return {};
}

}  // namespace lauv::platform
