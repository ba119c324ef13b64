#include "lauv/fit/recorded_messages.hpp"

#include "lauv/fit/cdr_reader.hpp"

namespace lauv::fit {

namespace {

RecordedHeader read_header(CdrReader& r) {
  RecordedHeader h;
  h.vehicle = r.read_string("header.vehicle", 31);
  h.sim_time_ns = r.read_i64("header.sim_time_ns");
  h.seq = r.read_u64("header.seq");
  h.wall_time_ns = r.read_i64("header.wall_time_ns");
  return h;
}

void read_vector(CdrReader& r, std::array<double, 3>& v, const char* what) {
  for (double& x : v)
    x = r.read_f64(what);
}

}  // namespace

RecordedHeader decode_header(std::span<const std::uint8_t> cdr) {
  CdrReader r(cdr);
  return read_header(r);
}

RecordedImu decode_imu(std::span<const std::uint8_t> cdr) {
  CdrReader r(cdr);
  RecordedImu m;
  m.header = read_header(r);
  read_vector(r, m.angular_velocity, "angular_velocity");
  read_vector(r, m.specific_force, "specific_force");
  read_vector(r, m.attitude, "attitude");
  m.heading = r.read_f64("heading");
  return m;
}

RecordedClock decode_clock(std::span<const std::uint8_t> cdr) {
  CdrReader r(cdr);
  RecordedClock m;
  m.header = read_header(r);
  m.tick = r.read_i64("tick");
  m.period_ns = r.read_i64("period_ns");
  const std::int32_t mode = r.read_i32("mode");  // an enum is 32 bits in XCDR1 and XCDR2
  if (mode < 0 || mode > 2)
    throw CdrError("CDR: SimClock.mode " + std::to_string(mode) + " is not a RunModeKind");
  m.mode = static_cast<RecordedRunMode>(mode);
  return m;
}

const char* to_string(RecordedRunMode m) noexcept {
  switch (m) {
    case RecordedRunMode::kRealtime:
      return "realtime";
    case RecordedRunMode::kFast:
      return "fast";
    case RecordedRunMode::kLockstep:
      return "lockstep";
  }
  return "?";
}

}  // namespace lauv::fit
