// A recording of lauvsimd, decoded the way Foxglove decodes it: every
// channel's omgidl schema through @foxglove/omgidl-parser and every message
// through @foxglove/omgidl-serialization (tests/recording/decode_mcap.mjs),
// not through our own reader. The decoded values are held to what the daemon
// wrote beside the recording: the ground truth's position at a tick equals
// the --trace row of that tick, bit for bit, and every writer's sequence
// number steps by one. Node or the packages missing is a failure with the
// fix in its message, never a silent skip.
#include <gtest/gtest.h>
#include <stdio.h>
#include <stdlib.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <tuple>

#include "config_text.hpp"
#include "daemon_process.hpp"
#include "lauv/idl/idl_schema.hpp"
#include "node_judge.hpp"
#include "test_dir.hpp"

namespace lauv::recording {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace test_support;

/// decode_mcap.mjs's JSON; empty (and a failure) if node or the file failed.
json decode(const fs::path& file) {
  const std::string cmd = "node '" LAUV_SOURCE_DIR "/tests/recording/decode_mcap.mjs' '" +
                          npm_dir() + "' '" + file.string() + "'";
  const CommandOutput r = run_command(cmd);
  EXPECT_EQ(r.exit_code, 0) << cmd;
  return r.out.empty() ? json() : json::parse(r.out);
}

/// (vehicle, tick) -> the trace's x, y, z, parsed from its %.17g text (exact).
std::map<std::pair<std::string, std::int64_t>, std::tuple<double, double, double>> trace_positions(
    const fs::path& csv) {
  std::map<std::pair<std::string, std::int64_t>, std::tuple<double, double, double>> rows;
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);  // sim_time_s,tick,vehicle,x,y,z,...
  while (std::getline(in, line)) {
    std::stringstream s(line);
    std::string time, tick, vehicle, x, y, z;
    std::getline(s, time, ',');
    std::getline(s, tick, ',');
    std::getline(s, vehicle, ',');
    std::getline(s, x, ',');
    std::getline(s, y, ',');
    std::getline(s, z, ',');
    rows[{vehicle, std::stoll(tick)}] = {std::stod(x), std::stod(y), std::stod(z)};
  }
  return rows;
}

// The schema a recording stores is the IDL files as idlc read them, byte for
// byte, without their preprocessor lines (include guards, #include), in the
// order of idl/CMakeLists.txt: the semicolons, line breaks and UTF-8
// comment characters (², ρ, π) of the files survive.
TEST(FoxgloveDecoding, TheSchemaIsTheIdlFilesWithoutPreprocessorLines) {
  std::string expected;
  for (const char* file : {"header", "sensors", "actuators", "simulation"}) {
    std::ifstream in(std::string(LAUV_SOURCE_DIR "/idl/lauv/msg/") + file + ".idl",
                     std::ios::binary);
    ASSERT_TRUE(in) << file;
    for (std::string line; std::getline(in, line);)
      if (!line.starts_with("#"))
        expected += line + "\n";
  }
  const std::string_view text = idl::schema_text();
  EXPECT_EQ(std::string(text), expected);
  EXPECT_NE(text.find("m/s²"), std::string_view::npos);
}

TEST(FoxgloveDecoding, EveryMessageOfA30sRunDecodesToWhatTheDaemonWrote) {
  ASSERT_EQ(std::system("command -v node >/dev/null 2>&1"), 0)
      << "node is not installed: run scripts/install-deps (Debian packages nodejs, npm)";
  for (const char* package :
       {"@mcap/core", "@foxglove/omgidl-parser", "@foxglove/omgidl-serialization"})
    ASSERT_TRUE(fs::exists(fs::path(npm_dir()) / "node_modules" / package))
        << package << " is not installed in " << npm_dir() << ": run scripts/install-deps";
  TestDir dir;
  // Fast mode at 10× real time: 3 s of wall time, so that the telemetry
  // (every 0.1 s of wall time here) is in the recording too.
  const auto config =
      dir.write("config.yaml", with_acoustics_at_surface(with_dds(fast_config_text(), 198), dir));
  const fs::path mcap = dir / "run.mcap", trace = dir / "trace.csv";
  const RunResult r =
      run_lauvsimd(dir.path(), {"--config", config.string(), "--duration", "30", "--speed", "10",
                                "--record", mcap.string(), "--trace", trace.string()});
  ASSERT_TRUE(r.status.exited && r.status.code == 0) << r.status.describe() << "\n" << r.err;

  const json d = decode(mcap);
  ASSERT_TRUE(d.is_object());
  ASSERT_FALSE(d["schemas"].empty());
  for (const auto& [name, verdict] : d["schemas"].items())
    EXPECT_EQ(verdict, "ok") << "Foxglove's IDL parser refused the schema of " << name;

  // Every topic the daemon publishes, and every message of it.
  for (const char* topic :
       {"lauv_1/imu", "lauv_1/depth", "lauv_1/gps", "lauv_1/lbl", "lauv_1/dvl",
        "lauv_1/echo_sounder", "lauv_1/ctd", "lauv_1/thruster/state", "lauv_1/fins/state",
        "lauv_1/truth", "lauvsim/clock", "lauvsim/telemetry"}) {
    const json& t = d["topics"][topic];
    ASSERT_TRUE(t.is_object()) << topic << " is not in the recording";
    EXPECT_GT(t["messages"].get<int>(), 0) << topic;
    EXPECT_EQ(t["decoded"], t["messages"]) << topic << ": " << t["first_error"];
    EXPECT_EQ(t["seq_first"], 1) << topic;
    EXPECT_EQ(t["seq_last"], t["messages"]) << topic;
    EXPECT_TRUE(t["seq_steps_by_one"].get<bool>()) << topic;
    EXPECT_TRUE(t["sim_time_ordered"].get<bool>()) << topic;
  }
  for (const auto& [topic, t] : d["topics"].items())
    EXPECT_EQ(t["errors"], 0) << topic << ": " << t["first_error"];

  // The truth at 10 Hz for 30 s, each at the position the trace has at its tick.
  const auto rows = trace_positions(trace);
  ASSERT_EQ(d["truth"].size(), 300u);
  for (const json& m : d["truth"]) {
    const std::int64_t tick = m[1].get<std::int64_t>() / 10'000'000;  // the 100 Hz tick
    const auto row = rows.find({"lauv_1", tick});
    ASSERT_NE(row, rows.end()) << "no trace row at tick " << tick;
    EXPECT_EQ(std::get<0>(row->second), m[2].get<double>()) << "x at tick " << tick;
    EXPECT_EQ(std::get<1>(row->second), m[3].get<double>()) << "y at tick " << tick;
    EXPECT_EQ(std::get<2>(row->second), m[4].get<double>()) << "z at tick " << tick;
  }
}

}  // namespace
}  // namespace lauv::recording
