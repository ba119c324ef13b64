// The real lauvsim-autopilot process over DDS. A stand-in for the daemon's
// side of the lock-step protocol runs model::World in the test: per tick it
// publishes the vehicle's sensor samples, then the clock; it waits for the
// controller's acknowledgement of that tick and for the commands it names,
// applies them and steps. (The cross-process test against lauvsimd itself
// joins tests/daemon once the daemon's DDS side is in.) Also: the exit codes
// for no data, a bad mission and bad usage.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "closed_loop_harness.hpp"
#include "lauv/dds/endpoint.hpp"
#include "lauv/drivers/topic_catalogue.hpp"

extern char** environ;

namespace lauv::autopilot {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

const char* kShortMission = R"(name: short
settle_time: 3
phases:
  - {name: dive, speed: 1.5, depth: 2.0, heading_deg: 0, until: depth_reached, timeout: 30}
  - {name: hold, speed: 1.5, depth: 2.0, heading_deg: 0, duration: 8, score: true}
  - {name: surface, speed: 1.5, depth: 0.0, heading_deg: 0, until: surfaced, timeout: 30}
)";

fs::path temp_dir() {
  fs::path d =
      fs::temp_directory_path() / ("lauv_autopilot_test_" + std::to_string(::getpid()) + "_" +
                                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
  fs::create_directories(d);
  return d;
}

std::string read_text(const fs::path& p) {
  std::ifstream f(p);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

struct Child {
  pid_t pid = -1;
  int status = 0;
  bool exited = false;
  bool poll() {
    if (!exited && ::waitpid(pid, &status, WNOHANG) == pid)
      exited = true;
    return exited;
  }
  int wait() {
    if (!exited && ::waitpid(pid, &status, 0) == pid)
      exited = true;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
};

Child spawn(const std::vector<std::string>& args, const fs::path& out, const fs::path& err) {
  std::vector<char*> argv;
  std::string exe = LAUVSIM_AUTOPILOT_EXE;
  argv.push_back(exe.data());
  std::vector<std::string> copy = args;
  for (std::string& a : copy)
    argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  Child c;
  EXPECT_EQ(posix_spawn(&c.pid, exe.c_str(), &fa, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&fa);
  return c;
}

int run_to_end(const std::vector<std::string>& args, const fs::path& dir) {
  Child c = spawn(args, dir / "out.txt", dir / "err.txt");
  return c.wait();
}

template <class T>
void stamp(T& m, const char* vehicle, std::int64_t t_ns) {
  std::strncpy(m.header.vehicle, vehicle, sizeof m.header.vehicle - 1);
  m.header.sim_time_ns = t_ns;
}

struct LockstepRun {
  int exit_code = -1;
  std::int64_t ticks = 0;
  std::uint64_t command_hash = 0xCBF29CE484222325ULL;  // the command in force at each tick
  nlohmann::json summary;
  std::string err;
};

// The daemon's side of lock-step, for one vehicle "lauv_1" and controller "autopilot".
LockstepRun run_lockstep(std::uint32_t domain, const fs::path& dir) {
  LockstepRun run;
  fs::create_directories(dir);
  const fs::path mission = dir / "short.yaml";
  std::ofstream(mission) << kShortMission;
  dds::DomainConfig dc;
  dc.domain_id = domain;
  dds::Participant p(dc);
  const dds::QosOptions q{.reliable_sensors = true};
  using K = dds::StreamKind;
  dds::Writer<lauv_msg_SimClock> clock(p, drivers::topic::kClock, K::kLatched);
  dds::Writer<lauv_msg_Imu> imu(p, "lauv_1/imu", K::kSensor, q);
  dds::Writer<lauv_msg_DepthSensor> depth(p, "lauv_1/depth", K::kSensor, q);
  dds::Writer<lauv_msg_ThrusterState> thr_state(p, "lauv_1/thruster/state", K::kSensor, q);
  dds::Reader<lauv_msg_ThrusterCommand> thr_cmd(p, "lauv_1/thruster/command", K::kCommand);
  dds::Reader<lauv_msg_FinCommand> fin_cmd(p, "lauv_1/fins/command", K::kCommand);
  dds::Reader<lauv_msg_LockstepAck> acks(p, drivers::topic::kLockstepAck, K::kProtocol);

  const model::VehicleParams params =
      model::load_vehicle_file(std::string(LAUV_SOURCE_DIR) + "/config/vehicles/lauv.yaml");
  model::World world(model::WorldConfig{});
  model::VehicleState start;
  start.position = model::Vector3(0, 0, 0.5);
  const model::VehicleId id = world.add_vehicle("lauv_1", params, start);
  const std::int64_t period_ns = 10'000'000;

  Child child =
      spawn({"--lockstep", "--domain", std::to_string(domain), "--mission", mission.string(),
             "--json-summary", (dir / "summary.json").string(), "--data-timeout", "30"},
            dir / "out.txt", dir / "err.txt");
  if (child.pid <= 0)
    return run;
  // Tick 0 only once the controller has registered (ack of tick −1): it sends
  // that when its readers have matched ours, so no sample is lost to discovery.
  const auto deadline = Clock::now() + std::chrono::seconds(30);
  for (bool registered = false; !registered && Clock::now() < deadline && !child.poll();) {
    lauv_msg_LockstepAck a{};
    while (acks.take_one(a))
      registered = registered || (a.tick == -1 && std::string(a.controller) == "autopilot");
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }

  std::uint64_t thr_seq = 0, fin_seq = 0;
  model::ActuatorCommand cmd;
  for (std::int64_t k = 0; k < 20000; ++k) {
    const std::int64_t t = k * period_ns;
    const model::VehicleState& s = world.state(id);
    const model::Vector3 e = model::euler_from_quaternion(s.attitude);
    lauv_msg_Imu mi{};
    stamp(mi, "lauv_1", t);
    for (int i = 0; i < 3; ++i) {
      mi.angular_velocity[i] = s.nu[3 + i];
      mi.attitude[i] = e[i];
    }
    mi.heading = std::fmod(e[2] + 2 * M_PI, 2 * M_PI);
    imu.write(mi);
    lauv_msg_DepthSensor md{};
    stamp(md, "lauv_1", t);
    md.depth = s.position.z();
    depth.write(md);
    lauv_msg_ThrusterState mt{};
    stamp(mt, "lauv_1", t);
    mt.rpm = world.actuator_state(id).rpm;
    thr_state.write(mt);
    lauv_msg_SimClock c{};
    stamp(c, "", t);
    c.tick = k;
    c.period_ns = period_ns;
    c.mode = lauv_msg_RUN_LOCKSTEP;
    clock.write(c);

    // The acknowledgement of tick k, then the commands it names.
    bool acked = false;
    std::uint64_t want_thr = 0, want_fin = 0;
    const auto tick_deadline = Clock::now() + std::chrono::seconds(30);
    while (Clock::now() < tick_deadline) {
      lauv_msg_LockstepAck a{};
      while (acks.take_one(a)) {
        if (a.tick == k && std::string(a.controller) == "autopilot") {
          acked = true;
          want_thr = a.thruster_seq;
          want_fin = a.fin_seq;
        }
      }
      lauv_msg_ThrusterCommand tc{};
      while (thr_cmd.take_one(tc)) {
        thr_seq = tc.header.seq;
        cmd.thruster = tc.command;
      }
      lauv_msg_FinCommand fc{};
      while (fin_cmd.take_one(fc)) {
        fin_seq = fc.header.seq;
        for (int i = 0; i < 4; ++i) {
          cmd.fin_angle[static_cast<std::size_t>(i)] = fc.angle[i];
        }
      }
      if (acked && thr_seq >= want_thr && fin_seq >= want_fin)
        break;
      if (child.poll())
        break;
      std::this_thread::sleep_for(std::chrono::microseconds(50));
    }
    if (!acked)
      break;  // the controller is done (or gone)
    // What the step of tick k is driven by: the run's reproducible record.
    testing::fnv(run.command_hash, static_cast<double>(k));
    testing::fnv(run.command_hash, cmd.thruster);
    for (double f : cmd.fin_angle)
      testing::fnv(run.command_hash, f);
    world.set_command(id, cmd);
    world.step();
    run.ticks = k + 1;
  }
  run.exit_code = child.wait();
  run.err = read_text(dir / "err.txt");
  if (fs::exists(dir / "summary.json"))
    run.summary = nlohmann::json::parse(read_text(dir / "summary.json"));
  return run;
}

TEST(AutopilotProcess, FliesAShortMissionInLockstepReproducibly) {
  const fs::path dir = temp_dir();
  const LockstepRun a = run_lockstep(191, dir / "a");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(a.summary["result"], "complete");
  EXPECT_EQ(a.summary["mode"], "lockstep");
  EXPECT_LT(a.summary["depth_error_m"]["rms"].get<double>(), 0.3);
  EXPECT_GT(a.summary["depth_error_m"]["samples"].get<int>(), 40);  // 8 s − 3 s at 10 Hz
  // One ack per tick 0..last, the last for the tick it finished at (then stepped by us).
  EXPECT_EQ(a.summary["lockstep"]["acks"].get<std::int64_t>(), a.ticks);
  EXPECT_EQ(a.summary["lockstep"]["last_tick"].get<std::int64_t>(), a.ticks - 1);
  // 10 Hz at 100 Hz ticks: one thruster command per 10 ticks (plus the final neutral one).
  const auto steps = a.summary["control_steps"].get<std::int64_t>();
  EXPECT_NEAR(static_cast<double>(steps), static_cast<double>(a.ticks) / 10.0, 2.0);
  EXPECT_EQ(a.summary["topics"]["lauv_1/imu"]["lost"].get<int>(), 0);

  const LockstepRun b = run_lockstep(192, dir / "b");
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(a.ticks, b.ticks);
  EXPECT_EQ(a.command_hash, b.command_hash);
  EXPECT_EQ(a.summary["mission_time_s"], b.summary["mission_time_s"]);
  EXPECT_EQ(a.summary["depth_error_m"], b.summary["depth_error_m"]);
  fs::remove_all(dir);
}

TEST(AutopilotProcess, NoDataExitsOneNamingTheSilentTopics) {
  const fs::path dir = temp_dir();
  const int rc =
      run_to_end({"--domain", "193", "--mission",
                  std::string(LAUV_SOURCE_DIR) + "/config/missions/dive-turn-surface.yaml",
                  "--data-timeout", "0.5", "--vehicle", "lauv_7"},
                 dir);
  EXPECT_EQ(rc, 1);
  const std::string err = read_text(dir / "err.txt");
  for (const char* t : {"lauv_7/imu", "lauv_7/depth", "lauv_7/thruster/state"})
    EXPECT_NE(err.find(t), std::string::npos) << err;
  fs::remove_all(dir);
}

TEST(AutopilotProcess, BadMissionExits78AndBadUsage64) {
  const fs::path dir = temp_dir();
  std::ofstream(dir / "bad.yaml") << "phases:\n  - {name: x, speed: 1, depth: 1, heading_deg: 0, "
                                     "duration: 5, colour: red}\n";
  EXPECT_EQ(run_to_end({"--mission", (dir / "bad.yaml").string()}, dir), 78);
  const std::string err = read_text(dir / "err.txt");
  EXPECT_NE(err.find("bad.yaml:2"), std::string::npos) << err;
  EXPECT_NE(err.find("phases[0].colour"), std::string::npos) << err;
  EXPECT_EQ(run_to_end({"--mission", (dir / "bad.yaml").string(), "--control-rate", "0"}, dir), 64);
  EXPECT_EQ(run_to_end({}, dir), 64);  // --mission is required
  EXPECT_EQ(run_to_end({"--mission", "m.yaml", "--vehicle", "lauv-1"}, dir), 64);
  fs::remove_all(dir);
}

// The controller file: a gain of the wrong sign and a mission naming a
// missing controller file are bad files (78), at their line and key; a good
// --controller wins over the mission's key, and the start-up line says so.
TEST(AutopilotProcess, BadControllerFileExits78AndTheOptionWinsOverTheMission) {
  const fs::path dir = temp_dir();
  const std::string shipped =
      read_text(std::string(LAUV_SOURCE_DIR) + "/config/missions/lauv-controller.yaml");
  std::string bad = shipped;
  const std::size_t at = bad.find("  kp: 0.4");  // roll
  ASSERT_NE(at, std::string::npos);
  bad.replace(at, 9, "  kp: -0.4");
  std::ofstream(dir / "bad-controller.yaml") << bad;
  const std::string mission =
      std::string(LAUV_SOURCE_DIR) + "/config/missions/dive-turn-surface.yaml";
  EXPECT_EQ(
      run_to_end({"--mission", mission, "--controller", (dir / "bad-controller.yaml").string()},
                 dir),
      78);
  std::string err = read_text(dir / "err.txt");
  const auto line =
      1 + std::count(bad.begin(), bad.begin() + static_cast<std::ptrdiff_t>(at), '\n');
  EXPECT_NE(err.find("bad-controller.yaml:" + std::to_string(line) + ": roll.kp: must be >= 0"),
            std::string::npos)
      << err;

  std::ofstream(dir / "m.yaml") << "controller: missing.yaml\n"
                                   "phases:\n  - {name: x, speed: 1, depth: 1, heading_deg: 0, "
                                   "duration: 5}\n";
  EXPECT_EQ(run_to_end({"--mission", (dir / "m.yaml").string()}, dir), 78);
  err = read_text(dir / "err.txt");
  EXPECT_NE(err.find("m.yaml:1: controller: cannot read the controller file"), std::string::npos)
      << err;

  std::ofstream(dir / "good.yaml") << "name: other\n";
  EXPECT_EQ(run_to_end({"--domain", "194", "--mission", (dir / "m.yaml").string(), "--controller",
                        (dir / "good.yaml").string(), "--data-timeout", "0.2"},
                       dir),
            78)
      << "the mission's missing file is still a bad mission";
  EXPECT_EQ(run_to_end({"--domain", "194", "--mission", mission, "--controller",
                        (dir / "good.yaml").string(), "--data-timeout", "0.2"},
                       dir),
            1);  // no data: it got as far as flying
  err = read_text(dir / "err.txt");
  EXPECT_NE(err.find("controller 'other': gains from " + (dir / "good.yaml").string()),
            std::string::npos)
      << err;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace lauv::autopilot
