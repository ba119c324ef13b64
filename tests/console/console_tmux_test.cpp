// The interactive console, driven the way an operator drives it: in a tmux
// session (its own server socket), reading the screen with capture-pane and
// typing with send-keys. lauvsimd and lauvsim-bridge are real processes;
// this test also reads the daemon's ground truth on the vehicle domain,
// which the console never sees, to check what the screen says. Domains 218, 219.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <regex>
#include <thread>

#include "dds_collector.hpp"
#include "eventually.hpp"
#include "shore_link.hpp"

namespace lauv::console {
namespace {

using namespace test_support;
using namespace std::chrono_literals;

// A tmux server of the test's own, killed with everything in it at the end.
class Tmux {
 public:
  Tmux() : socket_("lauvsim-test-" + std::to_string(getpid())) {}
  ~Tmux() { run("kill-server"); }
  /// tmux <args>; true on exit status 0. TMUX is unset so that a test run
  /// from inside tmux still talks to this server only.
  bool run(const std::string& args) const {
    const std::string cmd =
        "env -u TMUX tmux -f /dev/null -L " + socket_ + " " + args + " >/dev/null 2>&1";
    return std::system(cmd.c_str()) == 0;
  }
  bool start(const std::string& command) const {
    return run("new-session -d -s console -x 150 -y 45 '" + command + "'");
  }
  std::string screen() const {
    const std::string cmd =
        "env -u TMUX tmux -L " + socket_ + " capture-pane -p -t console 2>/dev/null";
    std::string out;
    if (FILE* f = popen(cmd.c_str(), "r")) {
      char buf[4096];
      for (std::size_t n; (n = fread(buf, 1, sizeof buf, f)) > 0;)
        out.append(buf, n);
      pclose(f);
    }
    return out;
  }
  bool keys(const std::string& k) const { return run("send-keys -t console " + k); }

 private:
  std::string socket_;
};

struct DepthReading {
  double depth_m = 0;
  std::int64_t sim_time_ns = -1;
};

// "Depth      3.021 m (sensor), 131000 Pa   (t 12.30 s, 0.4 s ago)"
std::optional<DepthReading> depth_on(const std::string& screen) {
  static const std::regex re(
      R"(Depth\s+(-?[0-9]+\.[0-9]+) m \(sensor\), [0-9]+ Pa\s+\(t ([0-9]+\.[0-9]+) s)");
  std::smatch m;
  if (!std::regex_search(screen, m, re))
    return std::nullopt;
  // The stamp is a multiple of the 10 ms tick, printed to 0.01 s: exact.
  return DepthReading{std::stod(m[1]), std::llround(std::stod(m[2]) * 100.0) * 10'000'000};
}

// Reading the screen runs tmux: poll it every 100 ms, not every 1 ms.
constexpr auto kScreenPoll = std::chrono::milliseconds(100);

class ConsoleScreen : public ::testing::Test {
 protected:
  void SetUp() override {
    if (std::system("command -v tmux >/dev/null") != 0)
      FAIL() << "tmux is missing: scripts/install-deps installs it";
  }
  // The console in the pane, from a script that writes its exit code to
  // `rc_file` when it ends; the script ignores the SIGHUP of a closed
  // terminal so that it outlives the console (which sets its own handler).
  std::string console_command(int domain, const std::string& rc_file) const {
    const auto script = dir_.write(rc_file + ".sh", "trap '' HUP\n" + std::string(CONSOLE_EXE) +
                                                        " --domain " + std::to_string(domain) +
                                                        " --refresh 0.2 2>/dev/null\necho $? > " +
                                                        (dir_ / rc_file).string() + "\n");
    return "sh " + script.string();
  }
  std::optional<int> exit_code(const std::string& rc_file) const {
    const std::string t = read_text(dir_ / rc_file);
    if (t.empty())
      return std::nullopt;
    return std::stoi(t);
  }
  TestDir dir_;
};

// The depth the screen shows is the depth sensor's: the truth at its sample's
// tick plus the sensor's error (config/devices/lauv.yaml): a bias drawn once
// per run, σ_b = 500 Pa, plus white noise of 20 Pa with 40 Pa quantisation,
// σ_w = √(20² + 40²/12) Pa, in metres through ρ g (1000 kg/m³, 9.81 m/s²).
// Each reading is within 4 √(σ_b² + σ_w²) of the truth, and the readings'
// errors, which share the bias, lie within 2 × (5 σ_w + 0.5 mm of rounding
// to the screen's three decimals) of each other.
TEST_F(ConsoleScreen, ShowsTheSensorDepthResumesAfterARestartAndSendsTheAbort) {
  constexpr int kVehicle = 218, kShore = 219;
  constexpr double kRhoG = 1000.0 * 9.81;
  const double sigma_w = std::sqrt(20.0 * 20.0 + 40.0 * 40.0 / 12.0) / kRhoG;
  const double sigma_b = 500.0 / kRhoG;
  const double total_bound = 4.0 * std::hypot(sigma_b, sigma_w);
  const double spread_bound = 2.0 * (5.0 * sigma_w + 0.0005);
  std::vector<double> errors;

  dds::Participant vehicle(test_domain(kVehicle));
  Collector<lauv_msg_GroundTruth> truth(vehicle, "lauv_1/truth");
  std::string text = set_key(shore_daemon_text(kVehicle), "  truth_rate_hz:", "100");
  text = replace_once(text, "position: [0.0, 0.0, 0.5]", "position: [0.0, 0.0, 3.0]");
  auto d = start_shore_daemon(dir_, text);
  auto b = start_bridge(dir_, shore_bridge_text(), kVehicle, kShore);

  Tmux tmux;
  ASSERT_TRUE(tmux.start(console_command(kShore, "rc-1")));
  auto truth_depth_at = [&](std::int64_t ns) -> std::optional<double> {
    for (const auto& t : truth.samples())
      if (t.header.sim_time_ns == ns)
        return t.position[2];
    return std::nullopt;
  };
  // `count` readings, each newer than the last and each against the truth
  // at its own tick. The test's truth reader is best-effort like the
  // daemon's writer, so a reading whose tick it missed is passed over.
  auto check_readings = [&](std::int64_t after_ns, int count) -> std::int64_t {
    std::int64_t last = after_ns;
    for (int matched = 0, tries = 0; matched < count && tries < 3 * count; ++tries) {
      std::optional<DepthReading> r;
      const bool newer = eventually(
          [&] {
            r = depth_on(tmux.screen());
            return r && r->sim_time_ns > last;
          },
          30s, kScreenPoll);
      EXPECT_TRUE(newer) << tmux.screen() << d->err() << b->err();
      if (!newer)
        return last;
      last = r->sim_time_ns;
      std::optional<double> z;
      if (!eventually([&] { return (z = truth_depth_at(last)).has_value(); }, 2s, kScreenPoll))
        continue;
      EXPECT_NEAR(r->depth_m, *z, total_bound) << "at t = " << last * 1e-9 << " s";
      errors.push_back(r->depth_m - *z);
      ++matched;
    }
    return last;
  };
  const std::int64_t seen = check_readings(0, 3);

  // The operator closes the console (its terminal goes away) and opens it
  // again: the daemon and the bridge have not noticed, the view comes back.
  // Its terminal closing sends it SIGHUP: it ends with exit code 0.
  ASSERT_TRUE(tmux.run("kill-session -t console"));
  EXPECT_TRUE(eventually([&] { return exit_code("rc-1").has_value(); }, 10s, kScreenPoll));
  EXPECT_EQ(exit_code("rc-1"), 0);
  ASSERT_FALSE(d->poll()) << "lauvsimd ended with the console: " << d->err();
  ASSERT_FALSE(b->poll()) << "the bridge ended with the console: " << b->err();
  ASSERT_TRUE(tmux.start(console_command(kShore, "rc-2")));
  check_readings(seen, 2);
  ASSERT_EQ(errors.size(), 5u);
  const auto [lo, hi] = std::minmax_element(errors.begin(), errors.end());
  EXPECT_LE(*hi - *lo, spread_bound) << "errors from " << *lo << " to " << *hi << " m";

  // a, then y at the prompt: the abort goes out, the vehicle confirms it.
  ASSERT_TRUE(tmux.keys("a"));
  EXPECT_TRUE(
      eventually([&] { return tmux.screen().find("ABORT lauv_1? ") != std::string::npos; }, 10s))
      << tmux.screen();
  ASSERT_TRUE(tmux.keys("y"));
  EXPECT_TRUE(eventually(
      [&] {
        const std::string s = tmux.screen();
        return s.find("Thruster   ABORTED") != std::string::npos &&
               s.find("Abort     confirmed (thruster ABORTED)") != std::string::npos;
      },
      30s, kScreenPoll))
      << tmux.screen();
  EXPECT_TRUE(d->wait_for_log("ABORT received (operator abort (lauvsim-console))")) << d->err();

  ASSERT_TRUE(tmux.keys("q"));  // q quits (exit code 0), leaving the daemon running
  EXPECT_TRUE(eventually([&] { return exit_code("rc-2").has_value(); }, 10s, kScreenPoll));
  EXPECT_EQ(exit_code("rc-2"), 0);
  ASSERT_FALSE(d->poll()) << d->err();
  stop_and_expect_exit_0(*b);
  stop_and_expect_exit_0(*d);
}

}  // namespace
}  // namespace lauv::console
