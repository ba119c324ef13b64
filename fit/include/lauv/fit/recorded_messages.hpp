// The lauvsim message fields the fits need, decoded from recorded CDR
// (cdr_reader.hpp) in the member order of idl/lauv/msg/*.idl: the Header
// every type starts with, the Imu and the SimClock. Decoding the header of
// any lauvsim type reads only its first members, so it serves every topic.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>

namespace lauv::fit {

/// lauv::msg::Header (header.idl).
struct RecordedHeader {
  std::string vehicle;            // string<31>
  std::int64_t sim_time_ns = 0;   // the measurement's time
  std::uint64_t seq = 0;          // per writer from 1: a gap is a loss
  std::int64_t wall_time_ns = 0;  // CLOCK_REALTIME when written
};

/// lauv::msg::Imu (sensors.idl).
struct RecordedImu {
  RecordedHeader header;
  std::array<double, 3> angular_velocity{}, specific_force{}, attitude{};
  double heading = 0.0;
};

/// lauv::msg::RunModeKind (simulation.idl), in its declaration order.
enum class RecordedRunMode : std::int32_t { kRealtime = 0, kFast = 1, kLockstep = 2 };

/// lauv::msg::SimClock (simulation.idl).
struct RecordedClock {
  RecordedHeader header;
  std::int64_t tick = 0, period_ns = 0;
  RecordedRunMode mode = RecordedRunMode::kRealtime;
};

/// Each throws CdrError (truncated bytes, a bad encapsulation, a string
/// over its bound, an unknown run mode).
RecordedHeader decode_header(std::span<const std::uint8_t> cdr);
RecordedImu decode_imu(std::span<const std::uint8_t> cdr);
RecordedClock decode_clock(std::span<const std::uint8_t> cdr);

const char* to_string(RecordedRunMode m) noexcept;

}  // namespace lauv::fit
