// Real-time refused by the kernel, handled as configured: lauvsimd runs as
// user nobody (no capabilities) with RLIMIT_RTPRIO 0 and a 64 KiB
// RLIMIT_MEMLOCK, so SCHED_FIFO and mlockall are refused for real. With
// loop.realtime: required it exits 1 saying what was refused and what to do;
// with degrade it runs, exits 0 and says DEGRADED. Needs root to drop to
// nobody (the launcher does it between fork and exec, so setpriv is not needed).
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "config_text.hpp"
#include "daemon_process.hpp"
#include "test_dir.hpp"

namespace lauv::daemon {
namespace {

namespace fs = std::filesystem;
using namespace test_support;

// True if user nobody can reach and run `file`: every folder above it is
// searchable by others and the file is readable and executable by others.
bool usable_by_others(const fs::path& file) {
  struct stat st {};
  if (stat(file.c_str(), &st) != 0 || (st.st_mode & (S_IROTH | S_IXOTH)) != (S_IROTH | S_IXOTH))
    return false;
  for (fs::path p = file.parent_path(); !p.empty(); p = p.parent_path()) {
    if (stat(p.c_str(), &st) != 0 || (st.st_mode & S_IXOTH) == 0)
      return false;
    if (p == p.root_path())
      break;
  }
  return true;
}

class LauvsimdRealtimeRefused : public ::testing::Test {
 protected:
  void SetUp() override {
    if (geteuid() != 0)
      GTEST_SKIP() << "needs root to run lauvsimd as nobody without capabilities";
    // Everything nobody reads is in this folder: the configuration, a copy of
    // the vehicle file and, if the build tree is closed to others, the binary.
    fs::permissions(dir_.path(), fs::perms::all);
    vehicle_ = dir_.write("lauv.yaml", read_text(kVehicleFile));
    exe_ = LAUVSIMD_EXE;
    if (!usable_by_others(exe_)) {
      exe_ = dir_ / "lauvsimd";
      fs::copy_file(LAUVSIMD_EXE, exe_);
      fs::permissions(exe_, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                                fs::perms::others_read | fs::perms::others_exec);
    }
  }

  // Runs 1 s of realtime mode as nobody with the limits that make the kernel refuse.
  std::unique_ptr<DaemonProcess> run(const std::string& requirement, bool lock_memory) {
    std::string text = replace_once(default_config_text(), kVehicleFile, vehicle_.string());
    text = set_key(text, "  realtime:", requirement);
    text = set_key(text, "  lock_memory:", lock_memory ? "true" : "false");
    LaunchOptions o;
    o.exe = exe_;
    o.as_nobody = true;
    o.limits = {{RLIMIT_RTPRIO, 0}, {RLIMIT_MEMLOCK, 64 * 1024}};
    o.args = {"--config",       dir_.write("config.yaml", text).string(),
              "--mode",         "realtime",
              "--duration",     "1",
              "--json-summary", (dir_ / "summary.json").string()};
    auto p = std::make_unique<DaemonProcess>(dir_.path(), o);
    EXPECT_TRUE(p->wait()) << "did not finish";
    EXPECT_EQ(p->err().find("test launcher"), std::string::npos) << p->err();
    return p;
  }

  TestDir dir_;
  fs::path vehicle_, exe_;
};

TEST_F(LauvsimdRealtimeRefused, RequiredWithoutSchedFifoExitsUnavailableAndSaysWhatToDo) {
  auto p = run("required", false);
  const auto status = p->poll();
  ASSERT_TRUE(status);
  EXPECT_TRUE(status->exited && status->code == 69) << status->describe() << "\n" << p->err();
  const std::string err = p->err();
  for (const char* what :
       {"SCHED_FIFO", "RLIMIT_RTPRIO is 0", "LimitRTPRIO", "CAP_SYS_NICE", "refusing to start"}) {
    EXPECT_NE(err.find(what), std::string::npos) << what << "\n" << err;
  }
  EXPECT_EQ(state_hash_of(p->out()), "") << "it ran";
}

TEST_F(LauvsimdRealtimeRefused, RequiredWithoutMemoryLockExitsUnavailableAndSaysWhatToDo) {
  auto p = run("required", true);
  const auto status = p->poll();
  ASSERT_TRUE(status);
  EXPECT_TRUE(status->exited && status->code == 69) << status->describe() << "\n" << p->err();
  const std::string err = p->err();
  EXPECT_NE(err.find("real-time refused: cannot lock memory with mlockall"), std::string::npos)
      << err;
  // Sanitizer builds too: below the limit they leave the refusal to the kernel.
  for (const char* what : {"RLIMIT_MEMLOCK is 65536 bytes", "LimitMEMLOCK", "CAP_IPC_LOCK"})
    EXPECT_NE(err.find(what), std::string::npos) << what << "\n" << err;
  EXPECT_NE(err.find("loop.realtime is 'required': refusing to start"), std::string::npos) << err;
  EXPECT_EQ(state_hash_of(p->out()), "") << "it ran";
}

TEST_F(LauvsimdRealtimeRefused, DegradeRunsAndSaysDegraded) {
  auto p = run("degrade", true);
  const auto status = p->poll();
  ASSERT_TRUE(status);
  EXPECT_TRUE(status->exited && status->code == 0) << status->describe() << "\n" << p->err();
  const std::string err = p->err();
  EXPECT_NE(err.find("running DEGRADED"), std::string::npos) << err;
  EXPECT_NE(err.find("SCHED_FIFO"), std::string::npos) << "does not say what was refused\n" << err;
  EXPECT_NE(err.find("mlockall"), std::string::npos) << err;
  const auto summary = nlohmann::json::parse(read_text(dir_ / "summary.json"), nullptr, false);
  ASSERT_FALSE(summary.is_discarded());
  EXPECT_EQ(summary.at("ticks").get<long long>(), 100);  // 1 s at 10 ms
  EXPECT_TRUE(summary.at("realtime").at("degraded").get<bool>());
  EXPECT_FALSE(summary.at("realtime").at("memory_locked").get<bool>());
  EXPECT_NE(summary.at("realtime").at("policy").get<std::string>(), "SCHED_FIFO");
  EXPECT_GE(summary.at("realtime").at("refusals").size(), 2u);
}

}  // namespace
}  // namespace lauv::daemon
