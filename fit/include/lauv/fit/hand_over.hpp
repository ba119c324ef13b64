// When a recorded sample was handed over (left the simulated device), in
// the time base of its measurement stamp, so that latency = hand-over −
// header.sim_time_ns.
//
// A simulator recording has the sim clock (lauvsim/clock). Every sample and
// every clock sample is written by the daemon's one publisher thread, which
// stamps header.wall_time_ns as it writes, so the wall stamps order them
// all. At tick k's mark the publisher writes every sample whose release time
// is ≤ t_k and then the clock sample of tick k (daemon/src/sample_publisher.cpp).
// So a sample belongs to the first clock sample k with W_k ≥ w (its own wall
// stamp w), and:
// - fast and lock-step (the clock's mode says so): samples leave only at the
//   marks and sim time does not move between them, so the hand-over is t_k.
//   It is exact for latencies of whole clock periods; otherwise t_k is the
//   first mark at or after the release, an upper bound within one clock
//   period (resolution_ns). Samples of an interval whose clock sample is not
//   in the recording (a gap in the clock's ticks) cannot be placed and are
//   left out (unresolved), as are those before the first clock sample.
// - realtime: samples are written at their wall due time between marks, so
//   the hand-over is t_k − (W_k − w), not earlier than the previous clock's
//   t_{k−1} (sim and wall run at the same rate there).
// Samples written after the last clock sample are left out (after_last_clock).
//
// A recording without the sim clock is one of real drivers, whose
// sim_time_ns is the measurement on CLOCK_REALTIME: the hand-over is the
// header's wall_time_ns.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "lauv/fit/recorded_messages.hpp"

namespace lauv::fit {

enum class HandOverBasis {
  kWallClock,     // no sim clock: wall_time_ns
  kInterpolated,  // realtime sim: between the marks by the wall clock
  kAtMarks,       // fast or lock-step sim: the mark's sim time
};
const char* to_string(HandOverBasis b) noexcept;

class HandOverClock {
 public:
  /// From the recording's clock samples (any order); none: kWallClock.
  explicit HandOverClock(std::vector<RecordedClock> clocks);

  HandOverBasis basis() const noexcept { return basis_; }
  /// The run mode the clock samples carry (the last one's); kRealtime without clock.
  RecordedRunMode mode() const noexcept { return mode_; }
  /// Ticks between consecutive clock samples (the most common difference).
  std::int64_t clock_stride_ticks() const noexcept { return stride_ticks_; }
  std::int64_t loop_period_ns() const noexcept { return period_ns_; }
  /// kAtMarks: one clock period (stride × loop period); else 0.
  std::int64_t resolution_ns() const noexcept;
  /// Clock samples missing in the recording (gaps in the ticks, beyond the stride).
  std::int64_t lost_clocks() const noexcept { return lost_clocks_; }
  std::size_t clock_count() const noexcept { return clocks_.size(); }

  enum class Placement { kPlaced, kAfterLastClock, kUnresolved };
  struct HandOver {
    Placement placement = Placement::kPlaced;
    std::int64_t ns = 0;  // when placed
  };
  HandOver hand_over(const RecordedHeader& h) const noexcept;

 private:
  std::vector<RecordedClock> clocks_;  // by wall stamp
  HandOverBasis basis_ = HandOverBasis::kWallClock;
  RecordedRunMode mode_ = RecordedRunMode::kRealtime;
  std::int64_t stride_ticks_ = 1, period_ns_ = 0, lost_clocks_ = 0;
};

}  // namespace lauv::fit
