// The lock-step mechanism in-process: the gate alone (permits, waiting, stop),
// then the gate driving a LoopRunner on its own thread: N permits run exactly
// N ticks and the loop then waits, stop wakes it, and a lock-step run of K
// ticks hashes like a fast run of K ticks.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <functional>
#include <thread>

#include "config_text.hpp"
#include "eventually.hpp"
#include "lauv/daemon/lockstep_gate.hpp"
#include "lauv/daemon/loop_runner.hpp"
#include "test_dir.hpp"

namespace lauv::daemon {
namespace {

using namespace std::chrono_literals;
using namespace test_support;

TEST(LockstepGate, GrantedPermitsAreTakenWithoutWaiting) {
  LockstepGate gate;
  const std::atomic<bool> stop{false};
  gate.grant(3);
  EXPECT_EQ(gate.granted(), 3);
  for (int i = 0; i < 3; ++i)
    EXPECT_TRUE(gate.acquire(stop));
  EXPECT_FALSE(gate.waiting());
  gate.grant(0);  // nothing
  gate.grant(-2);
  EXPECT_EQ(gate.granted(), 3);
}

TEST(LockstepGate, AcquireReturnsFalseWhenStoppedWithoutPermits) {
  LockstepGate gate;
  const std::atomic<bool> stop{true};
  EXPECT_FALSE(gate.acquire(stop));
  EXPECT_FALSE(gate.waiting());
}

TEST(LockstepGate, AcquireWaitsForAGrantFromAnotherThread) {
  LockstepGate gate;
  const std::atomic<bool> stop{false};
  std::atomic<int> result{-1};
  std::thread loop([&] { result = gate.acquire(stop) ? 1 : 0; });
  ASSERT_TRUE(eventually([&] { return gate.waiting(); }));
  EXPECT_EQ(result.load(), -1);
  gate.grant(1);
  loop.join();
  EXPECT_EQ(result.load(), 1);
  EXPECT_FALSE(gate.waiting());
}

TEST(LockstepGate, WakeReleasesAWaitingAcquireOnceStopIsSet) {
  LockstepGate gate;
  std::atomic<bool> stop{false};
  std::atomic<int> result{-1};
  std::thread loop([&] { result = gate.acquire(stop) ? 1 : 0; });
  ASSERT_TRUE(eventually([&] { return gate.waiting(); }));
  stop = true;
  gate.wake();
  loop.join();
  EXPECT_EQ(result.load(), 0);
  EXPECT_FALSE(gate.waiting());
}

// A Simulation and a LoopRunner as the daemon wires them, without the daemon.
class Loop {
 public:
  Loop(const std::string& mode, std::int64_t max_ticks, const char* scenario_text = kShortScenario)
      : config_(
            parse_daemon_config(with_random_current(set_key(default_config_text(), "mode:", mode)),
                                "config.yaml", LAUV_SOURCE_DIR "/config")),
        scenario_(Scenario::parse(scenario_text, "scenario.yaml", config_.vehicles)),
        sim_(config_, scenario_),
        runner_(config_, sim_, control_, LoopChannels{&samples_, nullptr, nullptr, &log_, &gate_},
                max_ticks) {}
  ~Loop() {
    if (thread_.joinable()) {
      stop();
      thread_.join();
    }
  }
  void start() {
    thread_ = std::thread([this] { runner_.run(); });
  }
  void run_here() { runner_.run(); }
  void stop() {
    control_.stop = true;
    gate_.wake();
  }
  bool join() {
    const bool ended = eventually([this] { return control_.finished.load(); });
    if (ended)
      thread_.join();
    return ended;
  }
  LockstepGate& gate() { return gate_; }
  const LoopControl& control() const { return control_; }
  std::int64_t ticks() const { return control_.ticks.load(); }
  // Only once the loop has finished.
  const Simulation& sim() const { return sim_; }

 private:
  DaemonConfig config_;
  Scenario scenario_;
  Simulation sim_;
  LoopControl control_;
  platform::SpscQueue<TickSample> samples_{1 << 12};  // overflow is counted, not needed here
  LoopLog log_;
  LockstepGate gate_;
  LoopRunner runner_;
  std::thread thread_;
};

// Runs a lock-step loop to `ticks`, one permit at a time, as a controller would.
void run_permit_by_permit(Loop& loop, std::int64_t ticks) {
  loop.start();
  for (std::int64_t i = 1; i <= ticks; ++i) {
    loop.gate().grant(1);
    ASSERT_TRUE(eventually([&] { return loop.ticks() == i; }));
  }
  ASSERT_TRUE(loop.join()) << "the loop did not end at max_ticks";
}

// The state hash of the same configuration and scenario, stepped directly.
std::uint64_t hash_of_direct_steps(const char* scenario_text, std::int64_t ticks) {
  const DaemonConfig c = parse_daemon_config(with_random_current(default_config_text()),
                                             "config.yaml", LAUV_SOURCE_DIR "/config");
  const Scenario s = Scenario::parse(scenario_text, "scenario.yaml", c.vehicles);
  Simulation direct(c, s);
  while (direct.tick() < ticks)
    direct.step();
  return direct.state_hash().value();
}

TEST(LockstepLoop, GrantingNPermitsRunsExactlyNTicksThenWaits) {
  Loop loop("lockstep", 0);
  loop.start();
  ASSERT_TRUE(eventually([&] { return loop.gate().waiting(); }));
  EXPECT_EQ(loop.ticks(), 0);
  loop.gate().grant(5);
  ASSERT_TRUE(eventually([&] { return loop.ticks() == 5 && loop.gate().waiting(); }));
  // Waiting, not running on: the count stays at 5 however long we look.
  std::this_thread::sleep_for(50ms);
  EXPECT_EQ(loop.ticks(), 5);
  EXPECT_TRUE(loop.gate().waiting());
  loop.gate().grant(3);
  ASSERT_TRUE(eventually([&] { return loop.ticks() == 8 && loop.gate().waiting(); }));
  loop.stop();
  ASSERT_TRUE(loop.join());
  EXPECT_EQ(loop.sim().tick(), 8);
  EXPECT_EQ(loop.gate().granted(), 8);
}

TEST(LockstepLoop, StopWakesALoopWaitingForAPermit) {
  Loop loop("lockstep", 0);
  loop.start();
  ASSERT_TRUE(eventually([&] { return loop.gate().waiting(); }));
  loop.stop();
  ASSERT_TRUE(loop.join()) << "the loop kept waiting after stop";
  EXPECT_TRUE(loop.control().finished.load());
  EXPECT_EQ(loop.sim().tick(), 0);
  EXPECT_FALSE(loop.gate().waiting());
}

TEST(LockstepLoop, RunOfKTicksHashesLikeAFastRunAndDirectSteps) {
  constexpr std::int64_t kTicks = 200;  // 2 s: all of kShortScenario's commands
  Loop fast("fast", kTicks);
  fast.run_here();  // unpaced fast mode, on this thread
  ASSERT_EQ(fast.sim().tick(), kTicks);

  Loop lockstep("lockstep", kTicks);
  ASSERT_NO_FATAL_FAILURE(run_permit_by_permit(lockstep, kTicks));
  ASSERT_EQ(lockstep.sim().tick(), kTicks);

  // A third way: the same Simulation stepped directly.
  EXPECT_EQ(lockstep.sim().state_hash().value(), fast.sim().state_hash().value());
  EXPECT_EQ(fast.sim().state_hash().value(), hash_of_direct_steps(kShortScenario, kTicks));
  EXPECT_EQ(lockstep.sim().commands_applied(), 4);
}

TEST(LockstepLoop, EveryKindOfFaultHashesAlikeInLockstepFastAndDirectSteps) {
  constexpr std::int64_t kTicks = 200;  // every fault of the scenario starts, most end
  Loop fast("fast", kTicks, kEveryFaultScenario);
  fast.run_here();
  Loop lockstep("lockstep", kTicks, kEveryFaultScenario);
  ASSERT_NO_FATAL_FAILURE(run_permit_by_permit(lockstep, kTicks));

  const std::uint64_t direct = hash_of_direct_steps(kEveryFaultScenario, kTicks);
  EXPECT_EQ(lockstep.sim().state_hash().value(), fast.sim().state_hash().value());
  EXPECT_EQ(fast.sim().state_hash().value(), direct);
  EXPECT_NE(direct, hash_of_direct_steps(kShortScenario, kTicks))
      << "the actuator faults change the run";
  EXPECT_EQ(fast.sim().faults_active(), 2) << "drift and thruster_lost run to the end";
}

}  // namespace
}  // namespace lauv::daemon
