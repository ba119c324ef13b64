// The example controller against the simulator, two processes over loopback
// DDS: in lock-step the run is the same bits every time, and the autopilot,
// steering by the simulated sensors only, reaches and holds the mission depth.
#include <gtest/gtest.h>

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
using namespace std::chrono_literals;

struct MissionRun {
  std::string state_hash;
  nlohmann::json autopilot;  // its --json-summary
  ExitStatus daemon, controller;
  std::string daemon_err, controller_out;
};

// lauvsimd in lock-step with the autopilot as its one controller, flying the
// default mission to its end (the run ends when the controller leaves).
MissionRun fly(const TestDir& dir, int domain, const std::string& tag) {
  std::string text = with_dds(set_key(default_config_text(), "mode:", "lockstep"), domain);
  LaunchOptions d;
  d.args = {"--config", dir.write("config-" + tag + ".yaml", text).string(), "--trace",
            (dir / ("truth-" + tag + ".csv")).string()};
  d.name = "lauvsimd-" + tag;
  DaemonProcess daemon(dir.path(), d);
  LaunchOptions a;
  a.exe = AUTOPILOT_EXE;
  a.name = "autopilot-" + tag;
  const auto summary = dir / ("autopilot-" + tag + ".json");
  a.args = {"--domain",
            std::to_string(domain),
            "--lockstep",
            "--mission",
            LAUV_SOURCE_DIR "/config/missions/dive-turn-surface.yaml",
            "--json-summary",
            summary.string()};
  DaemonProcess controller(dir.path(), a);
  MissionRun r;
  if (auto s = controller.wait(120s))
    r.controller = *s;
  else
    controller.signal(SIGKILL);
  if (auto s = daemon.wait(60s)) {
    r.daemon = *s;
  } else {
    daemon.signal(SIGKILL);
    daemon.wait(5s);
  }
  r.state_hash = state_hash_of(daemon.out());
  r.daemon_err = daemon.err();
  r.controller_out = controller.out() + controller.err();
  r.autopilot = nlohmann::json::parse(read_text(summary), nullptr, false);
  return r;
}

TEST(LauvsimdAutopilot, LockstepMissionGivesTheSameStateHashTwiceAndHoldsDepth) {
  TestDir dir;
  const MissionRun first = fly(dir, 111, "a");
  const MissionRun second = fly(dir, 111, "b");
  for (const MissionRun* r : {&first, &second}) {
    ASSERT_TRUE(r->controller.exited && r->controller.code == 0) << r->controller.describe() << "\n"
                                                                 << r->controller_out;
    ASSERT_TRUE(r->daemon.exited && r->daemon.code == 0) << r->daemon.describe() << "\n"
                                                         << r->daemon_err;
    ASSERT_FALSE(r->state_hash.empty());
    EXPECT_NE(r->daemon_err.find("every controller has left"), std::string::npos);
  }
  EXPECT_EQ(first.state_hash, second.state_hash);

  // The mission (config/missions/dive-turn-surface.yaml) holds 5 m: the
  // autopilot's own account of its depth error in the hold phases, from the
  // depth sensor it steers by, within 0.3 m RMS and 0.5 m at worst.
  ASSERT_FALSE(first.autopilot.is_discarded()) << first.controller_out;
  EXPECT_EQ(first.autopilot.dump(), second.autopilot.dump());
  const auto& depth = first.autopilot.at("depth_error_m");
  EXPECT_GT(depth.at("samples").get<int>(), 100);
  EXPECT_LT(depth.at("rms").get<double>(), 0.3) << first.autopilot.dump(2);
  EXPECT_LT(depth.at("max").get<double>(), 0.5) << first.autopilot.dump(2);

  // And by the ground truth the autopilot never saw: the CB's depth in the
  // two hold phases, after 8 s of settling, within 0.3 m of the 5 m ordered.
  std::vector<std::pair<double, double>> holds;  // sim time windows
  for (const auto& phase : first.autopilot.at("phases")) {
    const std::string name = phase.at("name");
    if (name.starts_with("hold"))
      holds.emplace_back(phase.at("start_s").get<double>() + 8.0, phase.at("end_s").get<double>());
  }
  ASSERT_EQ(holds.size(), 2u);
  std::istringstream trace(read_text(dir / "truth-a.csv"));
  std::string line;
  std::getline(trace, line);  // header: sim_time_s,tick,vehicle,x,y,z,...
  int checked = 0;
  double worst = 0;
  while (std::getline(trace, line)) {
    std::vector<std::string> f;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');)
      f.push_back(cell);
    ASSERT_GE(f.size(), 6u);
    const double t = std::stod(f[0]), z = std::stod(f[5]);
    for (const auto& [from, to] : holds) {
      if (t >= from && t <= to) {
        worst = std::max(worst, std::abs(z - 5.0));
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 1000);
  EXPECT_LT(worst, 0.3);
}

}  // namespace
}  // namespace lauv::daemon
