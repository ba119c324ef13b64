#include "lauv/daemon/dds_interface.hpp"

#include <pthread.h>

#include "lauv/drivers/outgoing_sample.hpp"
#include "lauv/drivers/topic_catalogue.hpp"

namespace lauv::daemon {
namespace {

// Deleting a reliable writer waits for its readers' acknowledgements. A
// controller that is alive acknowledges within milliseconds on loopback; a
// killed one stays matched until its lease ends and never does, and with
// Cyclone's default of 1 s per writer the daemon exited 7 s after its last
// line when a lock-step controller was killed (each of its reliable sensor
// streams in turn).
constexpr std::chrono::milliseconds kWriterLinger{100};

dds::DomainConfig domain_of(const DaemonConfig& c) {
  dds::DomainConfig d;
  d.domain_id = c.dds.domain;
  d.profile = c.dds.profile;
  d.writer_linger = kWriterLinger;
  d.security = c.dds.security;
  return d;
}

}  // namespace

DdsInterface::DdsInterface(const DaemonConfig& config,
                           platform::SpscQueue<drivers::OutgoingSample>& outgoing,
                           platform::SpscQueue<drivers::ActuatorCommandEvent>& commands,
                           platform::SpscQueue<FaultOrder>& fault_orders, LockstepGate* gate)
    : config_(config),
      participant_(domain_of(config)),
      others_(participant_, config),
      counters_(std::make_unique<CommandCounters[]>(config.vehicles.size())),
      publisher_(participant_, config, outgoing, counters_.get()),
      receiver_(participant_, config, commands, fault_orders, counters_.get(), gate),
      telemetry_(participant_, drivers::topic::kTelemetry, dds::StreamKind::kLatched) {}

DdsInterface::~DdsInterface() {
  if (sink_)
    sink_->wake();
  receiver_.stop();
  if (receiver_thread_.joinable())
    receiver_thread_.join();
  if (publisher_thread_.joinable())
    publisher_thread_.join();  // only if start() was called: finished is then set by the caller
}

void DdsInterface::start(const std::atomic<bool>& loop_finished, QueueSink& sink) {
  sink_ = &sink;
  // Named, so that per-thread CPU (top -H, /proc/PID/task) tells them apart.
  publisher_thread_ = std::thread([this, &loop_finished, &sink] {
    pthread_setname_np(pthread_self(), "lauvsim-dds-pub");
    publisher_.run(loop_finished, sink.marks());
  });
  receiver_thread_ = std::thread([this] {
    pthread_setname_np(pthread_self(), "lauvsim-dds-rx");
    receiver_.run();
  });
}

void DdsInterface::join() {
  if (sink_)
    sink_->wake();  // a publisher asleep on the marks sees that the loop finished
  if (publisher_thread_.joinable())
    publisher_thread_.join();
  sink_ = nullptr;
  receiver_.stop();
  if (receiver_thread_.joinable())
    receiver_thread_.join();
}

void DdsInterface::publish_telemetry(const TelemetrySnapshot& t, std::int64_t ticks,
                                     int faults_active, std::int64_t sim_time_ns, bool degraded) {
  lauv_msg_DaemonTelemetry m{};
  drivers::fill_header(m.header, "", sim_time_ns);
  m.ticks = ticks;
  m.wakeup_p50 = t.wakeup.p50;
  m.wakeup_p99 = t.wakeup.p99;
  m.wakeup_max = t.wakeup.max;
  m.exec_p50 = t.exec.p50;
  m.exec_p99 = t.exec.p99;
  m.exec_max = t.exec.max;
  m.cpu_load_pct = t.cpu_load_pct;
  m.deadline_misses = total_misses_ += t.deadline_misses;
  m.overruns = total_overruns_ += t.overruns;
  m.real_time_factor = t.real_time_factor;
  m.commands_rejected = commands_rejected();
  m.degraded = degraded;
  m.faults_active = static_cast<std::uint32_t>(faults_active);
  m.fault_commands_rejected = receiver_.fault_commands_rejected();
  m.other_publishers = others_.poll();
  telemetry_.write(m);
}

std::uint64_t DdsInterface::commands_rejected() const noexcept {
  std::uint64_t n = 0;
  for (std::size_t v = 0; v < config_.vehicles.size(); ++v)
    n += counters_[v].thruster_rejected.load() + counters_[v].fin_rejected.load();
  return n;
}

std::uint64_t DdsInterface::commands_accepted() const noexcept {
  std::uint64_t n = 0;
  for (std::size_t v = 0; v < config_.vehicles.size(); ++v)
    n += counters_[v].thruster_accepted.load() + counters_[v].fin_accepted.load();
  return n;
}

std::uint64_t DdsInterface::commands_dropped() const noexcept {
  std::uint64_t n = 0;
  for (std::size_t v = 0; v < config_.vehicles.size(); ++v)
    n += counters_[v].dropped.load();
  return n;
}

}  // namespace lauv::daemon
