// The recorder in one process: samples written by Writer<T> of three stream
// kinds (reliable sensor, latched, command) all reach the file in order, with
// the CDR encapsulation header and fields where the CDR layout puts them, the
// channels carry the IDL schema, a periodic flush makes samples readable
// before stop(), and stop() closes the file properly.
#include "lauv/recording/dds_recorder.hpp"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <set>
#include <thread>

#include "eventually.hpp"
#include "lauv/dds/endpoint.hpp"
#include "lauv/drivers/topic_catalogue.hpp"
#include "lauv/idl/idl_schema.hpp"
#include "lauv/recording/mcap_reader.hpp"

// Under ThreadSanitizer: Cyclone DDS (Debian's libddsc) is not instrumented,
// so its threads' own synchronisation is invisible to TSan and their buffer
// hand-offs (recvmsg in the receive thread, memcpy in the delivery thread) are
// reported as races between two Cyclone threads. Suppress reports that involve
// libddsc frames; the recorder's own threads and counters stay checked.
extern "C" const char* __tsan_default_suppressions() {
  return "race:libddsc.so\n";
}

namespace lauv::recording {
namespace {

namespace fs = std::filesystem;

dds::DomainConfig test_domain() {
  dds::DomainConfig c;
  c.domain_id = 196;  // own id: parallel tests do not see each other
  return c;
}

using test_support::eventually;
constexpr std::chrono::seconds kTimeout{10};

class DdsRecorderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "lauv_recorder_XXXXXX").string();
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

double double_at(const std::vector<std::uint8_t>& b, std::size_t at) {
  double v = 0;
  std::memcpy(&v, b.data() + at, sizeof v);  // little-endian host, little-endian CDR
  return v;
}
std::uint64_t u64_at(const std::vector<std::uint8_t>& b, std::size_t at) {
  std::uint64_t v = 0;
  std::memcpy(&v, b.data() + at, sizeof v);
  return v;
}

std::vector<RecordedTopic> topics(const std::string& vehicle) {
  std::vector<RecordedTopic> t;
  for (const char* name :
       {drivers::devices::Depth::name, drivers::topic::kClock, drivers::topic::kThrusterCommand}) {
    const dds::TopicSpec* spec = drivers::find_topic(name);
    t.push_back({dds::topic_name(*spec, vehicle), spec});
  }
  return t;
}

TEST_F(DdsRecorderTest, RecordsEveryKindOfStreamAsCdr) {
  dds::Participant p(test_domain());
  const fs::path path = dir_ / "run.mcap";
  const auto list = topics("lauv_1");
  DdsRecorder rec(p, list, path);
  dds::Writer<lauv_msg_DepthSensor> depth(p, "lauv_1/depth", dds::StreamKind::kSensor,
                                          {.reliable_sensors = true});
  dds::Writer<lauv_msg_SimClock> clock(p, drivers::topic::kClock, dds::StreamKind::kLatched);
  dds::Writer<lauv_msg_ThrusterCommand> cmd(p, "lauv_1/thruster/command",
                                            dds::StreamKind::kCommand);
  ASSERT_TRUE(
      eventually([&] { return depth.matched() == 1 && clock.matched() == 1 && cmd.matched() == 1; },
                 kTimeout));

  constexpr int kDepth = 300;
  const std::int64_t before = dds::wall_time_ns();
  for (int i = 0; i < kDepth; ++i) {
    lauv_msg_DepthSensor s{};
    std::strncpy(s.header.vehicle, "lauv_1", sizeof s.header.vehicle - 1);
    s.header.sim_time_ns = i * 10'000'000LL;
    s.pressure = 101325.0 + i;
    s.depth = 0.25 * i;
    ASSERT_TRUE(depth.write(s));
  }
  for (int i = 0; i < 5; ++i) {
    lauv_msg_SimClock c{};
    c.tick = 100 + i;
    ASSERT_TRUE(clock.write(c));
  }
  lauv_msg_ThrusterCommand t{};
  t.command = 0.75;
  ASSERT_TRUE(cmd.write(t));
  ASSERT_TRUE(eventually([&] { return rec.total_recorded() == kDepth + 5 + 1; }, kTimeout))
      << rec.total_recorded();
  EXPECT_TRUE(rec.stop()) << rec.error();
  EXPECT_EQ(rec.recorded("lauv_1/depth"), static_cast<std::uint64_t>(kDepth));
  EXPECT_EQ(rec.recorded("lauvsim/clock"), 5u);
  EXPECT_EQ(rec.recorded("lauv_1/thruster/command"), 1u);
  EXPECT_EQ(rec.write_failures(), 0u);

  const McapReadResult r = read_mcap(path);
  ASSERT_EQ(r.status, McapStatus::kClosed) << r.reason;
  ASSERT_EQ(r.channels.size(), 3u);
  ASSERT_EQ(r.schemas.size(), 3u);
  for (const McapChannelInfo& c : r.channels) {
    EXPECT_EQ(c.message_encoding, "cdr");
    const McapSchemaInfo* s = r.schema(c.schema_id);
    ASSERT_NE(s, nullptr);
    EXPECT_EQ(s->encoding, "omgidl");
    EXPECT_EQ(s->data, idl::schema_text());
  }
  const McapChannelInfo& dc = r.channels[0];
  EXPECT_EQ(dc.topic, "lauv_1/depth");
  EXPECT_EQ(r.schema(dc.schema_id)->name, "lauv::msg::DepthSensor");
  EXPECT_EQ(r.channels[1].topic, "lauvsim/clock");
  EXPECT_EQ(r.schema(r.channels[1].schema_id)->name, "lauv::msg::SimClock");
  EXPECT_EQ(dc.message_count, static_cast<std::uint64_t>(kDepth));

  // DepthSensor in plain CDR (XCDR1, little-endian): after the 4-byte
  // encapsulation header {0x00, 0x01, 0, 0}, offsets from the payload start:
  // vehicle: uint32 length 7 ("lauv_1" + NUL) at 0, chars at 4..10; int64s
  // align to 8: sim_time_ns 16, seq 24, wall_time_ns 32; pressure 40, depth 48.
  std::uint32_t expected_seq = 0;
  for (const McapMessageInfo& m : r.messages) {
    if (m.channel_id != dc.id)
      continue;
    ++expected_seq;
    ASSERT_EQ(m.sequence, expected_seq);
    ASSERT_EQ(m.data.size(), 4u + 56u);
    EXPECT_EQ(m.data[0], 0x00);
    EXPECT_EQ(m.data[1], 0x01);  // CDR_LE
    const std::size_t h = 4;
    EXPECT_EQ(m.data[h], 7u);
    EXPECT_EQ(std::string(reinterpret_cast<const char*>(m.data.data() + h + 4)), "lauv_1");
    const int i = static_cast<int>(expected_seq) - 1;
    EXPECT_EQ(u64_at(m.data, h + 16), static_cast<std::uint64_t>(i) * 10'000'000u);
    EXPECT_EQ(u64_at(m.data, h + 24), expected_seq);  // the Writer's header.seq
    EXPECT_DOUBLE_EQ(double_at(m.data, h + 40), 101325.0 + i);
    EXPECT_DOUBLE_EQ(double_at(m.data, h + 48), 0.25 * i);
    EXPECT_GE(m.publish_time, static_cast<std::uint64_t>(before));
    EXPECT_GE(m.log_time, m.publish_time);
  }
  EXPECT_EQ(expected_seq, static_cast<std::uint32_t>(kDepth));
}

TEST_F(DdsRecorderTest, PeriodicFlushMakesSamplesReadableBeforeStop) {
  dds::Participant p(test_domain());
  const fs::path path = dir_ / "live.mcap";
  const auto list = topics("lauv_2");
  DdsRecorder rec(p, list, path, {.flush_period = std::chrono::milliseconds(50)});
  dds::Writer<lauv_msg_DepthSensor> depth(p, "lauv_2/depth", dds::StreamKind::kSensor);
  ASSERT_TRUE(eventually([&] { return depth.matched() == 1; }, kTimeout));
  for (int i = 0; i < 20; ++i) {
    lauv_msg_DepthSensor s{};
    s.depth = i;
    ASSERT_TRUE(depth.write(s));
  }
  // Without stop(): the file has no summary yet, but its chunks are readable.
  ASSERT_TRUE(eventually(
      [&] { return read_mcap(path, {.keep_messages = false}).message_count == 20; }, kTimeout));
  const McapReadResult live = read_mcap(path, {.keep_messages = false});
  EXPECT_EQ(live.status, McapStatus::kTruncated);
  EXPECT_GE(live.valid_chunks, 1u);
  EXPECT_TRUE(rec.stop());
  EXPECT_EQ(read_mcap(path).status, McapStatus::kClosed);
}

TEST_F(DdsRecorderTest, BadTopicListIsAClearError) {
  dds::Participant p(test_domain());
  std::vector<RecordedTopic> none{{"lauv_1/imu", nullptr}};
  EXPECT_THROW(DdsRecorder(p, none, dir_ / "x.mcap"), std::invalid_argument);
  const dds::TopicSpec* imu = drivers::find_topic(drivers::devices::Imu::name);
  std::vector<RecordedTopic> twice{{"lauv_1/imu", imu}, {"lauv_1/imu", imu}};
  EXPECT_THROW(DdsRecorder(p, twice, dir_ / "y.mcap"), std::invalid_argument);
  std::vector<RecordedTopic> ok{{"lauv_1/imu", imu}};
  EXPECT_THROW(DdsRecorder(p, ok, dir_ / "no" / "dir" / "z.mcap"), McapError);
}

TEST(CatalogueTopics, EveryVehicleTopicPerVehicleAndDaemonTopicsOnce) {
  const std::vector<std::string> vehicles{"lauv_1", "lauv_2"};
  const auto list = catalogue_topics(drivers::topic_catalogue(), vehicles);
  // Each per-vehicle entry of the catalogue once per vehicle, each daemon-wide
  // one once (topic_catalogue.hpp).
  std::size_t per_vehicle = 0, daemon_wide = 0;
  for (const dds::TopicSpec& s : drivers::topic_catalogue())
    (s.per_vehicle ? per_vehicle : daemon_wide) += 1;
  EXPECT_GE(per_vehicle, 11u);
  EXPECT_EQ(list.size(), per_vehicle * 2 + daemon_wide);
  std::set<std::string> names;
  for (const RecordedTopic& t : list) {
    ASSERT_NE(t.spec, nullptr);
    EXPECT_TRUE(names.insert(t.name).second) << t.name;
  }
  EXPECT_EQ(names.count("lauv_2/thruster/command"), 1u);
  EXPECT_EQ(names.count("lauv_1/imu"), 1u);
  EXPECT_EQ(names.count("lauvsim/clock"), 1u);
  EXPECT_EQ(names.count("lauv_1/lauvsim/clock"), 0u);
}

}  // namespace
}  // namespace lauv::recording
