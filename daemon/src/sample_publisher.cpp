#include "lauv/daemon/sample_publisher.hpp"

#include <time.h>

#include <algorithm>

#include "lauv/dds/topics.hpp"

namespace lauv::daemon {
namespace {

using drivers::OutgoingSample;
using drivers::StreamId;

constexpr auto kIdlePoll = std::chrono::microseconds(200);

void sleep_until(platform::MonotonicTime t) {
  const std::int64_t ns = t.time_since_epoch().count();
  timespec ts{static_cast<time_t>(ns / 1'000'000'000), static_cast<long>(ns % 1'000'000'000)};
  clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr);
}

}  // namespace

struct SamplePublisher::VehicleWriters {
  VehicleWriters(const dds::Participant& p, const std::string& v, const dds::QosOptions& q)
      : imu(p, dds::vehicle_topic(v, dds::topic::kImu), dds::StreamKind::kSensor, q),
        depth(p, dds::vehicle_topic(v, dds::topic::kDepth), dds::StreamKind::kSensor, q),
        gps(p, dds::vehicle_topic(v, dds::topic::kGps), dds::StreamKind::kSensor, q),
        lbl(p, dds::vehicle_topic(v, dds::topic::kLbl), dds::StreamKind::kSensor, q),
        dvl(p, dds::vehicle_topic(v, dds::topic::kDvl), dds::StreamKind::kSensor, q),
        altimeter(p, dds::vehicle_topic(v, dds::topic::kAltimeter), dds::StreamKind::kSensor, q),
        thruster(p, dds::vehicle_topic(v, dds::topic::kThrusterState), dds::StreamKind::kSensor, q),
        fins(p, dds::vehicle_topic(v, dds::topic::kFinState), dds::StreamKind::kSensor, q),
        truth(p, dds::vehicle_topic(v, dds::topic::kGroundTruth), dds::StreamKind::kSensor, q) {}
  dds::Writer<lauv_msg_Imu> imu;
  dds::Writer<lauv_msg_DepthSensor> depth;
  dds::Writer<lauv_msg_Gps> gps;
  dds::Writer<lauv_msg_LblRange> lbl;
  dds::Writer<lauv_msg_Dvl> dvl;
  dds::Writer<lauv_msg_Altimeter> altimeter;
  dds::Writer<lauv_msg_ThrusterState> thruster;
  dds::Writer<lauv_msg_FinState> fins;
  dds::Writer<lauv_msg_GroundTruth> truth;
};

SamplePublisher::SamplePublisher(const dds::Participant& participant, const DaemonConfig& config,
                                 platform::SpscQueue<OutgoingSample>& queue,
                                 const CommandCounters* counters)
    : config_(config),
      queue_(queue),
      counters_(counters),
      clock_(participant, dds::topic::kClock, dds::StreamKind::kLatched),
      clock_ticks_(ticks_per_sample(config.dds.clock_rate_hz, config.loop.period)),
      paced_(config.mode == RunMode::kRealtime) {
  // Lock-step runs are reproducible only if no sample is lost: reliable.
  const dds::QosOptions qos{.reliable_sensors = config.mode == RunMode::kLockstep};
  for (const VehicleConfig& v : config.vehicles)
    writers_.push_back(std::make_unique<VehicleWriters>(participant, v.name, qos));
  heap_.reserve(4096);
}

SamplePublisher::~SamplePublisher() = default;

namespace {
bool later(const auto& a, const auto& b) {
  return a.sample.release_ns != b.sample.release_ns ? a.sample.release_ns > b.sample.release_ns
                                                    : a.order > b.order;
}
}  // namespace

std::int64_t SamplePublisher::next_release() const {
  return heap_.empty() ? INT64_MAX : heap_.front().sample.release_ns;
}

void SamplePublisher::release_until(std::int64_t sim_ns) {
  while (!heap_.empty() && heap_.front().sample.release_ns <= sim_ns) {
    std::pop_heap(heap_.begin(), heap_.end(),
                  [](const Pending& a, const Pending& b) { return later(a, b); });
    write(heap_.back().sample);
    heap_.pop_back();
  }
}

void SamplePublisher::write(OutgoingSample& s) {
  if (s.vehicle < 0 || static_cast<std::size_t>(s.vehicle) >= writers_.size())
    return;
  VehicleWriters& w = *writers_[static_cast<std::size_t>(s.vehicle)];
  const CommandCounters& c = counters_[s.vehicle];
  bool ok = true;
  switch (s.stream) {
    case StreamId::kImu:
      ok = w.imu.write(s.msg.imu);
      break;
    case StreamId::kDepth:
      ok = w.depth.write(s.msg.depth);
      break;
    case StreamId::kGps:
      ok = w.gps.write(s.msg.gps);
      break;
    case StreamId::kLbl:
      ok = w.lbl.write(s.msg.lbl);
      break;
    case StreamId::kDvl:
      ok = w.dvl.write(s.msg.dvl);
      break;
    case StreamId::kAltimeter:
      ok = w.altimeter.write(s.msg.altimeter);
      break;
    case StreamId::kThrusterState:
      s.msg.thruster.accepted = c.thruster_accepted.load(std::memory_order_relaxed);
      s.msg.thruster.rejected = c.thruster_rejected.load(std::memory_order_relaxed);
      ok = w.thruster.write(s.msg.thruster);
      break;
    case StreamId::kFinState:
      s.msg.fins.accepted = c.fin_accepted.load(std::memory_order_relaxed);
      s.msg.fins.rejected = c.fin_rejected.load(std::memory_order_relaxed);
      ok = w.fins.write(s.msg.fins);
      break;
    case StreamId::kGroundTruth:
      ok = w.truth.write(s.msg.truth);
      break;
    case StreamId::kClock:
      return;
  }
  ++stats_.written[static_cast<std::size_t>(s.stream)];
  stats_.write_errors += ok ? 0 : 1;
}

void SamplePublisher::on_clock_mark(const OutgoingSample& mark, platform::MonotonicTime now) {
  horizon_ns_ = mark.release_ns;
  horizon_wall_ = now;
  release_until(horizon_ns_);  // everything due by this tick, before its clock
  lauv_msg_SimClock clock = mark.msg.clock;
  if (config_.mode == RunMode::kLockstep || clock.tick % clock_ticks_ == 0) {
    const bool ok = clock_.write(clock);
    ++stats_.written[static_cast<std::size_t>(StreamId::kClock)];
    stats_.write_errors += ok ? 0 : 1;
  }
  last_clock_tick_.store(clock.tick, std::memory_order_release);
}

void SamplePublisher::run(const std::atomic<bool>& finished,
                          const std::atomic<std::uint64_t>& marks) {
  const platform::Duration period = config_.loop.period;
  OutgoingSample s;
  for (;;) {
    const std::uint64_t seen = marks.load(std::memory_order_acquire);
    const bool done = finished.load(std::memory_order_acquire);
    bool any = false;
    while (queue_.try_pop(s)) {
      any = true;
      if (s.stream == StreamId::kClock) {
        on_clock_mark(s, platform::MonotonicClock::now());
        continue;
      }
      heap_.push_back({s, order_++});
      std::push_heap(heap_.begin(), heap_.end(),
                     [](const Pending& a, const Pending& b) { return later(a, b); });
      stats_.max_backlog =
          std::max<std::int64_t>(stats_.max_backlog, static_cast<std::int64_t>(heap_.size()));
    }
    if (done && !any) {
      release_until(INT64_MAX);  // the run is over: what is left goes out now
      return;
    }
    if (any)
      continue;
    if (!paced_) {
      // Fast and lock-step: samples leave at the marks only; sleep until the
      // loop pushes the next one (or finishes: the daemon wakes us then).
      marks.wait(seen, std::memory_order_acquire);
      continue;
    }
    // Realtime: release by the wall clock, at the mark's wall time plus the
    // sample's offset from the mark, and otherwise sleep until the next mark
    // is due; a late mark is polled for.
    const auto now = platform::MonotonicClock::now();
    auto wake = now + kIdlePoll;
    if (horizon_ns_ >= 0) {
      release_until(horizon_ns_ + (now - horizon_wall_).count());
      const auto next_mark = horizon_wall_ + period + kIdlePoll;
      if (next_mark > wake)
        wake = next_mark;
      if (!heap_.empty()) {
        const auto due = horizon_wall_ + platform::Duration{next_release() - horizon_ns_};
        wake = std::min(wake, std::max(due, now));
      }
    }
    sleep_until(wake);
  }
}

}  // namespace lauv::daemon
