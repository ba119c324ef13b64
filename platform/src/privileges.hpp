// Private to platform/: what this process is allowed to do, so that a refusal
// by the kernel can be explained (which limit, which capability) instead of
// being reported as a bare EPERM.
#pragma once

#include <sys/resource.h>

#include <string>

namespace lauv::platform::detail {

/// True if the calling thread has `cap` (a CAP_* number) in its effective set.
bool has_effective_capability(int cap) noexcept;

/// The soft limit of `resource` (RLIMIT_*), RLIM_INFINITY if it cannot be read.
rlim_t soft_rlimit(int resource) noexcept;

/// The hard limit of `resource`, RLIM_INFINITY if it cannot be read.
rlim_t hard_rlimit(int resource) noexcept;

/// A sentence on what caps the soft limit of `resource` when it is too low:
/// the hard limit, which only a process with CAP_SYS_RESOURCE can raise. A
/// systemd unit's `unit_key` (LimitMEMLOCK=, LimitRTPRIO=) is applied with the
/// closest value the service manager may set, silently, so a manager without
/// that capability (systemd as PID 1 of a container whose host lacks it)
/// cannot honour it: the limit must be raised where it comes from (`nspawn_key`,
/// e.g. MEMLOCK for systemd-nspawn --rlimit=MEMLOCK=infinity). "" if the hard
/// limit is above the soft one (then ulimit can raise it).
std::string hard_limit_note(int resource, const char* unit_key, const char* nspawn_key);

/// "unlimited" or the number in decimal.
std::string rlimit_to_string(rlim_t value);

/// strerror_r as a std::string, thread-safe.
std::string errno_text(int err);

}  // namespace lauv::platform::detail
