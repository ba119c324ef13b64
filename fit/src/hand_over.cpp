#include "lauv/fit/hand_over.hpp"

#include <algorithm>
#include <map>

namespace lauv::fit {

const char* to_string(HandOverBasis b) noexcept {
  switch (b) {
    case HandOverBasis::kWallClock:
      return "wall clock (no sim clock in the recording)";
    case HandOverBasis::kInterpolated:
      return "realtime sim, interpolated between clock marks";
    case HandOverBasis::kAtMarks:
      return "fast/lock-step sim, at the clock marks";
  }
  return "?";
}

HandOverClock::HandOverClock(std::vector<RecordedClock> clocks) : clocks_(std::move(clocks)) {
  if (clocks_.empty())
    return;
  std::stable_sort(clocks_.begin(), clocks_.end(), [](const auto& a, const auto& b) {
    return a.header.wall_time_ns < b.header.wall_time_ns;
  });
  mode_ = clocks_.back().mode;
  period_ns_ = clocks_.back().period_ns;
  basis_ =
      mode_ == RecordedRunMode::kRealtime ? HandOverBasis::kInterpolated : HandOverBasis::kAtMarks;
  std::map<std::int64_t, std::int64_t> strides;
  for (std::size_t i = 1; i < clocks_.size(); ++i)
    ++strides[clocks_[i].tick - clocks_[i - 1].tick];
  if (!strides.empty()) {
    stride_ticks_ = std::max_element(strides.begin(), strides.end(), [](auto& a, auto& b) {
                      return a.second < b.second;
                    })->first;
    if (stride_ticks_ <= 0)
      stride_ticks_ = 1;
    for (const auto& [d, n] : strides)
      if (d > stride_ticks_)
        lost_clocks_ += n * (d / stride_ticks_ - 1);
  }
}

std::int64_t HandOverClock::resolution_ns() const noexcept {
  return basis_ == HandOverBasis::kAtMarks ? stride_ticks_ * period_ns_ : 0;
}

HandOverClock::HandOver HandOverClock::hand_over(const RecordedHeader& h) const noexcept {
  if (basis_ == HandOverBasis::kWallClock)
    return {Placement::kPlaced, h.wall_time_ns};
  const auto it = std::lower_bound(
      clocks_.begin(), clocks_.end(), h.wall_time_ns,
      [](const RecordedClock& c, std::int64_t w) { return c.header.wall_time_ns < w; });
  if (it == clocks_.end())
    return {Placement::kAfterLastClock, 0};
  const std::int64_t t_k = it->header.sim_time_ns;
  const RecordedClock* previous = it == clocks_.begin() ? nullptr : &*(it - 1);
  if (basis_ == HandOverBasis::kAtMarks) {
    // The interval (previous, this] must be one stride: else the mark that
    // wrote the sample may be a lost clock sample's.
    if (previous == nullptr || it->tick - previous->tick != stride_ticks_)
      return {Placement::kUnresolved, 0};
    return {Placement::kPlaced, t_k};
  }
  std::int64_t t = t_k - (it->header.wall_time_ns - h.wall_time_ns);
  if (previous != nullptr)
    t = std::max(t, previous->header.sim_time_ns);
  return {Placement::kPlaced, t};
}

}  // namespace lauv::fit
