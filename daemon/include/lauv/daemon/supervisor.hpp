// The main thread while the loop runs: it takes the signals synchronously
// (sigtimedwait, every 20 ms), turns the loop's tick samples into telemetry
// (logged, sent as STATUS= and published every telemetry period), feeds the
// systemd watchdog only while the loop advances, and stops the loop when a
// signal or the DDS side asks. SIGTERM/SIGINT stop at a tick boundary,
// SIGUSR1 logs the statistics so far, SIGUSR2 holds or releases the loop
// (fault injection, to test the watchdog).
#pragma once

#include <signal.h>

#include "lauv/daemon/daemon_config.hpp"
#include "lauv/daemon/dds_interface.hpp"
#include "lauv/daemon/lockstep_gate.hpp"
#include "lauv/daemon/loop_runner.hpp"
#include "lauv/daemon/realtime_setup.hpp"
#include "lauv/daemon/telemetry.hpp"
#include "lauv/daemon/tick_sample.hpp"
#include "lauv/platform/spsc_queue.hpp"
#include "lauv/platform/systemd_notify.hpp"

namespace lauv::daemon {

/// Blocks the signals the supervisor takes (in the calling thread, so every
/// thread created after inherits the mask) and returns their set.
sigset_t block_supervised_signals();

class Supervisor {
 public:
  /// `dds` may be null (dds.enabled false). Everything must outlive this.
  Supervisor(const DaemonConfig& config, LoopControl& control, LockstepGate& gate,
             platform::SpscQueue<TickSample>& samples, Telemetry& telemetry,
             const platform::SystemdNotifier& notifier, DdsInterface* dds,
             const RealtimeReport& realtime, const sigset_t& signals);

  /// Until the loop has finished (STOPPING=1 is sent either way).
  void run();
  /// The tick samples not yet counted, into the telemetry.
  void drain_samples();

 private:
  void on_signal(int sig);
  void report_telemetry(platform::MonotonicTime now, std::int64_t ticks);
  void feed_watchdog(platform::MonotonicTime now, std::int64_t ticks);

  const DaemonConfig& config_;
  LoopControl& control_;
  LockstepGate& gate_;
  platform::SpscQueue<TickSample>& samples_;
  Telemetry& telemetry_;
  const platform::SystemdNotifier& notifier_;
  DdsInterface* dds_;
  const RealtimeReport& realtime_;
  sigset_t signals_;
  platform::Duration ping_{0};
  platform::MonotonicTime next_telemetry_{}, next_ping_{};
  std::int64_t ticks_at_last_ping_ = -1;
  bool stall_reported_ = false;
};

/// Logs a failed sd_notify (the daemon runs on without systemd's answer).
void warn_if_failed(const platform::Status& s, const char* what);

}  // namespace lauv::daemon
