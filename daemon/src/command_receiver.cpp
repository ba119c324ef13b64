#include "lauv/daemon/command_receiver.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string_view>

#include "lauv/drivers/command_check.hpp"
#include "lauv/drivers/topic_catalogue.hpp"
#include "lauv/idl/bounded_string.hpp"
#include "lauv/ros2/ros2_commands.hpp"

namespace lauv::daemon {
namespace {

using drivers::Rejection;

constexpr auto kWait = std::chrono::milliseconds(20);
constexpr auto kRejectionSummary = std::chrono::seconds(5);
constexpr auto kWaitReport = std::chrono::seconds(5);

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v)
    s += (s.empty() ? "" : ", ") + x;
  return s;
}

}  // namespace

struct CommandReceiver::VehicleReaders {
  VehicleReaders(const dds::Participant& p, const VehicleConfig& v)
      : name(v.name),
        limits{1.0, v.params.fins.max_angle},
        thruster(p, dds::vehicle_topic(v.name, drivers::topic::kThrusterCommand),
                 dds::StreamKind::kCommand),
        fins(p, dds::vehicle_topic(v.name, drivers::topic::kFinCommand), dds::StreamKind::kCommand),
        abort(p, dds::vehicle_topic(v.name, drivers::topic::kAbort), dds::StreamKind::kLatched) {}
  std::string name;
  drivers::CommandLimits limits;
  dds::Reader<lauv_msg_ThrusterCommand> thruster;
  dds::Reader<lauv_msg_FinCommand> fins;
  dds::Reader<lauv_msg_Abort> abort;
  std::unique_ptr<ros2::Ros2CommandReaders> ros2;  // dds.ros2 only
  bool aborted = false;
};

// First rejection of each (topic, reason) logged at once with its value, then
// at most one summary per interval: a controller gone mad cannot flood the log.
class CommandReceiver::RejectionLog {
 public:
  void reject(const std::string& topic, Rejection why, const std::string& detail,
              platform::MonotonicTime now) {
    Entry& e = entries_[{topic, static_cast<int>(why)}];
    ++e.total;
    if (e.total == 1) {
      spdlog::warn(
          "{}: command rejected, {} ({}); rejections of this kind are summarised every "
          "{} s",
          topic, drivers::to_string(why), detail, kRejectionSummary.count());
      e.last_report = now;
      e.reported = 1;
      return;
    }
    flush_one(topic, why, e, now);
  }
  void flush(platform::MonotonicTime now) {
    for (auto& [key, e] : entries_)
      flush_one(key.first, static_cast<Rejection>(key.second), e, now);
  }

 private:
  struct Entry {
    std::uint64_t total = 0, reported = 0;
    platform::MonotonicTime last_report{};
  };
  void flush_one(const std::string& topic, Rejection why, Entry& e, platform::MonotonicTime now) {
    if (e.total == e.reported || now - e.last_report < kRejectionSummary)
      return;
    spdlog::warn("{}: {} more command(s) rejected as {} in the last {} s ({} in all)", topic,
                 e.total - e.reported, drivers::to_string(why), kRejectionSummary.count(), e.total);
    e.reported = e.total;
    e.last_report = now;
  }
  std::map<std::pair<std::string, int>, Entry> entries_;
};

CommandReceiver::CommandReceiver(const dds::Participant& participant, const DaemonConfig& config,
                                 platform::SpscQueue<drivers::ActuatorCommandEvent>& commands,
                                 platform::SpscQueue<FaultOrder>& fault_orders,
                                 CommandCounters* counters, LockstepGate* gate)
    : config_(config),
      commands_(commands),
      counters_(counters),
      gate_(gate),
      acks_(participant, drivers::topic::kLockstepAck, dds::StreamKind::kProtocol),
      fault_orders_(fault_orders),
      faults_(participant, drivers::topic::kFault, dds::StreamKind::kProtocol),
      waitset_(participant),
      rejections_(std::make_unique<RejectionLog>()) {
  for (const VehicleConfig& v : config.vehicles) {
    auto& r = readers_.emplace_back(std::make_unique<VehicleReaders>(participant, v));
    waitset_.attach(r->thruster.handle());
    waitset_.attach(r->fins.handle());
    waitset_.attach(r->abort.handle());
    if (config.dds.ros2) {
      // Lock-step: commands come through the protocol only (ros2_commands.hpp).
      const bool read_commands = config.mode != RunMode::kLockstep;
      r->ros2 = std::make_unique<ros2::Ros2CommandReaders>(participant, v.name, read_commands);
      for (const dds_entity_t e : {r->ros2->thruster(), r->ros2->fins(), r->ros2->abort()})
        if (e > 0)
          waitset_.attach(e);
      if (!read_commands)
        spdlog::info(
            "{}: lock-step: the ROS 2 command topics are not read (a lock-step controller "
            "commands on the native topics); /{}/abort is",
            v.name, v.name);
    }
  }
  waitset_.attach(acks_.handle());
  waitset_.attach(faults_.handle());
  if (config.mode == RunMode::kLockstep) {
    lockstep_ = std::make_unique<LockstepCoordinator>(
        config.lockstep.controllers, config.lockstep.tick_timeout, config.lockstep.start_timeout);
  }
}

CommandReceiver::~CommandReceiver() = default;

void CommandReceiver::stop() {
  stop_.store(true);
  waitset_.wake();
}

void CommandReceiver::queue(const drivers::ActuatorCommandEvent& e, std::size_t vehicle) {
  if (!commands_.try_push(e)) {
    // The loop takes up to 64 per tick from a queue of 1024: only a flood
    // gets here. Counted and logged, never silently lost.
    const auto n = counters_[vehicle].dropped.fetch_add(1) + 1;
    if (n == 1 || n % 1000 == 0)
      spdlog::error("{}: the loop's command queue is full: {} command(s) dropped",
                    config_.vehicles[vehicle].name, n);
  }
}

// One command, from the native topic or (seq 0, no lock-step bookkeeping)
// its ROS 2 twin: checked, counted, queued or logged the same way.
void CommandReceiver::on_thruster(const lauv_msg_ThrusterCommand& t, std::size_t v,
                                  const std::string& topic, bool native,
                                  platform::MonotonicTime now) {
  VehicleReaders& r = *readers_[v];
  CommandCounters& c = counters_[v];
  const auto checked = drivers::check_command(t, r.name, static_cast<int>(v), r.limits);
  if (lockstep_ && native)
    lockstep_->on_command(r.name, true, t.header.seq);
  if (checked.rejection == Rejection::kNone) {
    c.thruster_accepted.fetch_add(1, std::memory_order_relaxed);
    queue(checked.event, v);
  } else {
    c.thruster_rejected.fetch_add(1, std::memory_order_relaxed);
    rejections_->reject(topic, checked.rejection, fmt::format("command {}", t.command), now);
  }
}

void CommandReceiver::on_fins(const lauv_msg_FinCommand& f, std::size_t v, const std::string& topic,
                              bool native, platform::MonotonicTime now) {
  VehicleReaders& r = *readers_[v];
  CommandCounters& c = counters_[v];
  const auto checked = drivers::check_command(f, r.name, static_cast<int>(v), r.limits);
  if (lockstep_ && native)
    lockstep_->on_command(r.name, false, f.header.seq);
  if (checked.rejection == Rejection::kNone) {
    c.fin_accepted.fetch_add(1, std::memory_order_relaxed);
    queue(checked.event, v);
  } else {
    c.fin_rejected.fetch_add(1, std::memory_order_relaxed);
    rejections_->reject(topic, checked.rejection,
                        fmt::format("angles [{}, {}, {}, {}] rad, limit {:.4f}", f.angle[0],
                                    f.angle[1], f.angle[2], f.angle[3], r.limits.fin_angle),
                        now);
  }
}

void CommandReceiver::on_abort(const lauv_msg_Abort& a, std::size_t v, const std::string& topic) {
  VehicleReaders& r = *readers_[v];
  const std::string to(idl::bounded_text(a.header.vehicle));
  if (to != r.name) {
    spdlog::warn("{}: abort addressed to '{}' ignored", topic, to);
    return;
  }
  if (r.aborted)
    return;
  r.aborted = true;
  drivers::ActuatorCommandEvent e;
  e.vehicle = static_cast<int>(v);
  e.sim_time_ns = a.header.sim_time_ns;
  e.abort = true;
  spdlog::critical(
      "{}: ABORT received ({}) on {}: thrust 0, fins neutral, commands ignored until restart",
      r.name, idl::bounded_text(a.reason), topic);
  queue(e, v);
}

void CommandReceiver::take_commands(platform::MonotonicTime now) {
  for (std::size_t v = 0; v < readers_.size(); ++v) {
    VehicleReaders& r = *readers_[v];
    lauv_msg_ThrusterCommand t[16];
    for (int n; (n = r.thruster.take(t)) > 0;)
      for (int i = 0; i < n; ++i)
        on_thruster(t[i], v, r.thruster.topic(), true, now);
    lauv_msg_Abort a[4];
    for (int n; (n = r.abort.take(a)) > 0;)
      for (int i = 0; i < n; ++i)
        on_abort(a[i], v, r.abort.topic());
    lauv_msg_FinCommand f[16];
    for (int n; (n = r.fins.take(f)) > 0;)
      for (int i = 0; i < n; ++i)
        on_fins(f[i], v, r.fins.topic(), true, now);
    if (r.ros2) {
      r.ros2->incompatible_writers([&](const std::string& topic, std::uint32_t n) {
        spdlog::warn(
            "{}: {} writer(s) with a QoS this reader cannot match (the abort needs a reliable "
            "publisher): their samples are not received",
            topic, n);
      });
      r.ros2->take(
          [&](const auto& c, const std::string& topic) { on_thruster(c, v, topic, false, now); },
          [&](const auto& c, const std::string& topic) { on_fins(c, v, topic, false, now); },
          [&](const auto& c, const std::string& topic) { on_abort(c, v, topic); });
    }
  }
}

void CommandReceiver::take_faults() {
  lauv_msg_FaultCommand c[8];
  for (int n; (n = faults_.take(c)) > 0;)
    for (int i = 0; i < n; ++i)
      on_fault(c[i]);
}

void CommandReceiver::on_fault(const lauv_msg_FaultCommand& c) {
  auto refuse = [&](const std::string& why) {
    const std::uint64_t n = faults_rejected_.fetch_add(1) + 1;
    if (n <= 20 || n % 1000 == 0)
      spdlog::warn("{}: fault command refused ({} so far): {}", drivers::topic::kFault, n, why);
  };
  FaultOrder order;
  if (const std::string problem = fault_order_of(c, config_.vehicles, order); !problem.empty())
    return refuse(problem);
  if (!fault_orders_.try_push(order))
    return refuse("the loop's fault queue is full");
  const std::string& vehicle = config_.vehicles[static_cast<std::size_t>(order.spec.vehicle)].name;
  spdlog::info("{}: {} {} taken, from the next tick", drivers::topic::kFault, vehicle,
               order.clear ? "end of fault " + std::to_string(order.clear_id)
                           : std::string(drivers::fault_kind_name(order.spec.kind)) + " on " +
                                 drivers::fault_target_name(order.spec));
}

void CommandReceiver::take_acks(platform::MonotonicTime now) {
  lauv_msg_LockstepAck a[16];
  for (int n; (n = acks_.take(a)) > 0;) {
    for (int i = 0; i < n; ++i) {
      if (!lockstep_)
        continue;  // not a lock-step run: acknowledgements mean nothing here
      const AckResult r = lockstep_->on_ack(a[i], now);
      const std::string who(idl::bounded_text(a[i].controller));
      if (r == AckResult::kRegistered)
        spdlog::info("lock-step: controller {} registered (vehicle {})", who, a[i].header.vehicle);
      if (r == AckResult::kLeft)
        spdlog::info("lock-step: controller {} has left at tick {}", who, lockstep_->awaited());
      if (r == AckResult::kUnknownController) {
        if (unknown_controllers_.insert(who).second)
          spdlog::warn(
              "lock-step: acknowledgement from '{}', which is not in "
              "lockstep.controllers ({}): ignored",
              who, join(config_.lockstep.controllers));
      } else if (r == AckResult::kFromTheFuture) {
        spdlog::error("lock-step: {} acknowledged tick {} before it was published (awaited {})",
                      who, a[i].tick, lockstep_->awaited());
      }
    }
  }
}

void CommandReceiver::supervise_lockstep(platform::MonotonicTime now) {
  while (lockstep_->try_advance(now))
    gate_->grant(1);
  if (lockstep_->all_left()) {
    if (!controllers_left_.exchange(true))
      spdlog::info("lock-step: every controller has left: the run ends at tick {}",
                   lockstep_->awaited());
    return;
  }
  const std::vector<std::string> late = lockstep_->overdue(now);
  if (!late.empty()) {
    spdlog::critical(
        "lock-step: tick {} not acknowledged within {:.1f} s by: {}; stopping the run (a run "
        "that went on without them would not be the reproducible one)",
        lockstep_->awaited(), std::chrono::duration<double>(lockstep_->timeout()).count(),
        join(late));
    lockstep_failed_.store(true);
    return;
  }
  if (now >= next_wait_report_ && lockstep_->awaited() == 0) {
    const std::vector<std::string> missing = lockstep_->missing();
    if (!missing.empty() && next_wait_report_ != platform::MonotonicTime{})
      spdlog::info("lock-step: waiting at tick 0 for {}", join(missing));
    next_wait_report_ = now + kWaitReport;
  }
}

void CommandReceiver::run() {
  if (lockstep_) {
    lockstep_->start(platform::MonotonicClock::now());
    spdlog::info(
        "lock-step: waiting for {} to acknowledge each tick (timeout {:.1f} s, {:.1f} s "
        "for tick 0)",
        join(config_.lockstep.controllers),
        std::chrono::duration<double>(config_.lockstep.tick_timeout).count(),
        std::chrono::duration<double>(config_.lockstep.start_timeout).count());
  }
  while (!stop_.load() && !lockstep_failed_.load() && !controllers_left_.load()) {
    waitset_.wait(kWait);
    const auto now = platform::MonotonicClock::now();
    take_commands(now);  // before the acknowledgements that may name them
    take_faults();
    take_acks(now);
    if (lockstep_)
      supervise_lockstep(now);
    rejections_->flush(now);
  }
  rejections_->flush(platform::MonotonicClock::now() + kRejectionSummary);
}

}  // namespace lauv::daemon
