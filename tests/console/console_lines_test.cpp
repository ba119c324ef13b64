// lauvsim-console between real processes, in its script form (--lines and
// --abort): lauvsimd on a vehicle domain, lauvsim-bridge to a shore domain,
// the console on the shore domain. Domains 180..184 and 186..189.
#include <gtest/gtest.h>
#include <signal.h>

#include <cstring>
#include <map>
#include <sstream>
#include <thread>

#include "dds_collector.hpp"
#include "eventually.hpp"
#include "shore_link.hpp"

namespace lauv::console {
namespace {

using namespace test_support;
using namespace std::chrono_literals;
using Fields = std::map<std::string, std::string>;

// "k=v k=v ..." of the newest complete line of `out`; empty if none.
Fields last_line(const std::string& out) {
  const std::size_t end = out.rfind('\n');
  if (end == std::string::npos)
    return {};
  const std::size_t found = end == 0 ? std::string::npos : out.rfind('\n', end - 1);
  const std::size_t begin = found == std::string::npos ? 0 : found + 1;
  std::istringstream in(out.substr(begin, end - begin));
  Fields f;
  for (std::string kv; in >> kv;) {
    const std::size_t eq = kv.find('=');
    if (eq != std::string::npos)
      f[kv.substr(0, eq)] = kv.substr(eq + 1);
  }
  return f;
}

double sim_time(const Fields& f) {
  const auto it = f.find("t");
  return it == f.end() || it->second == "-" ? -1.0 : std::stod(it->second);
}

class ConsoleLines : public ::testing::Test {
 protected:
  std::unique_ptr<DaemonProcess> start_console(std::vector<std::string> args,
                                               const std::string& name) {
    LaunchOptions o;
    o.exe = CONSOLE_EXE;
    o.name = name;
    o.args = std::move(args);
    return std::make_unique<DaemonProcess>(dir_.path(), o);
  }
  TestDir dir_;
};

// On the daemon's own domain (as beside `make run`) the console shows every
// stream the vehicle publishes, the CTD's temperature and salinity among them
// (the default water column: 18 °C and 35.70 at the surface).
TEST_F(ConsoleLines, ShowsTheCtdOnTheDaemonsDomain) {
  constexpr int kDomain = 184;
  auto d = start_shore_daemon(dir_, shore_daemon_text(kDomain));
  auto c = start_console({"--lines", "--domain", std::to_string(kDomain)}, "console-ctd");
  ASSERT_TRUE(eventually(
      [&] {
        Fields f = last_line(c->out());
        return f["vehicle"] == "lauv_1" && f["temp"] != "-" && !f["temp"].empty();
      },
      30s))
      << c->out() << c->err();
  const Fields f = last_line(c->out());
  EXPECT_NEAR(std::stod(f.at("temp")), 18.0, 0.1) << c->out();
  EXPECT_NEAR(std::stod(f.at("sal")), 35.70, 0.05) << c->out();
  kill_and_reap(*c);
  stop_and_expect_exit_0(*d);
}

// A killed console leaves the daemon and the bridge running and a new one
// picks the view up; a killed bridge turns the running console's streams
// stale, and a new bridge makes them fresh again, with nothing restarted on
// the vehicle.
TEST_F(ConsoleLines, ViewResumesAfterTheConsoleOrTheBridgeIsKilled) {
  constexpr int kVehicle = 180, kShore = 181;
  auto d = start_shore_daemon(dir_, shore_daemon_text(kVehicle));
  auto b = start_bridge(dir_, shore_bridge_text(), kVehicle, kShore, {}, "bridge-1");
  const std::vector<std::string> args{"--lines", "--domain", std::to_string(kShore)};
  auto fresh_after = [](DaemonProcess& c, double t) {
    Fields f = last_line(c.out());
    return f["vehicle"] == "lauv_1" && f["stale"] == "none" && f["thruster"] == "IDLE" &&
           f["depth"] != "-" && sim_time(f) > t;
  };

  auto c1 = start_console(args, "console-1");
  ASSERT_TRUE(eventually([&] { return fresh_after(*c1, 0.0); }, 30s)) << c1->out() << c1->err();
  const double t1 = sim_time(last_line(c1->out()));
  kill_and_reap(*c1);
  std::this_thread::sleep_for(1s);
  ASSERT_FALSE(d->poll()) << "lauvsimd ended with the console: " << d->err();
  ASSERT_FALSE(b->poll()) << "the bridge ended with the console: " << b->err();

  auto c2 = start_console(args, "console-2");
  ASSERT_TRUE(eventually([&] { return fresh_after(*c2, t1); }, 30s)) << c2->out() << c2->err();

  kill_and_reap(*b);
  ASSERT_TRUE(eventually(
      [&] { return last_line(c2->out())["stale"].find("truth") != std::string::npos; }, 30s))
      << c2->out();
  const double t2 = sim_time(last_line(c2->out()));
  ASSERT_FALSE(c2->poll()) << "the console ended with the bridge: " << c2->err();
  ASSERT_FALSE(d->poll()) << "lauvsimd ended with the bridge: " << d->err();

  auto b2 = start_bridge(dir_, shore_bridge_text(), kVehicle, kShore, {}, "bridge-2");
  ASSERT_TRUE(eventually([&] { return fresh_after(*c2, t2); }, 30s)) << c2->out() << b2->err();
  stop_and_expect_exit_0(*c2);
  stop_and_expect_exit_0(*b2);
  stop_and_expect_exit_0(*d);
}

// `lauvsim-console --abort` on the shore domain: the bridge carries it to the
// vehicle, the thruster driver stops the propeller although the controller
// keeps commanding it, and the console exits 0 once the vehicle confirms.
TEST_F(ConsoleLines, AbortFromTheShoreStopsTheThruster) {
  constexpr int kVehicle = 182, kShore = 183;
  dds::Participant vehicle(test_domain(kVehicle));
  Collector<lauv_msg_ThrusterState> state(vehicle, "lauv_1/thruster/state");
  dds::Writer<lauv_msg_ThrusterCommand> cmd(vehicle, "lauv_1/thruster/command",
                                            dds::StreamKind::kCommand);
  auto d = start_shore_daemon(dir_, shore_daemon_text(kVehicle));
  auto b = start_bridge(dir_, shore_bridge_text(), kVehicle, kShore);
  ASSERT_TRUE(eventually([&] { return cmd.matched() > 0; }, 30s)) << d->err();

  // A jthread: a failed ASSERT below leaves the test, and the controller
  // stops and is joined on the way out.
  std::jthread controller([&](std::stop_token stop) {  // 10 Hz, inside the 0.5 s failsafe timeout
    lauv_msg_ThrusterCommand c{};
    std::strncpy(c.header.vehicle, "lauv_1", sizeof c.header.vehicle - 1);
    c.command = 0.8;
    while (!stop.stop_requested()) {
      cmd.write(c);
      std::this_thread::sleep_for(100ms);
    }
  });
  ASSERT_TRUE(eventually(
      [&] {
        const auto s = state.samples();
        return !s.empty() && s.back().mode == lauv_msg_ACTUATOR_ACTIVE && s.back().rpm > 500;
      },
      30s))
      << d->err();
  const double running_rpm = state.samples().back().rpm;

  auto a = start_console({"--abort", "lauv_1", "--domain", std::to_string(kShore), "--reason",
                          "abort from the shore (test)"},
                         "console-abort");
  const auto s = a->wait();
  ASSERT_TRUE(s) << "the abort did not finish";
  EXPECT_TRUE(s->exited && s->code == 0) << s->describe() << "\n" << a->out() << a->err();
  EXPECT_NE(a->out().find("abort lauv_1: confirmed, thruster ABORTED"), std::string::npos)
      << a->out();
  // The operator is told the bridge was there (its one reader of the abort),
  // not the count of a writer that had not matched yet.
  EXPECT_NE(a->err().find("abort of 'lauv_1': 1 reader(s) matched"), std::string::npos) << a->err();
  EXPECT_EQ(a->err().find("NO BRIDGE"), std::string::npos) << a->err();
  EXPECT_TRUE(d->wait_for_log("ABORT received (abort from the shore (test))")) << d->err();
  ASSERT_TRUE(eventually(
      [&] {
        const auto last = state.samples().back();
        return last.mode == lauv_msg_ACTUATOR_ABORTED && last.command == 0.0 &&
               last.rpm < 0.05 * running_rpm;
      },
      30s))
      << "rpm " << state.samples().back().rpm << " of " << running_rpm;
  controller.request_stop();
  controller.join();
  ASSERT_FALSE(d->poll()) << d->err();
  stop_and_expect_exit_0(*b);
  stop_and_expect_exit_0(*d);
}

// No bridge on the shore domain: the console says so, once matching had its
// time, and exits 1 at the timeout saying so again.
TEST_F(ConsoleLines, AnAbortWithoutABridgeSaysThereIsNone) {
  constexpr int kShore = 186;
  auto a = start_console(
      {"--abort", "lauv_1", "--domain", std::to_string(kShore), "--abort-timeout", "4"},
      "console-no-bridge");
  const auto s = a->wait();
  ASSERT_TRUE(s) << "the abort did not finish";
  EXPECT_TRUE(s->exited && s->code == 1) << s->describe();
  EXPECT_NE(a->err().find("abort of 'lauv_1': NO BRIDGE: no reader of the abort matched; the "
                          "abort waits for one"),
            std::string::npos)
      << a->err();
  EXPECT_NE(a->out().find("abort lauv_1: NOT confirmed after 4 s; NO BRIDGE"), std::string::npos)
      << a->out();
}

// A bridge killed while the abort waits for its confirmation stays matched
// until its participant's lease ends (10 s): meanwhile the console says
// that the vehicle has gone quiet, and then that the reader has gone.
// Nothing here confirms: the test plays the vehicle's forwarded thruster
// state on the shore domain itself, and stops with the bridge.
TEST_F(ConsoleLines, AKilledBridgeIsReportedQuietThenGone) {
  constexpr int kVehicle = 187, kShore = 188;
  dds::Participant shore(test_domain(kShore));
  dds::Writer<lauv_msg_ThrusterState> forwarded(shore, "lauv_1/thruster/state",
                                                dds::StreamKind::kSensor);
  auto b = start_bridge(dir_, shore_bridge_text(), kVehicle, kShore, {}, "bridge-killed");
  std::jthread vehicle([&](std::stop_token stop) {
    lauv_msg_ThrusterState t{};
    std::strncpy(t.header.vehicle, "lauv_1", sizeof t.header.vehicle - 1);
    t.mode = lauv_msg_ACTUATOR_ACTIVE;
    while (!stop.stop_requested()) {
      forwarded.write(t);
      std::this_thread::sleep_for(200ms);
    }
  });
  auto a = start_console(
      {"--abort", "lauv_1", "--domain", std::to_string(kShore), "--abort-timeout", "15"},
      "console-bridge-killed");
  ASSERT_TRUE(eventually(
      [&] { return a->err().find("abort of 'lauv_1': 1 reader(s) matched") != std::string::npos; },
      10s))
      << a->err() << b->err();
  // The console hears the vehicle before the bridge goes.
  ASSERT_TRUE(eventually([&] { return forwarded.matched() > 0; }, 10s));
  std::this_thread::sleep_for(1s);
  kill_and_reap(*b);
  vehicle.request_stop();
  vehicle.join();
  const auto killed = std::chrono::steady_clock::now();

  const auto s = a->wait(30s);
  ASSERT_TRUE(s) << "the abort did not finish";
  const double after_kill_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - killed).count();
  EXPECT_TRUE(s->exited && s->code == 1) << s->describe();
  EXPECT_NE(a->err().find("1 reader(s) matched, but nothing heard from the vehicle for"),
            std::string::npos)
      << a->err();
  // The lease ended within the timeout (15 s, killed within the first 2 s or so).
  ASSERT_GT(after_kill_s, 11.0);
  EXPECT_NE(a->err().find("abort of 'lauv_1': NO BRIDGE any more"), std::string::npos) << a->err();
  EXPECT_NE(a->out().find("abort lauv_1: NOT confirmed after 15 s; NO BRIDGE any more"),
            std::string::npos)
      << a->out();
}

// Bad use: a clear line and exit 64 (EX_USAGE), with nothing half started.
TEST_F(ConsoleLines, RefusesBadUseWithExitCode64) {
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const std::vector<Case> cases{
      {{"--lines", "--vehicle", "lauv-1"}, "vehicle name 'lauv-1' must be"},
      {{"--abort", "_x"}, "vehicle name '_x' must be"},  // the docs: starting with a letter
      {{"--abort", "1bad"}, "vehicle name '1bad' must be"},
      {{"--lines", "--domain", "233"}, "domain id 233 is out of range 0..232"},
      {{}, "not a terminal; use --lines"},  // stdout is a file here
      {{"--lines", "--abort", "lauv_1"}, "excludes"},
      {{"--lines", "--duration", "nan"}, "'nan' is not within [0"},
      {{"--lines", "--duration", "1e10"}, "is not within"},
      {{"--lines", "--refresh", "0"}, "is not within [0.05"},
      {{"--abort", "lauv_1", "--abort-timeout", "inf"}, "is not within"},
      {{"--abort", "lauv_1", "--reason", std::string(64, 'x')}, "longer than 63 bytes"},
      {{"--no-such-option"}, "no-such-option"}};
  int i = 0;
  for (const Case& c : cases) {
    std::vector<std::string> args = c.args;
    args.insert(args.end(), {"--domain", "181"});
    auto p = start_console(args, "bad-" + std::to_string(i++));
    const auto s = p->wait();
    ASSERT_TRUE(s);
    EXPECT_TRUE(s->exited && s->code == 64) << s->describe() << " for " << c.message;
    EXPECT_NE((p->err() + p->out()).find(c.message), std::string::npos)
        << "stderr: " << p->err() << "\nstdout: " << p->out();
  }
}

// An abort nobody confirms says how long it waited as the operator gave it,
// not rounded to whole seconds. Domain 189: no vehicle there.
TEST_F(ConsoleLines, UnconfirmedAbortShowsTheTimeoutAsGiven) {
  auto a = start_console({"--abort", "lauv_1", "--abort-timeout", "0.5", "--domain", "189"},
                         "abort-timeout");
  const auto s = a->wait();
  ASSERT_TRUE(s);
  EXPECT_TRUE(s->exited && s->code == 1) << s->describe();
  EXPECT_NE(a->out().find("NOT confirmed after 0.5 s"), std::string::npos)
      << "stdout: " << a->out() << "\nstderr: " << a->err();
}

}  // namespace
}  // namespace lauv::console
