// The lauvsimd binary's state hash as the check of determinism: the same
// configuration, seed and scenario print the same hash run after run and in
// the realtime and fast modes; a different seed prints a different one.
//
// Until the sensors exist, the seed reaches the state only through the ocean
// current's Gauss-Markov stream (ODE's dRandSetSeed is set too, but dWorldStep
// draws no random numbers; model/src/world.cpp). With the shipped sigma 0 the
// current is constant and every seed gives the same bits, so these runs use
// environment.current.sigma > 0.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "config_text.hpp"
#include "daemon_process.hpp"
#include "test_dir.hpp"

namespace lauv::daemon {
namespace {

using namespace test_support;

class LauvsimdDeterminism : public ::testing::Test {
 protected:
  void SetUp() override {
    config_ = dir_.write("config.yaml", with_random_current(fast_config_text()));
    scenario_ = dir_.write("scenario.yaml", kShortScenario);
  }
  // Runs to the end and returns the printed hash (checked against the JSON summary's).
  std::string hash_of(const std::vector<std::string>& extra, const std::string& mode = "fast",
                      const std::string& duration = "20") {
    std::vector<std::string> args{"--config",       config_.string(),
                                  "--scenario",     scenario_.string(),
                                  "--mode",         mode,
                                  "--duration",     duration,
                                  "--json-summary", (dir_ / "summary.json").string()};
    args.insert(args.end(), extra.begin(), extra.end());
    const RunResult r = run_lauvsimd(dir_.path(), args, "run" + std::to_string(++runs_));
    EXPECT_TRUE(r.status.exited && r.status.code == 0) << r.status.describe() << "\n" << r.err;
    const std::string hash = state_hash_of(r.out);
    EXPECT_EQ(hash.size(), 16u) << r.out;
    const auto summary = nlohmann::json::parse(read_text(dir_ / "summary.json"), nullptr, false);
    EXPECT_FALSE(summary.is_discarded());
    if (!summary.is_discarded()) {
      EXPECT_EQ(summary.value("state_hash", ""), hash);
      EXPECT_EQ(summary.value("mode", ""), mode);
    }
    return hash;
  }

  TestDir dir_;
  std::filesystem::path config_, scenario_;
  int runs_ = 0;
};

TEST_F(LauvsimdDeterminism, SameSeedSameHash) {
  const std::string a = hash_of({"--seed", "7"});
  const std::string b = hash_of({"--seed", "7"});
  EXPECT_EQ(a, b);
}

TEST_F(LauvsimdDeterminism, DifferentSeedDifferentHash) {
  const std::string a = hash_of({"--seed", "7"});
  const std::string b = hash_of({"--seed", "8"});
  EXPECT_NE(a, b) << "the seed does not reach the current's random stream";
}

TEST_F(LauvsimdDeterminism, SeedInTheFileActsLikeTheSeedOption) {
  const std::string from_option = hash_of({"--seed", "8"});
  config_ =
      dir_.write("config.yaml", set_key(with_random_current(fast_config_text()), "seed:", "8"));
  EXPECT_EQ(hash_of({}), from_option);
}

TEST_F(LauvsimdDeterminism, RealtimeRunHashesLikeAFastRun) {
  // 2 s at 100 Hz; as root the loop gets SCHED_FIFO and locked memory, and
  // elsewhere it runs degraded (the shipped realtime: degrade): the bits must
  // not depend on either.
  const std::string realtime = hash_of({"--seed", "7"}, "realtime", "2");
  const std::string fast = hash_of({"--seed", "7"}, "fast", "2");
  EXPECT_EQ(realtime, fast);
  EXPECT_NE(fast, hash_of({"--seed", "7"}, "fast", "1.99")) << "the hash covers every tick";
}

TEST_F(LauvsimdDeterminism, EveryKindOfFaultHashesAlikeInRealtimeAndFast) {
  scenario_ = dir_.write("scenario.yaml", kEveryFaultScenario);
  const std::string realtime = hash_of({"--seed", "7"}, "realtime", "2");
  const std::string fast = hash_of({"--seed", "7"}, "fast", "2");
  EXPECT_EQ(realtime, fast);
  scenario_ = dir_.write("scenario.yaml", kShortScenario);
  EXPECT_NE(fast, hash_of({"--seed", "7"}, "fast", "2")) << "the faults act on the run";
}

}  // namespace
}  // namespace lauv::daemon
