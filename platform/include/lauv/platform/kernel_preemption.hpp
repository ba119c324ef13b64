// Which preemption model the running kernel has. The daemon prints it at start,
// because a 100 Hz SCHED_FIFO loop on a kernel without PREEMPT_RT still works
// but has millisecond wake-up tails, and whoever reads the latency report must
// know which kind of kernel produced it.
//
// Sources, in order of authority: /sys/kernel/realtime ("1" on PREEMPT_RT),
// /sys/kernel/debug/sched/preempt (the current mode of a PREEMPT_DYNAMIC kernel,
// e.g. "none voluntary (full) lazy"; needs debugfs), the preempt= boot parameter
// in /proc/cmdline, and the build flags in `uname -v` (PREEMPT_RT, PREEMPT_LAZY,
// PREEMPT_DYNAMIC, PREEMPT).
#pragma once

#include <string>

namespace lauv::platform {

enum class PreemptionModel {
  kUnknown,             ///< PREEMPT_DYNAMIC and the current mode is not visible
  kNoForcedPreemption,  ///< no PREEMPT flag: PREEMPT_NONE or PREEMPT_VOLUNTARY
  kNone,                ///< preempt=none (dynamic kernel)
  kVoluntary,           ///< preempt=voluntary (dynamic kernel)
  kFull,                ///< PREEMPT (low-latency desktop), or preempt=full
  kLazy,                ///< PREEMPT_LAZY, or preempt=lazy
  kRealtime,            ///< PREEMPT_RT
};

/// "unknown", "none or voluntary", "none", "voluntary", "full", "lazy", "PREEMPT_RT".
const char* to_string(PreemptionModel model) noexcept;

/// The raw texts the model is derived from; an empty string means "not available".
struct KernelPreemptionSources {
  std::string uname_release;        ///< uname -r
  std::string uname_version;        ///< uname -v, e.g. "#1 SMP PREEMPT_DYNAMIC ..."
  std::string sys_kernel_realtime;  ///< contents of /sys/kernel/realtime
  std::string sched_preempt;        ///< contents of /sys/kernel/debug/sched/preempt
  std::string proc_cmdline;         ///< contents of /proc/cmdline
};

struct KernelPreemption {
  PreemptionModel model = PreemptionModel::kUnknown;
  bool dynamic = false;  ///< PREEMPT_DYNAMIC: the model can be chosen at boot
  KernelPreemptionSources sources;

  bool is_realtime() const noexcept { return model == PreemptionModel::kRealtime; }
  /// One line for the start-up log, saying what the model means for latency.
  std::string summary() const;
};

/// Derives the model from the given texts (pure; for tests and for reports
/// made elsewhere).
KernelPreemption classify_kernel_preemption(const KernelPreemptionSources& sources);

/// Reads the sources on this machine and classifies them.
KernelPreemption detect_kernel_preemption();

}  // namespace lauv::platform
