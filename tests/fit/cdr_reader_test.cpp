// The CDR reader against bytes built here by hand from the encoding rules
// (XTypes 1.3 §7.4: XCDR1 aligns a primitive to its size, XCDR2 to at most 4,
// from the byte after the 4-byte encapsulation header), not by a writer of
// ours or Cyclone's: a Header {string<31> vehicle; int64 sim_time_ns; uint64
// seq; int64 wall_time_ns} with vehicle "lauv_1", then the Imu's doubles.
#include "lauv/fit/cdr_reader.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <vector>

#include "lauv/fit/recorded_messages.hpp"

namespace lauv::fit {
namespace {

using Bytes = std::vector<std::uint8_t>;

void put(Bytes& b, std::uint64_t v, int size, bool big) {
  for (int i = 0; i < size; ++i) {
    const int shift = 8 * (big ? size - 1 - i : i);
    b.push_back(static_cast<std::uint8_t>(v >> shift));
  }
}
void pad_to(Bytes& b, std::size_t alignment) {
  while ((b.size() - 4) % alignment != 0)
    b.push_back(0);
}

/// The header of "lauv_1", sim 123456789 ns, seq 42, wall 1.7e18 ns.
Bytes header_bytes(std::uint8_t id, bool big, bool xcdr2) {
  Bytes b{0x00, id, 0x00, 0x00};
  put(b, 7, 4, big);  // length with the NUL
  for (char c : std::string("lauv_1"))
    b.push_back(static_cast<std::uint8_t>(c));
  b.push_back(0);
  const std::size_t eight = xcdr2 ? 4 : 8;
  pad_to(b, eight);
  put(b, 123456789, 8, big);
  put(b, 42, 8, big);
  put(b, 1'700'000'000'123'456'789ULL, 8, big);
  return b;
}

TEST(CdrReader, HeaderInEveryEncodingItReads) {
  struct Case {
    std::uint8_t id;
    bool big, xcdr2;
    std::size_t size;  // 4 + 4 + 7 + pad + 24
  };
  for (const Case c : {Case{0x01, false, false, 4 + 16 + 24}, Case{0x00, true, false, 4 + 16 + 24},
                       Case{0x07, false, true, 4 + 12 + 24}, Case{0x06, true, true, 4 + 12 + 24}}) {
    const Bytes b = header_bytes(c.id, c.big, c.xcdr2);
    ASSERT_EQ(b.size(), c.size) << "the hand layout itself";
    const RecordedHeader h = decode_header(b);
    EXPECT_EQ(h.vehicle, "lauv_1") << int(c.id);
    EXPECT_EQ(h.sim_time_ns, 123456789) << int(c.id);
    EXPECT_EQ(h.seq, 42u) << int(c.id);
    EXPECT_EQ(h.wall_time_ns, 1'700'000'000'123'456'789LL) << int(c.id);
    CdrReader r(b);
    EXPECT_EQ(r.big_endian(), c.big);
    EXPECT_EQ(r.xcdr2(), c.xcdr2);
  }
}

TEST(CdrReader, ImuFieldsFollowTheHeader) {
  Bytes b = header_bytes(0x01, false, false);  // 40 bytes of body: doubles aligned already
  const double values[10] = {0.1, -0.2, 0.3, 1.5, -2.5, -9.81, 0.01, 0.02, 3.0, 6.0};
  for (double v : values)
    put(b, std::bit_cast<std::uint64_t>(v), 8, false);
  const RecordedImu m = decode_imu(b);
  EXPECT_EQ(m.header.seq, 42u);
  EXPECT_EQ(m.angular_velocity[0], 0.1);
  EXPECT_EQ(m.angular_velocity[2], 0.3);
  EXPECT_EQ(m.specific_force[1], -2.5);
  EXPECT_EQ(m.specific_force[2], -9.81);
  EXPECT_EQ(m.attitude[2], 3.0);
  EXPECT_EQ(m.heading, 6.0);
}

TEST(CdrReader, SimClockWithItsModeInXcdr2BigEndian) {
  Bytes b = header_bytes(0x06, true, true);
  put(b, 1234, 8, true);        // tick
  put(b, 10'000'000, 8, true);  // period_ns
  put(b, 2, 4, true);           // RUN_LOCKSTEP
  const RecordedClock c = decode_clock(b);
  EXPECT_EQ(c.tick, 1234);
  EXPECT_EQ(c.period_ns, 10'000'000);
  EXPECT_EQ(c.mode, RecordedRunMode::kLockstep);
  b.back() = 7;
  EXPECT_THROW(decode_clock(b), CdrError);
}

TEST(CdrReader, BadBytesAreClearErrors) {
  const Bytes good = header_bytes(0x01, false, false);
  try {
    decode_header(Bytes(good.begin(), good.end() - 3));
    FAIL() << "a cut sample decoded";
  } catch (const CdrError& e) {
    EXPECT_NE(std::string(e.what()).find("truncated at header.wall_time_ns"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(decode_header(Bytes{0x00, 0x01}), CdrError);
  Bytes mutable_type = good;
  mutable_type[1] = 0x03;  // PL_CDR_LE
  try {
    decode_header(mutable_type);
    FAIL() << "a parameter-list encoding decoded";
  } catch (const CdrError& e) {
    EXPECT_NE(std::string(e.what()).find("encapsulation 0x0003"), std::string::npos) << e.what();
  }
  Bytes long_name{0x00, 0x01, 0x00, 0x00};
  put(long_name, 33, 4, false);  // 32 characters: over string<31>
  long_name.resize(long_name.size() + 33, 'a');
  EXPECT_THROW(decode_header(long_name), CdrError);
  Bytes unterminated = good;
  unterminated[4 + 4 + 6] = 'x';  // the NUL of "lauv_1"
  EXPECT_THROW(decode_header(unterminated), CdrError);
}

}  // namespace
}  // namespace lauv::fit
