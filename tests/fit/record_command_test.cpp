// `lauvsim record` beside a running lauvsimd, as it would run beside the real
// drivers: a pure subscriber (the daemon starts and ends normally: it refuses
// to start beside another writer of its topics, exit 75), whose recording is
// closed and holds the daemon's samples as the daemon's own --record has them.
//
// One run, two recorders: one names the vehicle and starts before the
// daemon, so it must hold every sample of the daemon's own recording (same
// seq, same header.sim_time_ns; a few may be lost to best-effort delivery
// under load, so ≥ 98 %, and none that the daemon did not write); the other
// discovers the vehicle, so it misses the first samples (before discovery)
// but what it has is the daemon's too. Every sensor stream's stamps rise
// at the device's period (config/devices/lauv.yaml: IMU 50 Hz, depth 10 Hz,
// ...), and `lauvsim fit-timing` reads the file.
//
// DDS: domain 231, the loopback profile every test uses (the programs'
// built-in); the tests of this file hold the ctest lock of domain 231 with
// tools_lauvsim_fault_test, which uses it as a domain without a daemon.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "config_text.hpp"
#include "daemon_process.hpp"
#include "lauv/fit/recorded_streams.hpp"
#include "lauv/recording/mcap_reader.hpp"
#include "run_command.hpp"
#include "test_dir.hpp"

namespace lauv::fit {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace test_support;

constexpr int kDomain = 231;

LaunchOptions lauvsim(const std::string& name, std::vector<std::string> args) {
  LaunchOptions o;
  o.exe = LAUVSIM_EXE;
  o.name = name;
  o.args = std::move(args);
  o.args.insert(o.args.begin(), "record");
  return o;
}

/// seq → sim_time_ns of one topic's samples.
std::map<std::uint64_t, std::int64_t> stamps(const RecordedStreams& s, const std::string& topic) {
  std::map<std::uint64_t, std::int64_t> out;
  if (const TopicStream* t = s.find(topic))
    for (const RecordedHeader& h : t->headers)
      out[h.seq] = h.sim_time_ns;
  return out;
}

RecordedStreams closed_recording(const fs::path& file) {
  const recording::McapReadResult r = recording::read_mcap(file);
  EXPECT_EQ(r.status, recording::McapStatus::kClosed) << file << ": " << r.reason;
  EXPECT_EQ(r.profile, "lauvsim");
  return decode_streams(r);
}

struct Device {
  const char* topic;
  std::int64_t period_ns;
};
// config/devices/lauv.yaml's rates, and the daemon's truth (dds.truth_rate_hz: 10).
constexpr Device kDevices[] = {{"lauv_1/imu", 20'000'000},    {"lauv_1/depth", 100'000'000},
                               {"lauv_1/dvl", 200'000'000},   {"lauv_1/ctd", 200'000'000},
                               {"lauv_1/gps", 1'000'000'000}, {"lauv_1/truth", 100'000'000}};

TEST(LauvsimRecord, BesideLauvsimdItRecordsWhatTheDaemonsOwnRecordingHas) {
  TestDir dir;
  const fs::path config = dir.write("lauvsimd.yaml", with_dds(fast_config_text(), kDomain));
  const std::string domain = std::to_string(kDomain);
  DaemonProcess named(dir.path(), lauvsim("named", {(dir / "named.mcap").string(), "--domain",
                                                    domain, "--vehicle", "lauv_1"}));
  DaemonProcess found(dir.path(), lauvsim("found", {(dir / "found.mcap").string(), "--domain",
                                                    domain, "--wait", "60"}));
  ASSERT_TRUE(named.wait_for_log("recording 19 topics of lauv_1")) << named.err();
  ASSERT_TRUE(found.wait_for_log("waiting up to")) << found.err();

  // 30 s of sim time at 10× real time: 3 s, slow enough for best-effort readers.
  const RunResult daemon =
      run_lauvsimd(dir.path(), {"--config", config.string(), "--duration", "30", "--speed", "10",
                                "--record", (dir / "daemon.mcap").string()});
  ASSERT_TRUE(daemon.status.exited && daemon.status.code == 0) << daemon.status.describe() << "\n"
                                                               << daemon.err;
  EXPECT_TRUE(found.wait_for_log("recording 19 topics of lauv_1", std::chrono::seconds(1)))
      << found.err();
  // SIGINT for one, SIGTERM for the other: both end the recording cleanly.
  named.signal(SIGINT);
  found.signal(SIGTERM);
  for (DaemonProcess* p : {&named, &found}) {
    const auto s = p->wait();
    ASSERT_TRUE(s) << "did not stop";
    EXPECT_TRUE(s->exited && s->code == 0) << s->describe() << "\n" << p->err();
    EXPECT_NE(p->err().find("closed, "), std::string::npos) << p->err();
  }

  const RecordedStreams reference = closed_recording(dir / "daemon.mcap");
  const RecordedStreams by_name = closed_recording(dir / "named.mcap");
  const RecordedStreams by_discovery = closed_recording(dir / "found.mcap");
  for (const Device& d : kDevices) {
    const auto ref = stamps(reference, d.topic);
    ASSERT_GT(ref.size(), 10u) << d.topic;
    // The printed count is the file's.
    EXPECT_NE(named.out().find(d.topic), std::string::npos) << named.out();
    for (const auto* got : {&by_name, &by_discovery}) {
      const char* which = got == &by_name ? "--vehicle" : "discovered";
      const auto rec = stamps(*got, d.topic);
      ASSERT_FALSE(rec.empty()) << which << " " << d.topic;
      std::size_t differ = 0;
      for (const auto& [seq, t] : rec) {
        const auto it = ref.find(seq);
        differ += it == ref.end() || it->second != t ? 1 : 0;
      }
      EXPECT_EQ(differ, 0u) << which << " " << d.topic << ": samples the daemon did not record";
      // Stamps rise at the device's period: seq n+k is at least k periods
      // later (k > 1: lost by DDS), in whole periods (more: a dropout, as
      // the DVL's).
      std::size_t off_period = 0;
      for (auto it = rec.begin(), next = std::next(it); next != rec.end(); ++it, ++next) {
        const auto k = static_cast<std::int64_t>(next->first - it->first);
        const std::int64_t dt = next->second - it->second;
        off_period += dt >= k * d.period_ns && dt % d.period_ns == 0 ? 0 : 1;
      }
      EXPECT_EQ(off_period, 0u) << which << " " << d.topic;
      if (got == &by_name) {
        EXPECT_GE(static_cast<double>(rec.size()), 0.98 * static_cast<double>(ref.size()))
            << d.topic << ": " << rec.size() << " of " << ref.size();
      }
      std::cout << which << " " << d.topic << ": " << rec.size() << " of the daemon's "
                << ref.size() << " samples\n";
    }
  }
  // The clock too: fit-timing places the hand-over with it.
  EXPECT_GE(static_cast<double>(by_name.clocks.size()), 0.98 * reference.clocks.size());

  const test_support::CommandOutput timing =
      test_support::run_command("cd '" + dir.path().string() +
                                "' && '" LAUVSIM_EXE "' fit-timing named.mcap --outdir fit --json");
  ASSERT_EQ(timing.exit_code, 0) << timing.out;
  const json j = json::parse(timing.out);
  bool imu = false;
  for (const json& t : j["topics"])
    if (t["topic"] == "lauv_1/imu") {
      imu = true;
      EXPECT_EQ(t["period_ns"].get<std::int64_t>(), 20'000'000);
    }
  EXPECT_TRUE(imu) << timing.out;
}

TEST(LauvsimRecord, AFileThatCannotBeCreatedIsExit73BeforeDds) {
  TestDir dir;
  for (const fs::path& out : {dir / "no-such-folder" / "run.mcap", dir.path()}) {
    DaemonProcess p(dir.path(),
                    lauvsim("unwritable", {out.string(), "--domain", std::to_string(kDomain),
                                           "--vehicle", "lauv_1", "--duration", "1"}));
    const auto s = p.wait();
    ASSERT_TRUE(s);
    EXPECT_TRUE(s->exited && s->code == 73) << s->describe() << "\n" << p.err();
    EXPECT_NE(p.err().find(out.string() + ": cannot be created"), std::string::npos) << p.err();
    EXPECT_EQ(p.err().find("recording 19 topics"), std::string::npos) << p.err();
  }
}

TEST(LauvsimRecord, WithoutAVehicleOnTheDomainItSaysSoAndLeavesNoFile) {
  TestDir dir;
  const fs::path out = dir / "none.mcap";
  DaemonProcess p(dir.path(), lauvsim("none", {out.string(), "--domain", std::to_string(kDomain),
                                               "--wait", "0.5"}));
  const auto s = p.wait();
  ASSERT_TRUE(s);
  EXPECT_TRUE(s->exited && s->code == 1) << s->describe() << "\n" << p.err();
  EXPECT_NE(p.err().find("no vehicle publishes on domain 231 within 0.50 s"), std::string::npos)
      << p.err();
  EXPECT_FALSE(fs::exists(out));

  // Named, but nobody publishes: the file is a closed, empty recording, and exit 1.
  DaemonProcess q(dir.path(), lauvsim("silent", {out.string(), "--domain", std::to_string(kDomain),
                                                 "--vehicle", "lauv_1", "--duration", "0.5"}));
  const auto t = q.wait();
  ASSERT_TRUE(t);
  EXPECT_TRUE(t->exited && t->code == 1) << t->describe() << "\n" << q.err();
  EXPECT_NE(q.err().find("nothing was recorded"), std::string::npos) << q.err();
  EXPECT_EQ(recording::read_mcap(out).status, recording::McapStatus::kClosed);
}

}  // namespace
}  // namespace lauv::fit
