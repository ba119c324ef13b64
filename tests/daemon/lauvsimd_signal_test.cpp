// lauvsimd's signals, on the real binary: SIGTERM or SIGINT in the middle of a
// run stops it at a tick boundary with exit 0 and a trace complete to the last
// tick (one row per tick per vehicle, no gaps, the last row's tick = the
// summary's tick count); SIGUSR1 logs statistics and the run goes on.
#include <gtest/gtest.h>
#include <signal.h>

#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "config_text.hpp"
#include "daemon_process.hpp"
#include "test_dir.hpp"

namespace lauv::daemon {
namespace {

using namespace test_support;

// Waits until the log shows a telemetry interval with at least one tick: the
// loop is really running (and how soon that is does not matter).
bool wait_until_ticking(DaemonProcess& p) {
  const auto deadline = std::chrono::steady_clock::now() + kGenerousTimeout;
  while (std::chrono::steady_clock::now() < deadline && !p.poll()) {
    const std::string err = p.err();
    for (std::size_t at = err.find("telemetry: t="); at != std::string::npos;
         at = err.find("telemetry: t=", at + 1)) {
      const std::size_t ticks = err.find(" ticks=", at);
      if (ticks != std::string::npos && std::atoll(err.c_str() + ticks + 7) > 0)
        return true;
    }
    std::this_thread::sleep_for(10ms);
  }
  return false;
}

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string field; std::getline(ss, field, sep);)
    out.push_back(field);
  return out;
}

// The sim time the trace should print for `tick` at 10 ms: integer arithmetic.
std::string sim_time_text(long long tick) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%lld.%09lld", tick / 100, (tick % 100) * 10'000'000);
  return buf;
}

// Checks the trace holds ticks 1..ticks for each vehicle in order, every row whole.
void expect_complete_trace(const std::string& trace, long long ticks,
                           const std::vector<std::string>& vehicles) {
  ASSERT_FALSE(trace.empty());
  EXPECT_EQ(trace.back(), '\n') << "the last row is cut";
  std::stringstream in(trace);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split(line, ',');
  ASSERT_GE(header.size(), 3u);
  EXPECT_EQ(header[0], "sim_time_s");
  EXPECT_EQ(header[1], "tick");
  EXPECT_EQ(header[2], "vehicle");
  long long row = 0, last_tick = 0;
  while (std::getline(in, line)) {
    const std::vector<std::string> f = split(line, ',');
    const long long expected_tick = row / static_cast<long long>(vehicles.size()) + 1;
    ASSERT_EQ(f.size(), header.size()) << "row " << row << ": " << line;
    ASSERT_EQ(std::atoll(f[1].c_str()), expected_tick) << "gap or repeat at row " << row;
    ASSERT_EQ(f[2], vehicles[static_cast<std::size_t>(row) % vehicles.size()]) << "row " << row;
    ASSERT_EQ(f[0], sim_time_text(expected_tick)) << "row " << row;
    last_tick = expected_tick;
    ++row;
  }
  EXPECT_EQ(row, ticks * static_cast<long long>(vehicles.size()));
  EXPECT_EQ(last_tick, ticks) << "the trace does not reach the summary's last tick";
}

class LauvsimdSignal : public ::testing::Test {
 protected:
  // Starts an endless run of two vehicles in `mode`, lets it tick, sends
  // `sig`, and checks the exit, the summary and the trace.
  void stop_mid_run(const std::vector<std::string>& mode_args, int sig) {
    const auto config = dir_.write("config.yaml", add_vehicle(fast_config_text(), "lauv_2", 5.0));
    LaunchOptions o;
    o.args = {"--config",       config.string(),
              "--duration",     "0",
              "--trace",        (dir_ / "trace.csv").string(),
              "--json-summary", (dir_ / "summary.json").string()};
    o.args.insert(o.args.end(), mode_args.begin(), mode_args.end());
    DaemonProcess p(dir_.path(), o);
    ASSERT_TRUE(p.started());
    ASSERT_TRUE(wait_until_ticking(p)) << p.err();
    p.signal(sig);
    const auto status = p.wait();
    ASSERT_TRUE(status) << "did not stop after signal " << sig;
    EXPECT_TRUE(status->exited && status->code == 0) << status->describe() << "\n" << p.err();
    EXPECT_NE(p.err().find(sig == SIGTERM ? "SIGTERM: stopping at the next tick boundary"
                                          : "SIGINT: stopping at the next tick boundary"),
              std::string::npos)
        << p.err();

    const auto summary = nlohmann::json::parse(read_text(dir_ / "summary.json"), nullptr, false);
    ASSERT_FALSE(summary.is_discarded()) << read_text(dir_ / "summary.json");
    const long long ticks = summary.at("ticks").get<long long>();
    EXPECT_GT(ticks, 0);
    EXPECT_EQ(summary.at("trace_rows").get<long long>(), 2 * ticks);
    EXPECT_EQ(summary.at("trace_dropped").get<long long>(), 0);
    EXPECT_EQ(summary.at("state_hash").get<std::string>(), state_hash_of(p.out()));
    expect_complete_trace(read_text(dir_ / "trace.csv"), ticks, {"lauv_1", "lauv_2"});
  }

  TestDir dir_;
};

TEST_F(LauvsimdSignal, SigtermInAPacedFastRunKeepsTheTraceComplete) {
  stop_mid_run({"--mode", "fast", "--speed", "1"}, SIGTERM);
}

TEST_F(LauvsimdSignal, SigtermInARealtimeRunKeepsTheTraceComplete) {
  stop_mid_run({"--mode", "realtime"}, SIGTERM);
}

TEST_F(LauvsimdSignal, SigintStopsLikeSigterm) {
  stop_mid_run({"--mode", "fast", "--speed", "1"}, SIGINT);
}

TEST_F(LauvsimdSignal, Sigusr1LogsStatisticsAndTheRunGoesOn) {
  const auto config = dir_.write("config.yaml", fast_config_text());
  LaunchOptions o;
  o.args = {"--config", config.string(), "--duration", "0", "--speed", "1"};
  DaemonProcess p(dir_.path(), o);
  ASSERT_TRUE(wait_until_ticking(p)) << p.err();
  p.signal(SIGUSR1);
  EXPECT_TRUE(p.wait_for_log("statistics so far: t=")) << p.err();
  EXPECT_FALSE(p.poll()) << "SIGUSR1 ended the run";
  p.signal(SIGTERM);
  const auto status = p.wait();
  ASSERT_TRUE(status);
  EXPECT_TRUE(status->exited && status->code == 0) << status->describe();
}

}  // namespace
}  // namespace lauv::daemon
