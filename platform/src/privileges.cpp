#include "privileges.hpp"

#include <linux/capability.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cstring>

namespace lauv::platform::detail {

bool has_effective_capability(int cap) noexcept {
  // capget through the raw syscall: no libcap dependency for one bit test.
  __user_cap_header_struct header{};
  header.version = _LINUX_CAPABILITY_VERSION_3;
  header.pid = 0;  // the calling thread
  __user_cap_data_struct data[_LINUX_CAPABILITY_U32S_3]{};
  if (syscall(SYS_capget, &header, data) != 0)
    return false;
  if (cap < 0 || cap >= 32 * _LINUX_CAPABILITY_U32S_3)
    return false;
  return (data[cap / 32].effective & (1U << (cap % 32))) != 0;
}

rlim_t soft_rlimit(int resource) noexcept {
  rlimit lim{};
  if (getrlimit(static_cast<__rlimit_resource_t>(resource), &lim) != 0)
    return RLIM_INFINITY;
  return lim.rlim_cur;
}

rlim_t hard_rlimit(int resource) noexcept {
  rlimit lim{};
  if (getrlimit(static_cast<__rlimit_resource_t>(resource), &lim) != 0)
    return RLIM_INFINITY;
  return lim.rlim_max;
}

std::string hard_limit_note(int resource, const char* unit_key, const char* nspawn_key) {
  const rlim_t hard = hard_rlimit(resource);
  if (hard == RLIM_INFINITY || hard > soft_rlimit(resource))
    return "";
  return std::string(" The hard limit is ") + rlimit_to_string(hard) +
         " as well, and only a process with CAP_SYS_RESOURCE can raise it: systemd applies " +
         unit_key + " with the closest value it may set, without a message, so a unit's " +
         unit_key + " is capped by the service manager's own hard limit when the manager lacks " +
         "that capability (e.g. systemd as PID 1 of a container whose host lacks it). Raise it "
         "where the limit comes from: the container's host (systemd-nspawn --rlimit=" +
         nspawn_key + "=..., docker run --ulimit) or the parent that set it.";
}

std::string rlimit_to_string(rlim_t value) {
  if (value == RLIM_INFINITY)
    return "unlimited";
  return std::to_string(static_cast<unsigned long long>(value));
}

std::string errno_text(int err) {
  char buf[256];
  // GNU strerror_r returns the message, which may or may not be in buf.
  const char* text = strerror_r(err, buf, sizeof buf);
  return text;
}

}  // namespace lauv::platform::detail
