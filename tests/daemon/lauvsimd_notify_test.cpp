// lauvsimd and the systemd notify protocol, with this test as the service
// manager: a NOTIFY_SOCKET listener and WATCHDOG_USEC=200000 (a ping every
// 100 ms). READY=1 comes first, then STATUS= and WATCHDOG=1, and STOPPING=1
// after SIGTERM; WATCHDOG=1 stops while the loop is held (SIGUSR2) even though
// STATUS= goes on, and comes back when it is released; a lock-step loop that
// waits for permits is idle by design and still feeds the watchdog.
#include <gtest/gtest.h>
#include <signal.h>

#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "config_text.hpp"
#include "daemon_process.hpp"
#include "notify_listener.hpp"
#include "test_dir.hpp"

namespace lauv::daemon {
namespace {

using namespace test_support;

constexpr auto kPingInterval = 100ms;  // WATCHDOG_USEC / 2

class LauvsimdNotify : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(systemd_.bound()) << systemd_.path(); }

  // Starts an endless run with the listener as its service manager.
  std::unique_ptr<DaemonProcess> start(const std::vector<std::string>& mode_args) {
    LaunchOptions o;
    o.args = {"--config", dir_.write("config.yaml", fast_config_text()).string(), "--duration",
              "0"};
    o.args.insert(o.args.end(), mode_args.begin(), mode_args.end());
    o.env = {{"NOTIFY_SOCKET", systemd_.path()}, {"WATCHDOG_USEC", "200000"}};
    return std::make_unique<DaemonProcess>(dir_.path(), o);
  }

  // Receives until `n` WATCHDOG=1 have come; false on timeout.
  bool receive_watchdogs(int n) {
    for (int i = 0; i < n; ++i) {
      if (!systemd_.receive_until("WATCHDOG=1", kGenerousTimeout, [](const Notification&) {}))
        return false;
    }
    return true;
  }

  void stop_and_expect_exit_0(DaemonProcess& p) {
    p.signal(SIGTERM);
    EXPECT_TRUE(systemd_.receive_until("STOPPING=1", kGenerousTimeout, [](const Notification&) {}))
        << p.err();
    const auto status = p.wait();
    ASSERT_TRUE(status) << "did not stop";
    EXPECT_TRUE(status->exited && status->code == 0) << status->describe() << "\n" << p.err();
  }

  TestDir dir_;
  NotifyListener systemd_;
};

TEST_F(LauvsimdNotify, ReadyThenStatusAndWatchdogThenStopping) {
  auto p = start({"--mode", "fast", "--speed", "1"});
  const auto first = systemd_.receive(kGenerousTimeout);
  ASSERT_TRUE(first) << "nothing on NOTIFY_SOCKET\n" << p->err();
  EXPECT_TRUE(first->is("READY=1")) << first->text;

  int watchdogs = 0, statuses = 0;
  std::string status;
  const auto deadline = std::chrono::steady_clock::now() + kGenerousTimeout;
  while ((watchdogs < 3 || statuses < 1) && std::chrono::steady_clock::now() < deadline) {
    const auto n = systemd_.receive(1s);
    if (!n)
      continue;
    if (n->is("WATCHDOG=1")) {
      ++watchdogs;
    } else if (n->starts_with("STATUS=")) {
      ++statuses;
      status = n->text;
    } else {
      ADD_FAILURE() << "unexpected while running: " << n->text;
    }
  }
  EXPECT_GE(watchdogs, 3);
  ASSERT_GE(statuses, 1);
  EXPECT_EQ(status.rfind("STATUS=t=", 0), 0u) << status;
  EXPECT_NE(status.find(" ticks="), std::string::npos) << status;
  stop_and_expect_exit_0(*p);
}

TEST_F(LauvsimdNotify, WatchdogStopsWhileTheLoopIsHeldAndResumesOnRelease) {
  auto p = start({"--mode", "fast", "--speed", "1"});
  ASSERT_TRUE(systemd_.receive_until("READY=1", kGenerousTimeout, [](const Notification&) {}));
  ASSERT_TRUE(receive_watchdogs(2)) << p->err();

  p->signal(SIGUSR2);
  const std::string held = "loop held at tick ";
  ASSERT_TRUE(p->wait_for_log(held)) << p->err();
  const std::string err = p->err();
  const std::string tick = std::to_string(std::atoll(err.c_str() + err.find(held) + held.size()));
  // The supervisor says when it first declines to feed the watchdog at that
  // tick; every WATCHDOG=1 it sent before is then already queued on the
  // socket. Drop those. (Matching the tick ignores a report of a loop that
  // was merely slow before the hold.)
  ASSERT_TRUE(p->wait_for_log("loop stalled at tick " + tick + ": not feeding the watchdog"))
      << p->err();
  while (systemd_.receive(0ms)) {
  }
  // More than 3 ping intervals (and until STATUS= has shown the supervisor
  // alive twice) without one WATCHDOG=1.
  const auto held_from = std::chrono::steady_clock::now();
  int statuses = 0;
  while (std::chrono::steady_clock::now() - held_from < 4 * kPingInterval || statuses < 2) {
    if (std::chrono::steady_clock::now() - held_from > kGenerousTimeout) {
      ADD_FAILURE() << "no STATUS= while held";
      break;
    }
    const auto n = systemd_.receive(kPingInterval);
    if (!n)
      continue;
    EXPECT_FALSE(n->is("WATCHDOG=1")) << "fed the watchdog while the loop was held";
    statuses += n->starts_with("STATUS=") ? 1 : 0;
  }

  p->signal(SIGUSR2);
  EXPECT_TRUE(receive_watchdogs(1)) << "no WATCHDOG=1 after the release\n" << p->err();
  EXPECT_TRUE(p->wait_for_log("loop released at tick")) << p->err();
  stop_and_expect_exit_0(*p);
}

TEST_F(LauvsimdNotify, LockstepLoopWaitingForPermitsStillFeedsTheWatchdog) {
  // No controller grants permits yet, so the loop waits at tick 0 by design.
  auto p = start({"--mode", "lockstep", "--json-summary", (dir_ / "summary.json").string()});
  ASSERT_TRUE(systemd_.receive_until("READY=1", kGenerousTimeout, [](const Notification&) {}));
  EXPECT_TRUE(receive_watchdogs(4)) << p->err();
  stop_and_expect_exit_0(*p);
  const auto summary = nlohmann::json::parse(read_text(dir_ / "summary.json"), nullptr, false);
  ASSERT_FALSE(summary.is_discarded());
  EXPECT_EQ(summary.at("ticks").get<long long>(), 0) << "the loop was not waiting for permits";
}

TEST_F(LauvsimdNotify, MalformedWatchdogUsecIsAConfigurationError) {
  LaunchOptions o;
  o.args = {"--config", dir_.write("config.yaml", fast_config_text()).string(), "--duration", "1"};
  o.env = {{"NOTIFY_SOCKET", systemd_.path()}, {"WATCHDOG_USEC", "soon"}};
  DaemonProcess p(dir_.path(), o);
  const auto status = p.wait();
  ASSERT_TRUE(status);
  EXPECT_TRUE(status->exited && status->code == 78) << status->describe();
  EXPECT_NE(p.err().find("WATCHDOG_USEC='soon'"), std::string::npos) << p.err();
  EXPECT_FALSE(systemd_.receive(0ms)) << "notified although it did not start";
}

}  // namespace
}  // namespace lauv::daemon
