// `lauvsim record-info` as a user runs it: a closed recording lists its
// channels, types and counts and exits 0; a cut one says TRUNCATED and up to
// which chunk it is valid, and exits 1; a file that is not MCAP exits 1 with a
// clear message; no file is a usage error (2).
#include <gtest/gtest.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "lauv/recording/mcap_writer.hpp"

namespace lauv::recording {
namespace {

namespace fs = std::filesystem;

struct CliRun {
  int exit_code = -1;
  std::string out;
};

CliRun lauvsim(const std::string& args) {
  CliRun r;
  const std::string cmd = std::string("'") + LAUVSIM_EXE + "' " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr)
    return r;
  char buf[4096];
  std::size_t n = 0;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0)
    r.out.append(buf, n);
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

class RecordInfoCli : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "lauv_recinfo_XXXXXX").string();
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
    // 12 Imu and 6 Gps messages of 30 bytes; a record is 9 + 22 + 30 = 61
    // bytes, so 256-byte chunks hold 4: 18 messages make 5 chunks.
    McapWriter w(dir_ / "run.mcap", "", "lauvsim test", {.chunk_size = 256});
    const std::uint16_t imu = w.add_schema("lauv::msg::Imu", "omgidl", "struct Imu {};");
    const std::uint16_t gps = w.add_schema("lauv::msg::Gps", "omgidl", "struct Gps {};");
    const std::uint16_t c1 = w.add_channel(imu, "lauv_1/imu", "cdr");
    const std::uint16_t c2 = w.add_channel(gps, "lauv_1/gps", "cdr");
    const std::vector<std::uint8_t> data(30, 0xAB);
    std::uint32_t seq[3] = {0, 0, 0};
    for (int i = 0; i < 18; ++i) {
      const std::uint16_t c = i % 3 == 0 ? c2 : c1;
      ASSERT_TRUE(
          w.write_message(c, ++seq[c], 1'000'000'000ULL * static_cast<std::uint64_t>(i), 0, data));
    }
    ASSERT_TRUE(w.close());
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(RecordInfoCli, ClosedFileListsChannelsAndCounts) {
  const CliRun r = lauvsim("record-info '" + (dir_ / "run.mcap").string() + "'");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("closed properly"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("lauv_1/imu"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("lauv::msg::Gps"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("18 messages in 5 chunks"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("17.000 s"), std::string::npos) << r.out;  // log times 0..17 s

  const CliRun j = lauvsim("record-info --json '" + (dir_ / "run.mcap").string() + "'");
  ASSERT_EQ(j.exit_code, 0) << j.out;
  const auto doc = nlohmann::json::parse(j.out);
  EXPECT_EQ(doc["status"], "closed");
  ASSERT_EQ(doc["channels"].size(), 2u);
  EXPECT_EQ(doc["channels"][0]["topic"], "lauv_1/imu");
  EXPECT_EQ(doc["channels"][0]["type"], "lauv::msg::Imu");
  EXPECT_EQ(doc["channels"][0]["messages"], 12);
  EXPECT_EQ(doc["channels"][1]["messages"], 6);
}

TEST_F(RecordInfoCli, CutFileIsReportedTruncatedWithItsValidChunks) {
  std::ifstream in(dir_ / "run.mcap", std::ios::binary);
  const std::vector<char> b{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  // Header 8 + 9 + 20 ("" and "lauvsim test"), Schemas 9 + 2 + 18 + 10 + 18 = 57
  // each, Channels 9 + 2 + 2 + 14 + 7 + 4 = 38 each; then chunks of 9 + 40 +
  // 4 * 61 = 293 bytes, each followed by its MessageIndexes. Cut 100 bytes into
  // the third chunk: keep everything up to the second chunk's indexes. Chunk 1
  // holds i = 0..3 (gps 0, 3), chunk 2 i = 4..7 (gps 6): 2 indexes each of
  // 9 + 2 + 4 + n * 16 bytes.
  const std::size_t data_start = 8 + 9 + 20 + 2 * 57 + 2 * 38;
  const std::size_t chunk = 293;
  const std::size_t index1 = (9 + 6 + 2 * 16) + (9 + 6 + 2 * 16);  // imu 1, 2; gps 0, 3
  const std::size_t index2 = (9 + 6 + 3 * 16) + (9 + 6 + 1 * 16);  // imu 4, 5, 7; gps 6
  const std::size_t cut = data_start + 2 * chunk + index1 + index2 + 100;
  ASSERT_LT(cut, b.size());
  const fs::path path = dir_ / "cut.mcap";
  std::ofstream(path, std::ios::binary).write(b.data(), static_cast<std::streamsize>(cut));

  const CliRun r = lauvsim("record-info '" + path.string() + "'");
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("TRUNCATED"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("valid up to chunk 2 (valid bytes 0.." + std::to_string(cut - 100) + " of " +
                       std::to_string(cut) + ")"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("8 messages in 2 chunks"), std::string::npos) << r.out;
}

TEST_F(RecordInfoCli, NotAnMcapFileAndNoFileAreErrors) {
  const fs::path text = dir_ / "notes.txt";
  std::ofstream(text) << "not a recording\n";
  const CliRun r = lauvsim("record-info '" + text.string() + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("not an MCAP file"), std::string::npos) << r.out;
  EXPECT_EQ(lauvsim("record-info").exit_code, 64);  // EX_USAGE: no file named
  const CliRun missing = lauvsim("record-info '" + (dir_ / "missing.mcap").string() + "'");
  EXPECT_EQ(missing.exit_code, 66);  // EX_NOINPUT
  EXPECT_NE(missing.out.find("missing.mcap: no such file"), std::string::npos) << missing.out;
}

}  // namespace
}  // namespace lauv::recording
