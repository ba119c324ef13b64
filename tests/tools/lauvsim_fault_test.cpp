// `lauvsim fault` against a running lauvsimd, as an operator or a test
// script would use it: a fault announced as started, ended with --clear, a
// kind's wrong parameter refused at once (64), no daemon reported (1).
#include <gtest/gtest.h>

#include <regex>
#include <string>
#include <vector>

#include "config_text.hpp"
#include "daemon_process.hpp"
#include "test_dir.hpp"

namespace lauv {
namespace {

using namespace test_support;
using namespace std::chrono_literals;

constexpr int kDomain = 230;

RunResult lauvsim(const TestDir& dir, std::vector<std::string> args, const std::string& name) {
  LaunchOptions o;
  o.exe = LAUVSIM_EXE;
  o.name = name;
  o.args = {"fault"};
  o.args.insert(o.args.end(), args.begin(), args.end());
  DaemonProcess p(dir.path(), o);
  RunResult r;
  if (const auto s = p.wait(60s))
    r.status = *s;
  r.out = p.out();
  r.err = p.err();
  return r;
}

TEST(LauvsimFault, AFaultIsAnnouncedWhenItStartsAndEndsWhenCleared) {
  TestDir dir;
  LaunchOptions o;
  o.args = {"--config",   dir.write("config.yaml", with_dds(fast_config_text(), kDomain)).string(),
            "--speed",    "2",
            "--duration", "60"};
  DaemonProcess daemon(dir.path(), o);
  const std::string domain = std::to_string(kDomain);

  const RunResult started = lauvsim(
      dir, {"lauv_1", "fin_stuck", "--fin", "1", "--angle-deg", "4", "--domain", domain}, "start");
  ASSERT_TRUE(started.status.exited && started.status.code == 0)
      << started.status.describe() << "\n"
      << started.err;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(
      started.out, m, std::regex("lauv_1: fault ([0-9]+) \\(fin_stuck on fin1\\) started")))
      << started.out;
  const std::string id = m[1];

  const RunResult cleared = lauvsim(dir, {"lauv_1", "--clear", id, "--domain", domain}, "clear");
  ASSERT_TRUE(cleared.status.exited && cleared.status.code == 0) << cleared.err;
  EXPECT_NE(cleared.out.find("fault " + id + " (fin_stuck on fin1) ended"), std::string::npos)
      << cleared.out;

  const RunResult wrong = lauvsim(
      dir, {"lauv_1", "stuck", "--device", "depth", "--bias", "1", "--domain", domain}, "wrong");
  EXPECT_TRUE(wrong.status.exited && wrong.status.code == 64) << wrong.status.describe();
  EXPECT_NE(wrong.err.find("not a parameter of stuck"), std::string::npos) << wrong.err;

  const RunResult refused =
      lauvsim(dir, {"lauv_1", "invalid", "--device", "imu", "--domain", domain, "--timeout", "2"},
              "refused");
  EXPECT_TRUE(refused.status.exited && refused.status.code == 1) << refused.status.describe();
  EXPECT_NE(refused.err.find("did not announce"), std::string::npos) << refused.err;
  stop_and_expect_exit_0(daemon);
  EXPECT_NE(daemon.err().find("no validity flag"), std::string::npos) << daemon.err();
}

TEST(LauvsimFault, WithoutADaemonItSaysSoAndExitsOne) {
  TestDir dir;
  const RunResult r = lauvsim(dir,
                              {"lauv_1", "dropout", "--device", "depth", "--domain",
                               std::to_string(kDomain + 1), "--timeout", "0.5"},
                              "alone");
  EXPECT_TRUE(r.status.exited && r.status.code == 1) << r.status.describe();
  EXPECT_NE(r.err.find("no lauvsimd answers on domain 231"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace lauv
