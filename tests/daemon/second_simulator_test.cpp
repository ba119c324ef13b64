// A second simulator on the domain of a flight (docs/topics.md, "One
// simulator per domain"): lauvsimd and the example autopilot fly a long
// mission in lock-step while another lauvsimd starts on the same domain.
// Without the override it refuses to start (exit 75, naming the first); with
// it, it runs and publishes its own clock from 0 s, and the autopilot keeps
// to the daemon it started with. Either way the flight is the same bits as
// one without the intruder.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "config_text.hpp"
#include "daemon_process.hpp"
#include "test_dir.hpp"

namespace lauv::daemon {
namespace {

using namespace test_support;
using namespace std::chrono_literals;

/// The default mission with a 400 s hold at depth: long enough in lock-step
/// (a few seconds of wall time) for another daemon to start during it.
std::string long_mission(const TestDir& dir) {
  std::string m = read_text(LAUV_SOURCE_DIR "/config/missions/dive-turn-surface.yaml");
  const std::size_t hold = m.find("duration: 15.0");  // the first hold, at depth
  EXPECT_NE(hold, std::string::npos);
  if (hold != std::string::npos)
    m.replace(hold, 14, "duration: 400.0");
  m = replace_once(m, "controller: lauv-controller.yaml",
                   "controller: " LAUV_SOURCE_DIR "/config/missions/lauv-controller.yaml");
  return dir.write("long-mission.yaml", m).string();
}

struct Flight {
  std::string state_hash, daemon_err, autopilot_err;
  nlohmann::json daemon_summary;
  bool ok = false;
};

/// Flies the long mission on `domain`; `during(daemon)` runs once the daemon
/// reports its first telemetry (the vehicle is diving or holding).
template <class During>
Flight fly(const TestDir& dir, int domain, const std::string& tag, During during) {
  const std::string summary = (dir / ("daemon-" + tag + ".json")).string();
  LaunchOptions d;
  d.name = "lauvsimd-" + tag;
  d.args = {"--config",
            dir.write(tag + ".yaml",
                      with_dds(set_key(default_config_text(), "mode:", "lockstep"), domain))
                .string(),
            "--json-summary", summary};
  DaemonProcess daemon(dir.path(), d);
  LaunchOptions a;
  a.exe = AUTOPILOT_EXE;
  a.name = "autopilot-" + tag;
  a.args = {"--domain", std::to_string(domain), "--lockstep", "--mission", long_mission(dir)};
  DaemonProcess autopilot(dir.path(), a);
  EXPECT_TRUE(daemon.wait_for_log("telemetry:", 60s)) << daemon.err();
  during(daemon);
  Flight f;
  const auto ap = autopilot.wait(180s);
  const auto st = daemon.wait(60s);
  f.ok = ap && ap->exited && ap->code == 0 && st && st->exited && st->code == 0;
  f.state_hash = state_hash_of(daemon.out());
  f.daemon_err = daemon.err();
  f.autopilot_err = autopilot.err() + autopilot.out();
  f.daemon_summary = nlohmann::json::parse(read_text(summary), nullptr, false);
  return f;
}

/// Another lauvsimd on `domain`, fast mode at speed 1 for `seconds`.
std::unique_ptr<DaemonProcess> intruder(const TestDir& dir, int domain, const std::string& tag,
                                        std::vector<std::string> extra = {}) {
  LaunchOptions o;
  o.name = "intruder-" + tag;
  o.args = {"--config",
            dir.write("intruder-" + tag + ".yaml",
                      set_key(with_dds(set_key(default_config_text(), "mode:", "fast"), domain),
                              "speed:", "1.0"))
                .string(),
            "--duration", "3"};
  o.args.insert(o.args.end(), extra.begin(), extra.end());
  return std::make_unique<DaemonProcess>(dir.path(), o);
}

std::string pid_text(const DaemonProcess& p) {
  return "lauvsimd pid " + std::to_string(p.pid());
}

class SecondSimulator : public ::testing::Test {
 protected:
  /// The flight without an intruder, on a domain of its own (ctest runs the
  /// tests in parallel: two references on one domain would refuse each other).
  Flight reference(int domain) {
    Flight f = fly(dir_, domain, "reference", [](DaemonProcess&) {});
    EXPECT_TRUE(f.ok) << f.daemon_err << f.autopilot_err;
    return f;
  }
  TestDir dir_;
};

TEST_F(SecondSimulator, RefusesToStartNamingTheFirstAndTheFlightIsUndisturbed) {
  const Flight ref = reference(214);
  std::string second_err;
  std::optional<ExitStatus> second;
  const Flight f = fly(dir_, 215, "refused", [&](DaemonProcess& first) {
    auto other = intruder(dir_, 215, "refused");
    second = other->wait(30s);
    second_err = other->err();
    EXPECT_NE(second_err.find(pid_text(first)), std::string::npos)
        << "the refusal names the first daemon\n"
        << second_err;
  });
  ASSERT_TRUE(second && second->exited) << second_err;
  EXPECT_EQ(second->code, 75) << second_err;
  EXPECT_NE(second_err.find("another simulator is on DDS domain 215"), std::string::npos)
      << second_err;
  ASSERT_TRUE(f.ok) << f.daemon_err << f.autopilot_err;
  EXPECT_EQ(f.state_hash, ref.state_hash);
  EXPECT_EQ(f.daemon_err.find("failsafe"), std::string::npos) << f.daemon_err;
  // It never wrote a topic: the first daemon saw nobody.
  EXPECT_EQ(f.daemon_summary["dds"]["other_publishers"], 0);
}

TEST_F(SecondSimulator, WithTheOverrideItRunsAndTheAutopilotKeepsToItsFirstClock) {
  const Flight ref = reference(217);
  std::string second_err;
  const Flight f = fly(dir_, 216, "override", [&](DaemonProcess&) {
    auto other = intruder(dir_, 216, "override", {"--allow-other-publishers"});
    const auto st = other->wait(30s);
    second_err = other->err();
    EXPECT_TRUE(st && st->exited && st->code == 0) << second_err;
  });
  EXPECT_NE(second_err.find("running anyway"), std::string::npos) << second_err;
  ASSERT_TRUE(f.ok) << f.daemon_err << f.autopilot_err;
  // Its clock from 0 s and its samples changed nothing.
  EXPECT_EQ(f.state_hash, ref.state_hash);
  EXPECT_NE(f.autopilot_err.find("a second writer of lauvsim/clock"), std::string::npos)
      << f.autopilot_err;
  EXPECT_EQ(f.daemon_err.find("failsafe"), std::string::npos) << f.daemon_err;
  // The first daemon noticed it, in its log and its telemetry.
  EXPECT_NE(f.daemon_err.find("another simulator appeared on DDS domain 216"), std::string::npos)
      << f.daemon_err;
  EXPECT_EQ(f.daemon_summary["dds"]["other_publishers"], 1);
}

}  // namespace
}  // namespace lauv::daemon
