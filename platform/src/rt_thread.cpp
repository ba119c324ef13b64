#include "lauv/platform/rt_thread.hpp"

#include <alloca.h>
#include <linux/capability.h>
#include <sched.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <memory>
#include <sstream>
#include <utility>

#include "privileges.hpp"

namespace lauv::platform {
namespace {

constexpr std::size_t kMaxThreadName = 15;  // TASK_COMM_LEN - 1

int native_policy(SchedPolicy policy) noexcept {
  switch (policy) {
    case SchedPolicy::kFifo:
      return SCHED_FIFO;
    case SchedPolicy::kRoundRobin:
      return SCHED_RR;
    case SchedPolicy::kOther:
      break;
  }
  return SCHED_OTHER;
}

std::string cpu_list(const cpu_set_t& set) {
  std::string out;
  for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu) {
    if (!CPU_ISSET(cpu, &set))
      continue;
    if (!out.empty())
      out += ',';
    out += std::to_string(cpu);
  }
  return out.empty() ? "none" : out;
}

std::string describe(const ThreadConfig& config) {
  std::string s = std::string(to_string(config.policy)) + " priority " +
                  std::to_string(config.priority) + " for thread";
  if (!config.name.empty())
    s += " '" + config.name + "'";
  return s;
}

Error invalid(std::string message) {
  return Error{ErrorCode::kInvalidArgument, EINVAL, std::move(message)};
}

// Turns an EPERM from pthread_create/pthread_setschedparam into a sentence
// naming the missing privilege and the ways to grant it.
Error scheduling_refused(const ThreadConfig& config, int err) {
  std::ostringstream msg;
  msg << "cannot use " << describe(config) << ": " << detail::errno_text(err) << " ("
      << (err == EPERM ? "EPERM" : "errno " + std::to_string(err)) << "). ";
  if (err != EPERM) {
    return Error{ErrorCode::kSystemError, err, msg.str()};
  }
  const rlim_t rtprio = detail::soft_rlimit(RLIMIT_RTPRIO);
  const bool cap_sys_nice = detail::has_effective_capability(CAP_SYS_NICE);
  const bool rlimit_ok =
      rtprio == RLIM_INFINITY || static_cast<long long>(rtprio) >= config.priority;
  if (!cap_sys_nice && !rlimit_ok) {
    msg << "RLIMIT_RTPRIO is " << detail::rlimit_to_string(rtprio)
        << " (below the requested priority " << config.priority
        << ") and the process lacks CAP_SYS_NICE. To allow it, either raise the limit "
           "(LimitRTPRIO="
        << config.priority << " or higher in the systemd unit, `ulimit -r " << config.priority
        << "`, or an rtprio line in /etc/security/limits.conf) or grant CAP_SYS_NICE (run as "
           "root, AmbientCapabilities=CAP_SYS_NICE in the unit, or `setcap cap_sys_nice+ep` "
           "on the binary); otherwise configure SCHED_OTHER and accept degraded timing."
        << detail::hard_limit_note(RLIMIT_RTPRIO, "LimitRTPRIO=", "RTPRIO");
  } else {
    msg << "The process has " << (cap_sys_nice ? "CAP_SYS_NICE" : "no CAP_SYS_NICE")
        << " and RLIMIT_RTPRIO " << detail::rlimit_to_string(rtprio)
        << ", which should suffice: the cgroup probably has no real-time budget "
           "(CONFIG_RT_GROUP_SCHED with cpu.rt_runtime_us 0) or a security policy forbids "
           "real-time scheduling. Run the service in a cgroup with real-time runtime, or "
           "configure SCHED_OTHER and accept degraded timing.";
  }
  return Error{ErrorCode::kPermissionDenied, err, msg.str()};
}

Status check_name(const std::string& name) {
  if (name.size() > kMaxThreadName) {
    return invalid("thread name '" + name + "' is " + std::to_string(name.size()) +
                   " bytes; Linux allows at most 15");
  }
  return {};
}

Status check_cpus(const std::vector<int>& cpus) {
  if (cpus.empty())
    return {};
  cpu_set_t allowed;
  CPU_ZERO(&allowed);
  if (sched_getaffinity(0, sizeof allowed, &allowed) != 0) {
    const int err = errno;
    return Error{
        ErrorCode::kSystemError, err,
        "cannot read this process's CPU set (sched_getaffinity): " + detail::errno_text(err)};
  }
  for (const int cpu : cpus) {
    if (cpu < 0 || cpu >= CPU_SETSIZE || !CPU_ISSET(cpu, &allowed)) {
      return invalid("CPU " + std::to_string(cpu) + " is not in this process's allowed CPU set {" +
                     cpu_list(allowed) +
                     "} (set by the machine, taskset, or the cgroup's cpuset / the unit's "
                     "AllowedCPUs=); choose CPUs from that set");
    }
  }
  return {};
}

cpu_set_t to_cpu_set(const std::vector<int>& cpus) {
  cpu_set_t set;
  CPU_ZERO(&set);
  for (const int cpu : cpus)
    CPU_SET(cpu, &set);
  return set;
}

Status check_scheduling(const ThreadConfig& config) {
  const int policy = native_policy(config.policy);
  const int lo = sched_get_priority_min(policy);
  const int hi = sched_get_priority_max(policy);
  if (config.priority < lo || config.priority > hi) {
    return invalid("priority " + std::to_string(config.priority) + " is out of range for " +
                   to_string(config.policy) + ": allowed " + std::to_string(lo) + ".." +
                   std::to_string(hi) +
                   (config.policy == SchedPolicy::kOther
                        ? " (use SCHED_FIFO or SCHED_RR for a real-time priority)"
                        : ""));
  }
  return {};
}

struct StartBlock {
  std::function<void()> body;
  bool prefault = false;
};

// Bytes between the current frame and the low end of the calling thread's
// stack. Measured, not derived from the configured size: glibc keeps the static
// TLS at the top of a thread's stack, and under sanitizers that is large.
std::size_t free_stack_below_here() noexcept;

// Prefaults up to `limit` bytes below the current frame, keeping
// kStackPrefaultMargin free at the low end.
void prefault_free_stack(std::size_t limit) noexcept {
  const std::size_t free_bytes = free_stack_below_here();
  if (free_bytes <= kStackPrefaultMargin)
    return;
  const std::size_t bytes = std::min(limit, free_bytes - kStackPrefaultMargin);
  prefault_stack(bytes);
}

void* thread_entry(void* arg) {
  std::unique_ptr<StartBlock> block(static_cast<StartBlock*>(arg));
  if (block->prefault)
    prefault_free_stack(SIZE_MAX);
  block->body();
  return nullptr;
}

std::size_t free_stack_below_here() noexcept {
  pthread_attr_t attr;
  if (pthread_getattr_np(pthread_self(), &attr) != 0)
    return 0;
  void* low = nullptr;
  std::size_t size = 0;
  const int rc = pthread_attr_getstack(&attr, &low, &size);
  pthread_attr_destroy(&attr);
  if (rc != 0)
    return 0;
  // The frame address, not a local's: under ASan locals may live on a fake stack.
  const auto here_addr = reinterpret_cast<std::uintptr_t>(__builtin_frame_address(0));
  const auto low_addr = reinterpret_cast<std::uintptr_t>(low);
  return here_addr > low_addr ? here_addr - low_addr : 0;
}

}  // namespace

const char* to_string(SchedPolicy policy) noexcept {
  switch (policy) {
    case SchedPolicy::kFifo:
      return "SCHED_FIFO";
    case SchedPolicy::kRoundRobin:
      return "SCHED_RR";
    case SchedPolicy::kOther:
      break;
  }
  return "SCHED_OTHER";
}

// What applies to any thread, new or calling: policy and priority, name, CPUs.
static Status check_scheduling_name_and_cpus(const ThreadConfig& config) {
  if (auto s = check_scheduling(config); !s)
    return s;
  if (auto s = check_name(config.name); !s)
    return s;
  if (auto s = check_cpus(config.cpus); !s)
    return s;
  return {};
}

Status check_thread_config(const ThreadConfig& config) {
  if (auto s = check_scheduling_name_and_cpus(config); !s)
    return s;
  const auto min_stack = static_cast<std::size_t>(sysconf(_SC_THREAD_STACK_MIN));
  if (config.stack_size < min_stack + kStackPrefaultMargin) {
    return invalid("stack size " + std::to_string(config.stack_size) +
                   " bytes is below the minimum " +
                   std::to_string(min_stack + kStackPrefaultMargin) +
                   " (PTHREAD_STACK_MIN + prefault margin)");
  }
  return {};
}

Result<RtThread> RtThread::start(const ThreadConfig& config, std::function<void()> body) {
  if (auto s = check_thread_config(config); !s)
    return s.error();
  if (!body)
    return invalid("RtThread::start needs a body to run");

  pthread_attr_t attr;
  if (int rc = pthread_attr_init(&attr); rc != 0) {
    return Error{ErrorCode::kSystemError, rc, "pthread_attr_init: " + detail::errno_text(rc)};
  }
  // Holds attr for the rest of this function.
  struct AttrGuard {
    pthread_attr_t* a;
    ~AttrGuard() { pthread_attr_destroy(a); }
  } guard{&attr};

  sched_param param{};
  param.sched_priority = config.priority;
  int rc = pthread_attr_setinheritsched(&attr, PTHREAD_EXPLICIT_SCHED);
  if (rc == 0)
    rc = pthread_attr_setschedpolicy(&attr, native_policy(config.policy));
  if (rc == 0)
    rc = pthread_attr_setschedparam(&attr, &param);
  if (rc == 0)
    rc = pthread_attr_setstacksize(&attr, config.stack_size);
  if (rc == 0 && !config.cpus.empty()) {
    const cpu_set_t set = to_cpu_set(config.cpus);
    rc = pthread_attr_setaffinity_np(&attr, sizeof set, &set);
  }
  if (rc != 0) {
    return Error{
        ErrorCode::kInvalidArgument, rc,
        "cannot set the thread attributes for " + describe(config) + ": " + detail::errno_text(rc)};
  }

  auto block = std::make_unique<StartBlock>();
  block->body = std::move(body);
  block->prefault = config.prefault_stack;

  RtThread thread;
  rc = pthread_create(&thread.handle_, &attr, &thread_entry, block.get());
  if (rc != 0) {
    if (rc == EPERM)
      return scheduling_refused(config, rc);
    if (rc == EAGAIN) {
      return Error{ErrorCode::kResourceLimit, rc,
                   "cannot create " + describe(config) + ": " + detail::errno_text(rc) +
                       " (EAGAIN: RLIMIT_NPROC, the kernel's thread limit or memory for the " +
                       std::to_string(config.stack_size) + "-byte stack)"};
    }
    return Error{ErrorCode::kSystemError, rc,
                 "cannot create " + describe(config) + ": " + detail::errno_text(rc)};
  }
  block.release();  // now owned by thread_entry
  thread.joinable_ = true;
  // Named from here so the name is visible as soon as start() returns; the
  // length was checked, so this cannot fail with ERANGE.
  if (!config.name.empty())
    pthread_setname_np(thread.handle_, config.name.c_str());
  return thread;
}

RtThread::RtThread(RtThread&& other) noexcept
    : handle_(other.handle_), joinable_(std::exchange(other.joinable_, false)) {}

RtThread& RtThread::operator=(RtThread&& other) noexcept {
  if (this != &other) {
    join();
    handle_ = other.handle_;
    joinable_ = std::exchange(other.joinable_, false);
  }
  return *this;
}

RtThread::~RtThread() {
  join();
}

void RtThread::join() noexcept {
  if (!joinable_)
    return;
  pthread_join(handle_, nullptr);
  joinable_ = false;
}

Status apply_to_calling_thread(const ThreadConfig& config) {
  if (auto s = check_scheduling_name_and_cpus(config); !s)
    return s;

  const pthread_t self = pthread_self();
  int old_policy = SCHED_OTHER;
  sched_param old_param{};
  pthread_getschedparam(self, &old_policy, &old_param);

  sched_param param{};
  param.sched_priority = config.priority;
  if (int rc = pthread_setschedparam(self, native_policy(config.policy), &param); rc != 0) {
    return scheduling_refused(config, rc);
  }
  if (!config.cpus.empty()) {
    const cpu_set_t set = to_cpu_set(config.cpus);
    if (int rc = pthread_setaffinity_np(self, sizeof set, &set); rc != 0) {
      pthread_setschedparam(self, old_policy, &old_param);  // keep "unchanged on error"
      return Error{ErrorCode::kSystemError, rc,
                   "cannot pin " + describe(config) + " to CPUs {" + cpu_list(set) +
                       "}: " + detail::errno_text(rc)};
    }
  }
  if (!config.name.empty())
    pthread_setname_np(self, config.name.c_str());
  if (config.prefault_stack)
    prefault_free_stack(config.stack_size);
  return {};
}

// Not inlined, so the alloca'd block is this frame's and is released on return.
__attribute__((noinline)) void prefault_stack(std::size_t bytes) noexcept {
  if (bytes == 0)
    return;
  auto* block = static_cast<volatile unsigned char*>(alloca(bytes));
  const auto page = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
  for (std::size_t i = 0; i < bytes; i += page)
    block[i] = 0;
  block[bytes - 1] = 0;
}

}  // namespace lauv::platform
