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

/// "unlimited" or the number in decimal.
std::string rlimit_to_string(rlim_t value);

/// strerror_r as a std::string, thread-safe.
std::string errno_text(int err);

}  // namespace lauv::platform::detail
