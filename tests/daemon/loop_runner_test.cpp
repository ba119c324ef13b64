// What the LoopRunner does with the ground truth when the trace writer falls
// behind: in fast mode it waits for the writer and loses nothing, even when a
// stop comes while it waits; in realtime mode it never waits, and counts and
// logs what it drops.
#include "lauv/daemon/loop_runner.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <thread>
#include <vector>

#include "config_text.hpp"
#include "eventually.hpp"

namespace lauv::daemon {
namespace {

using namespace std::chrono_literals;
using namespace test_support;

class LoopTruth : public ::testing::Test {
 protected:
  void make(const std::string& mode) {
    config_ = parse_daemon_config(set_key(default_config_text(), "mode:", mode), "config.yaml",
                                  LAUV_SOURCE_DIR "/config");
    sim_ = std::make_unique<Simulation>(config_, scenario_);
  }
  LoopChannels channels() { return {&samples_, &truth_, nullptr, &log_, nullptr}; }

  DaemonConfig config_;
  Scenario scenario_;
  std::unique_ptr<Simulation> sim_;
  LoopControl control_;
  platform::SpscQueue<TickSample> samples_{1 << 12};
  platform::SpscQueue<TruthSample> truth_{1};  // room for one tick of one vehicle
  LoopLog log_;
};

TEST_F(LoopTruth, FastModeStoppedWhileWaitingForTheWriterLosesNoSample) {
  make("fast");
  LoopRunner runner(config_, *sim_, control_, channels(), 0);
  std::thread loop([&] { runner.run(); });
  // Tick 1's sample fills the queue; tick 2 then waits to publish its own.
  ASSERT_TRUE(eventually([&] { return control_.ticks.load() == 1; }));
  std::this_thread::sleep_for(20ms);  // (lets it reach the wait; the outcome must not depend on it)
  control_.stop = true;

  std::vector<std::int64_t> ticks;  // what the trace writer would get
  std::thread writer([&] {
    TruthSample s;
    for (;;) {
      const bool finished = control_.finished.load();
      bool any = false;
      while (truth_.try_pop(s)) {
        ticks.push_back(s.tick);
        any = true;
      }
      if (finished && !any)
        break;
      std::this_thread::sleep_for(1ms);
    }
  });
  loop.join();
  writer.join();
  EXPECT_EQ(control_.trace_dropped.load(), 0);
  ASSERT_EQ(static_cast<std::int64_t>(ticks.size()), sim_->tick());
  for (std::size_t i = 0; i < ticks.size(); ++i)
    EXPECT_EQ(ticks[i], static_cast<std::int64_t>(i) + 1);
}

TEST_F(LoopTruth, RealtimeModeDropsAndCountsInsteadOfWaiting) {
  make("realtime");
  LoopRunner runner(config_, *sim_, control_, channels(), 5);
  std::thread loop([&] { runner.run(); });  // nobody reads the truth queue
  ASSERT_TRUE(eventually([&] { return control_.finished.load(); })) << "the loop waited";
  loop.join();
  EXPECT_EQ(sim_->tick(), 5);
  EXPECT_EQ(control_.trace_dropped.load(), 4);  // all but tick 1's
  LoopLogEvent e;
  bool logged = false;
  while (log_.pop(e))
    logged = logged || (e.kind == LoopLogKind::kTraceDropped && e.b == 1);
  EXPECT_TRUE(logged) << "the first drop was not logged";
}

}  // namespace
}  // namespace lauv::daemon
