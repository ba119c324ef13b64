// lauvsim-bridge between real processes: lauvsimd (fast mode, speed 1) on a
// vehicle domain, the bridge with the shipped profile (config/bridge/
// shore-link.yaml and both Cyclone profiles) to a shore domain, and this test
// reading the shore domain and writing the abort on it. Each test has its own
// pair of domain ids (160..179).
#include <gtest/gtest.h>
#include <signal.h>

#include <cstring>
#include <nlohmann/json.hpp>
#include <thread>

#include "dds_collector.hpp"
#include "eventually.hpp"
#include "shore_link.hpp"

namespace lauv::bridge {
namespace {

using namespace test_support;
using namespace std::chrono_literals;

class Bridge : public ::testing::Test {
 protected:
  std::unique_ptr<DaemonProcess> start_daemon(int domain) {
    return start_shore_daemon(dir_, shore_daemon_text(domain));
  }
  TestDir dir_;
};

// Counts over a window of wall time on the shore side: a limiter at r Hz
// lets through at most r·W + 1 samples in W s; the bound here is the generous
// (r + 1)·W. Truth (10 Hz from the daemon) is limited to 2 Hz and
// thruster/state (10 Hz) to 1 Hz, so an unlimited bridge would deliver about
// 40 of each in 4 s and fail.
TEST_F(Bridge, ForwardsEachTopicAtItsRateAndTheAbortBack) {
  constexpr int kVehicle = 160, kShore = 161;
  dds::Participant shore(test_domain(kShore));
  dds::Participant vehicle(test_domain(kVehicle));
  Collector<lauv_msg_GroundTruth> truth(shore, "lauv_1/truth");
  Collector<lauv_msg_DepthSensor> depth(shore, "lauv_1/depth");
  Collector<lauv_msg_LblRange> lbl(shore, "lauv_1/lbl");
  Collector<lauv_msg_Gps> gps(shore, "lauv_1/gps");
  Collector<lauv_msg_Dvl> dvl(shore, "lauv_1/dvl");
  Collector<lauv_msg_ThrusterState> thruster(shore, "lauv_1/thruster/state");
  Collector<lauv_msg_FinState> fins(shore, "lauv_1/fins/state");
  Collector<lauv_msg_DaemonTelemetry> telemetry(shore, "lauvsim/telemetry",
                                                dds::StreamKind::kLatched);
  Collector<lauv_msg_Abort> abort_on_vehicle(vehicle, "lauv_1/abort", dds::StreamKind::kLatched);

  auto d = start_daemon(kVehicle);
  const std::string text =
      replace_once(shore_bridge_text(), "{topic: truth, rate_hz: 1}", "{topic: truth, rate_hz: 2}");
  const auto summary = dir_.path() / "summary.json";
  auto b = start_bridge(dir_, text, kVehicle, kShore, {"--json-summary", summary.string()});
  ASSERT_TRUE(eventually(
      [&] {
        return truth.size() > 0 && depth.size() > 0 && lbl.size() > 0 && gps.size() > 0 &&
               dvl.size() > 0 && thruster.size() > 0 && fins.size() > 0 && telemetry.size() > 0;
      },
      30s))
      << d->err() << "\n"
      << b->err();

  struct Count {
    const char* what;
    std::function<std::size_t()> size;
    double rate_hz;
    std::size_t at_start = 0;
  };
  std::vector<Count> counts{{"truth", [&] { return truth.size(); }, 2.0},
                            {"depth", [&] { return depth.size(); }, 1.0},
                            {"lbl", [&] { return lbl.size(); }, 0.5},
                            {"gps", [&] { return gps.size(); }, 1.0},
                            {"dvl", [&] { return dvl.size(); }, 1.0},
                            {"thruster/state", [&] { return thruster.size(); }, 1.0},
                            {"fins/state", [&] { return fins.size(); }, 1.0},
                            {"telemetry", [&] { return telemetry.size(); }, 1.0}};
  constexpr double kWindowS = 4.0;
  for (Count& c : counts)
    c.at_start = c.size();
  std::this_thread::sleep_for(std::chrono::duration<double>(kWindowS));
  for (const Count& c : counts) {
    const std::size_t n = c.size() - c.at_start;
    EXPECT_GE(n, 1u) << c.what;
    EXPECT_LE(static_cast<double>(n), (c.rate_hz + 1) * kWindowS) << c.what;
  }
  EXPECT_GE(truth.size() - counts[0].at_start, 2u) << "truth at 2 Hz over 4 s";
  for (const auto& s : truth.samples())
    EXPECT_STREQ(s.header.vehicle, "lauv_1");  // forwarded unchanged
  for (const auto& s : telemetry.samples())
    EXPECT_STREQ(s.header.vehicle, "lauv_1");  // daemon-wide ("" on the vehicle): named

  // The abort: written on the shore domain, seen on the vehicle's.
  {
    dds::Writer<lauv_msg_Abort> w(shore, "lauv_1/abort", dds::StreamKind::kLatched);
    lauv_msg_Abort a{};
    std::strncpy(a.header.vehicle, "lauv_1", sizeof a.header.vehicle - 1);
    std::strncpy(a.reason, "operator abort from shore", sizeof a.reason - 1);
    ASSERT_TRUE(eventually([&] { return w.matched() > 0; }, 30s)) << b->err();
    ASSERT_TRUE(w.write(a));
    ASSERT_TRUE(eventually([&] { return abort_on_vehicle.size() > 0; }, 30s)) << b->err();
    const auto got = abort_on_vehicle.samples().front();
    EXPECT_STREQ(got.reason, "operator abort from shore");
    EXPECT_STREQ(got.header.vehicle, "lauv_1");
  }

  ASSERT_FALSE(d->poll()) << "lauvsimd ended: " << d->err();
  stop_and_expect_exit_0(*b);
  stop_and_expect_exit_0(*d);

  // The summary agrees with what arrived: every shore sample was sent.
  const nlohmann::json j = nlohmann::json::parse(read_text(summary));
  ASSERT_EQ(j["topics"].size(), 9u);  // the profile's 8 to the shore and the abort
  std::map<std::string, nlohmann::json> by_topic;
  for (const auto& t : j["topics"])
    by_topic[t["topic"].get<std::string>()] = t;
  ASSERT_TRUE(by_topic.count("lauv_1/truth"));
  const auto& t = by_topic["lauv_1/truth"];
  EXPECT_GE(t["sent"].get<std::size_t>(), truth.size());
  EXPECT_GT(t["received"].get<std::size_t>(), t["sent"].get<std::size_t>()) << "10 Hz in, 2 Hz out";
  EXPECT_GT(t["sample_bytes"].get<int>(), 0);
  EXPECT_EQ(t["bytes"].get<std::uint64_t>(),
            t["sent"].get<std::uint64_t>() * t["sample_bytes"].get<std::uint64_t>());
  ASSERT_TRUE(by_topic.count("lauv_1/abort"));
  EXPECT_EQ(by_topic["lauv_1/abort"]["sent"].get<int>(), 1);
  EXPECT_EQ(j["budget_exceeded_reports"].get<int>(), 0) << "the default budget holds";
}

// The shore going away and coming back (its participant deleted and made
// anew) is picked up by the running bridge; SIGKILL of the bridge leaves the
// daemon running, and a new bridge resumes the shore view with nothing
// restarted on the vehicle.
TEST_F(Bridge, KilledBridgeRestartsAndTheShoreViewResumes) {
  constexpr int kVehicle = 162, kShore = 163;
  auto d = start_daemon(kVehicle);
  auto b = start_bridge(dir_, shore_bridge_text(), kVehicle, kShore, {}, "bridge-1");
  {
    dds::Participant first_shore(test_domain(kShore));
    Collector<lauv_msg_GroundTruth> first(first_shore, "lauv_1/truth");
    ASSERT_TRUE(eventually([&] { return first.size() >= 1; }, 30s)) << d->err() << b->err();
  }  // the shore vanishes
  std::this_thread::sleep_for(1500ms);
  dds::Participant shore(test_domain(kShore));
  Collector<lauv_msg_GroundTruth> truth(shore, "lauv_1/truth");
  ASSERT_TRUE(eventually([&] { return truth.size() >= 2; }, 30s)) << b->err();
  ASSERT_FALSE(b->poll()) << b->err();
  kill_and_reap(*b);
  std::this_thread::sleep_for(1500ms);
  ASSERT_FALSE(d->poll()) << "lauvsimd ended with the bridge: " << d->err();
  const std::size_t before = truth.size();
  auto b2 = start_bridge(dir_, shore_bridge_text(), kVehicle, kShore, {}, "bridge-2");
  ASSERT_TRUE(eventually([&] { return truth.size() >= before + 2; }, 30s)) << b2->err();
  ASSERT_FALSE(d->poll()) << d->err();
  stop_and_expect_exit_0(*b2);
  stop_and_expect_exit_0(*d);
}

// A budget far below the default topics' payload is reported each period.
TEST_F(Bridge, WarnsWhenTheBudgetIsExceeded) {
  constexpr int kVehicle = 164, kShore = 165;
  auto d = start_daemon(kVehicle);
  auto b = start_bridge(dir_, shore_bridge_text(), kVehicle, kShore,
                        {"--budget", "10", "--report-period", "1"});
  EXPECT_TRUE(b->wait_for_log("budget exceeded", 30s)) << b->err();
  EXPECT_NE(b->err().find("budget 10 B/s"), std::string::npos) << b->err();
  stop_and_expect_exit_0(*b);
  stop_and_expect_exit_0(*d);
}

// Bad configuration: one clear line "file:line: key: problem" and exit code
// 2, before any DDS entity; a typo of a key is refused like any other
// (budget_byte_per_s used to turn the budget check off without a word).
TEST_F(Bridge, RejectsBadConfigurationsAtTheirLineAndKey) {
  struct Case {
    std::string from, to, key, message;
  };
  const std::vector<Case> cases{
      {"{topic: gps, rate_hz: 1}", "{topic: gsp, rate_hz: 1}", "to_shore[2].topic",
       "'gsp' is not a topic"},
      {"{topic: gps, rate_hz: 1}", "{topic: thruster/command, rate_hz: 1}", "to_shore[2].topic",
       "'thruster/command' goes the other way"},
      {"{topic: gps, rate_hz: 1}", "{topic: gps, rate_hz: -1}", "to_shore[2].rate_hz",
       "must be in (0, 1000] Hz"},
      {"{topic: abort, rate_hz: 5}", "{topic: imu, rate_hz: 5}", "to_vehicle[0].topic",
       "'imu' goes the other way"},
      {"budget_bytes_per_s: 1000", "budget_byte_per_s: 10", "budget_byte_per_s", "unknown key"},
      {"{topic: gps, rate_hz: 1}", "{topic: gps, rate_hz: 1, qos: latched}", "to_shore[2].qos",
       "unknown key"}};
  int i = 0;
  for (const Case& c : cases) {
    const std::string name = "bad-" + std::to_string(i++);
    const std::string text = replace_once(shore_bridge_text(), c.from, c.to);
    auto b = start_bridge(dir_, text, 166, 167, {}, name);
    const auto s = b->wait();
    ASSERT_TRUE(s);
    EXPECT_TRUE(s->exited && s->code == 78) << s->describe();  // EX_CONFIG
    const std::string where = (dir_.path() / (name + ".yaml")).string() + ":" +
                              std::to_string(line_of(text, c.to)) + ": " + c.key + ": ";
    EXPECT_NE(b->err().find(where + c.message), std::string::npos) << where << "\n" << b->err();
  }
  // A command-line value passes the same validation, named by its option.
  auto b = start_bridge(dir_, shore_bridge_text(), 166, 166, {}, "same-domains");
  const auto s = b->wait();
  ASSERT_TRUE(s);
  EXPECT_TRUE(s->exited && s->code == 64) << s->describe();  // EX_USAGE
  EXPECT_NE(
      b->err().find("command line: --shore-domain: the vehicle and shore domains must differ"),
      std::string::npos)
      << b->err();
}

// Without budget_bytes_per_s the budget is docs/shore.md's default, 1000 B/s,
// not 0 (which only an explicit 0 means: no budget).
TEST_F(Bridge, BudgetDefaultsTo1000BytesPerSecond) {
  const std::string text = replace_once(shore_bridge_text(), "budget_bytes_per_s: 1000\n", "");
  const auto summary = dir_.path() / "summary.json";
  auto b =
      start_bridge(dir_, text, 168, 169, {"--duration", "0.5", "--json-summary", summary.string()});
  const auto s = b->wait();
  ASSERT_TRUE(s);
  EXPECT_TRUE(s->exited && s->code == 0) << s->describe() << "\n" << b->err();
  EXPECT_NE(b->err().find("budget 1000 B/s"), std::string::npos) << b->err();
  const nlohmann::json j = nlohmann::json::parse(read_text(summary));
  EXPECT_EQ(j["budget_bytes_per_s"].get<double>(), 1000.0);
}

}  // namespace
}  // namespace lauv::bridge
