// The MCAP writer against our tolerant reader and against the spec's byte
// layout: a round trip keeps every message (bytes, sequence, times, channel),
// chunks close where the size threshold says, a flipped byte fails the chunk
// CRC, a file cut anywhere reads up to its last complete chunk, a child killed
// with SIGKILL leaves every flushed message readable, and a full disk is a
// counted failure, never a crash.
#include "lauv/recording/mcap_writer.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "lauv/recording/mcap_reader.hpp"

namespace lauv::recording {
namespace {

namespace fs = std::filesystem;

class McapFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "lauv_mcap_XXXXXX").string();
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

std::vector<std::uint8_t> file_bytes(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

void write_bytes(const fs::path& p, const std::vector<std::uint8_t>& b, std::size_t n) {
  std::ofstream f(p, std::ios::binary | std::ios::trunc);
  f.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(n));
}

std::uint64_t le64(const std::vector<std::uint8_t>& b, std::size_t at) {
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i)
    v |= static_cast<std::uint64_t>(b[at + static_cast<std::size_t>(i)]) << (8 * i);
  return v;
}

/// 20 payload bytes that name the message: "msg-<channel>-<i>" padded with '.'.
std::vector<std::uint8_t> payload(int channel, int i) {
  std::string s = "msg-" + std::to_string(channel) + "-" + std::to_string(i);
  s.resize(20, '.');
  return {s.begin(), s.end()};
}

constexpr std::uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};

// 23 messages of 20 bytes in 2 channels, chunk threshold 256 bytes. A Message
// record is 9 (opcode, length) + 22 (fixed fields) + 20 = 51 bytes, so a chunk
// takes 5 of them (255 bytes) and 23 messages make ceil(23 / 5) = 5 chunks.
struct Written {
  std::vector<std::uint16_t> channel;
  std::vector<std::uint32_t> sequence;
  std::vector<std::vector<std::uint8_t>> data;
};

Written write_sample_file(const fs::path& path, int count = 23) {
  McapWriter w(path, "lauvsim-test", "lauvsim tests", {.chunk_size = 256});
  const std::uint16_t s1 = w.add_schema("lauv::msg::Imu", "omgidl", "struct Imu { double x; };");
  const std::uint16_t s2 = w.add_schema("lauv::msg::Gps", "omgidl", "struct Gps { double y; };");
  const std::uint16_t c1 = w.add_channel(s1, "lauv_1/imu", "cdr", {{"dds_qos", "sensor"}});
  const std::uint16_t c2 = w.add_channel(s2, "lauv_1/gps", "cdr");
  Written out;
  std::uint32_t seq[3] = {0, 0, 0};
  for (int i = 0; i < count; ++i) {
    const std::uint16_t ch = (i % 3 == 2) ? c2 : c1;
    out.channel.push_back(ch);
    out.sequence.push_back(++seq[ch]);
    out.data.push_back(payload(ch, i));
    EXPECT_TRUE(w.write_message(ch, out.sequence.back(), 1000 + static_cast<std::uint64_t>(i),
                                500 + static_cast<std::uint64_t>(i), out.data.back()));
  }
  EXPECT_TRUE(w.close());
  EXPECT_FALSE(w.failed()) << w.error();
  return out;
}

TEST_F(McapFileTest, RoundTripKeepsEveryMessage) {
  const fs::path path = dir_ / "a.mcap";
  const Written in = write_sample_file(path);
  const McapReadResult r = read_mcap(path);
  EXPECT_EQ(r.status, McapStatus::kClosed) << r.reason;
  EXPECT_EQ(r.profile, "lauvsim-test");
  EXPECT_EQ(r.library, "lauvsim tests");
  ASSERT_EQ(r.schemas.size(), 2u);
  EXPECT_EQ(r.schemas[0].name, "lauv::msg::Imu");
  EXPECT_EQ(r.schemas[0].encoding, "omgidl");
  EXPECT_EQ(r.schemas[1].data, "struct Gps { double y; };");
  ASSERT_EQ(r.channels.size(), 2u);
  EXPECT_EQ(r.channels[0].topic, "lauv_1/imu");
  EXPECT_EQ(r.channels[0].message_encoding, "cdr");
  EXPECT_EQ(r.channels[0].metadata.at("dds_qos"), "sensor");
  EXPECT_EQ(r.channels[1].schema_id, r.schemas[1].id);
  // i % 3 == 2 goes to the second channel: 7 of 23 (i = 2, 5, ..., 20).
  EXPECT_EQ(r.channels[0].message_count, 16u);
  EXPECT_EQ(r.channels[1].message_count, 7u);
  EXPECT_EQ(r.valid_chunks, 5u);
  EXPECT_EQ(r.first_log_time, 1000u);
  EXPECT_EQ(r.last_log_time, 1022u);
  ASSERT_EQ(r.messages.size(), in.data.size());
  for (std::size_t i = 0; i < in.data.size(); ++i) {
    EXPECT_EQ(r.messages[i].channel_id, in.channel[i]) << i;
    EXPECT_EQ(r.messages[i].sequence, in.sequence[i]) << i;
    EXPECT_EQ(r.messages[i].data, in.data[i]) << i;
    EXPECT_EQ(r.messages[i].log_time, 1000 + i);
    EXPECT_EQ(r.messages[i].publish_time, 500 + i);
    EXPECT_EQ(r.messages[i].chunk, i / 5) << i;
  }
}

TEST_F(McapFileTest, FileStartsAndEndsAsTheSpecSays) {
  const fs::path path = dir_ / "layout.mcap";
  write_sample_file(path);
  const std::vector<std::uint8_t> b = file_bytes(path);
  ASSERT_GT(b.size(), 8u + 9u + 29u + 8u);
  EXPECT_EQ(std::memcmp(b.data(), kMagic, 8), 0);
  EXPECT_EQ(b[8], 0x01);  // Header
  // Header content: "lauvsim-test" (4 + 12 bytes) + "lauvsim tests" (4 + 13 bytes).
  EXPECT_EQ(le64(b, 9), 4u + 12 + 4 + 13);
  EXPECT_EQ(b[17 + 33], 0x03);  // the first Schema right after the Header
  EXPECT_EQ(std::memcmp(b.data() + b.size() - 8, kMagic, 8), 0);
  // Footer: opcode 2, length 20, summary_start, summary_offset_start, crc.
  const std::size_t footer = b.size() - 8 - 29;
  EXPECT_EQ(b[footer], 0x02);
  EXPECT_EQ(le64(b, footer + 1), 20u);
  const std::uint64_t summary_start = le64(b, footer + 9);
  const std::uint64_t summary_offset_start = le64(b, footer + 17);
  ASSERT_LT(summary_start, summary_offset_start);
  ASSERT_LT(summary_offset_start, footer);
  // DataEnd (opcode 0x0F, 4-byte content) sits right before the summary.
  EXPECT_EQ(b[summary_start - 13], 0x0F);
  EXPECT_EQ(le64(b, summary_start - 12), 4u);
  EXPECT_EQ(b[summary_start], 0x03);  // summary opens with the Schemas
  EXPECT_EQ(b[summary_offset_start], 0x0E);
}

TEST_F(McapFileTest, FlippedByteFailsTheChunkCrc) {
  const fs::path path = dir_ / "crc.mcap";
  const Written in = write_sample_file(path);
  std::vector<std::uint8_t> b = file_bytes(path);
  // Message 7 (in the second chunk) carries "msg-1-7...": damage its payload.
  const std::string needle = "msg-1-7.";
  auto it = std::search(b.begin(), b.end(), needle.begin(), needle.end());
  ASSERT_NE(it, b.end());
  *(it + 4) ^= 0x40;
  write_bytes(path, b, b.size());
  const McapReadResult r = read_mcap(path);
  EXPECT_EQ(r.status, McapStatus::kCorrupt);
  EXPECT_NE(r.reason.find("CRC"), std::string::npos) << r.reason;
  EXPECT_EQ(r.valid_chunks, 1u);
  ASSERT_EQ(r.messages.size(), 5u);  // only the first chunk counts
  EXPECT_EQ(r.messages[4].data, in.data[4]);
}

TEST_F(McapFileTest, FileCutAnywhereReadsUpToItsLastCompleteChunk) {
  const fs::path full = dir_ / "full.mcap";
  write_sample_file(full);
  const std::vector<std::uint8_t> b = file_bytes(full);
  const McapReadResult whole = read_mcap(full);
  ASSERT_EQ(whole.status, McapStatus::kClosed);
  const fs::path cut = dir_ / "cut.mcap";
  std::uint64_t last_count = 0;
  // From just after the Header (8 + 9 + 33 bytes) to one byte short of the end.
  for (std::size_t n = 50; n < b.size(); ++n) {
    write_bytes(cut, b, n);
    const McapReadResult r = read_mcap(cut, {.keep_messages = false});
    ASSERT_NE(r.status, McapStatus::kClosed) << n;
    ASSERT_EQ(r.status, McapStatus::kTruncated) << n << ": " << r.reason;
    ASSERT_LE(r.valid_bytes, n);
    ASSERT_GE(r.message_count, last_count) << n;  // never less for a longer file
    ASSERT_EQ(r.message_count % 5 == 0 || r.message_count == 23, true) << n;  // whole chunks
    last_count = r.message_count;
  }
  EXPECT_EQ(last_count, 23u);  // the cut summary still leaves all data readable
}

TEST_F(McapFileTest, KilledWriterLeavesEveryFlushedMessage) {
  const fs::path path = dir_ / "killed.mcap";
  int ready[2];
  ASSERT_EQ(pipe(ready), 0);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    close(ready[0]);
    // 3 flushes of 40 messages each, then 10 more that stay in the open chunk.
    McapWriter w(path, "", "killed child", {.chunk_size = 1 << 20});
    const std::uint16_t s = w.add_schema("lauv::msg::Imu", "omgidl", "struct Imu {};");
    const std::uint16_t c = w.add_channel(s, "lauv_1/imu", "cdr");
    std::uint32_t seq = 0;
    bool ok = true;
    for (int f = 0; f < 3; ++f) {
      for (int i = 0; i < 40; ++i) {
        ++seq;
        ok = w.write_message(c, seq, seq, seq, payload(c, static_cast<int>(seq))) && ok;
      }
      ok = w.flush() && ok;
    }
    for (int i = 0; i < 10; ++i) {
      ++seq;
      w.write_message(c, seq, seq, seq, payload(c, static_cast<int>(seq)));
    }
    const char status = ok ? 'y' : 'n';
    if (write(ready[1], &status, 1) != 1)
      _exit(3);
    for (;;)
      pause();  // killed here, destructor never runs
  }
  close(ready[1]);
  char status = 0;
  ASSERT_EQ(read(ready[0], &status, 1), 1);
  close(ready[0]);
  EXPECT_EQ(status, 'y');
  ASSERT_EQ(kill(child, SIGKILL), 0);
  int wstatus = 0;
  ASSERT_EQ(waitpid(child, &wstatus, 0), child);
  ASSERT_TRUE(WIFSIGNALED(wstatus));

  const McapReadResult r = read_mcap(path);
  EXPECT_EQ(r.status, McapStatus::kTruncated);
  EXPECT_EQ(r.valid_chunks, 3u);
  ASSERT_EQ(r.channels.size(), 1u);
  EXPECT_EQ(r.channels[0].topic, "lauv_1/imu");
  ASSERT_EQ(r.messages.size(), 120u);
  for (std::size_t i = 0; i < r.messages.size(); ++i) {
    EXPECT_EQ(r.messages[i].sequence, i + 1);
    EXPECT_EQ(r.messages[i].data, payload(1, static_cast<int>(i + 1)));
  }
}

TEST_F(McapFileTest, FullDiskIsACountedFailure) {
  McapWriter w("/dev/full", "", "full disk");
  const std::uint16_t s = w.add_schema("lauv::msg::Imu", "omgidl", "struct Imu {};");
  const std::uint16_t c = w.add_channel(s, "lauv_1/imu", "cdr");
  for (std::uint32_t i = 1; i <= 10; ++i)
    w.write_message(c, i, i, i, payload(c, static_cast<int>(i)));
  EXPECT_FALSE(w.flush());
  EXPECT_TRUE(w.failed());
  EXPECT_NE(w.error().find("/dev/full"), std::string::npos) << w.error();
  EXPECT_GE(w.write_failures(), 10u);
  EXPECT_FALSE(w.write_message(c, 11, 11, 11, payload(c, 11)));
  EXPECT_FALSE(w.close());
  EXPECT_EQ(w.message_count(), 0u);
}

TEST_F(McapFileTest, BadPathsAreClearErrors) {
  try {
    McapWriter w(dir_ / "no" / "such" / "dir.mcap", "", "");
    FAIL() << "expected McapError";
  } catch (const McapError& e) {
    EXPECT_NE(std::string(e.what()).find("dir.mcap"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_mcap(dir_ / "missing.mcap"), McapError);
  const fs::path text = dir_ / "text.mcap";
  write_bytes(text, std::vector<std::uint8_t>(100, 'x'), 100);
  try {
    read_mcap(text);
    FAIL() << "expected McapError";
  } catch (const McapError& e) {
    EXPECT_NE(std::string(e.what()).find("not an MCAP file"), std::string::npos) << e.what();
  }
}

TEST_F(McapFileTest, UnknownIdsAreRefused) {
  McapWriter w(dir_ / "ids.mcap", "", "");
  EXPECT_THROW(w.add_channel(7, "x", "cdr"), McapError);
  EXPECT_FALSE(w.write_message(3, 1, 1, 1, payload(3, 1)));
  EXPECT_EQ(w.rejected_messages(), 1u);
  EXPECT_TRUE(w.close());
  const McapReadResult r = read_mcap(dir_ / "ids.mcap");
  EXPECT_EQ(r.status, McapStatus::kClosed) << r.reason;
  EXPECT_EQ(r.message_count, 0u);
}

}  // namespace
}  // namespace lauv::recording
