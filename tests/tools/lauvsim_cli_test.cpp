// The lauvsim binary as a user runs it: JSON schemas, the "no equilibrium"
// entries, Routh verdicts against the printed poles, and exit codes for bad
// input (2 usage, 78 invalid vehicle file, 1 no equilibrium for stability).
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kVehicle = LAUV_SOURCE_DIR "/config/vehicles/lauv.yaml";

struct RunResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

class LauvsimCli : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "lauvsim_cli_XXXXXX").string();
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
  }
  void TearDown() override { fs::remove_all(dir_); }

  static std::string quote(const std::string& s) {
    std::string q = "'";
    for (char c : s) {
      q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    }
    return q + "'";
  }

  static std::string slurp(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }

  RunResult run(const std::vector<std::string>& args) const {
    std::string cmd = quote(LAUVSIM_EXE);
    for (const auto& a : args) {
      cmd += " " + quote(a);
    }
    cmd += " >" + quote((dir_ / "out").string()) + " 2>" + quote((dir_ / "err").string());
    const int status = std::system(cmd.c_str());
    RunResult r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(dir_ / "out");
    r.err = slurp(dir_ / "err");
    return r;
  }

  json run_json(const std::vector<std::string>& args, int expected_exit = 0) const {
    const RunResult r = run(args);
    EXPECT_EQ(r.exit_code, expected_exit) << r.err;
    try {
      return json::parse(r.out);
    } catch (const json::exception& e) {
      ADD_FAILURE() << "not JSON: " << e.what() << "\n" << r.out;
      return json::object();
    }
  }

  fs::path write_file(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }

  fs::path dir_;
};

void expect_sorted_poles(const json& poles, std::size_t n) {
  ASSERT_TRUE(poles.is_array());
  ASSERT_EQ(poles.size(), n);
  for (std::size_t i = 0; i < n; ++i) {
    ASSERT_TRUE(poles[i].is_array());
    ASSERT_EQ(poles[i].size(), 2u);
    EXPECT_TRUE(poles[i][0].is_number() && poles[i][1].is_number());
    if (i > 0) {
      EXPECT_LE(poles[i - 1][0].get<double>(), poles[i][0].get<double>());
    }
  }
}

double max_real(const json& poles) {
  double m = -1e300;
  for (const auto& p : poles) {
    m = std::max(m, p[0].get<double>());
  }
  return m;
}

TEST_F(LauvsimCli, TrimJsonHasEveryKeyOfTheSchema) {
  const json j = run_json({"trim", "--vehicle", kVehicle, "--thrust", "8.5", "--ds",
                           "-0.2:0.2:0.05", "--zg", "0.03", "--json"});
  EXPECT_EQ(j.at("vehicle"), "LAUV");
  EXPECT_DOUBLE_EQ(j.at("zg").get<double>(), 0.03);
  EXPECT_DOUBLE_EQ(j.at("thrust").get<double>(), 8.5);
  const json& points = j.at("points");
  ASSERT_EQ(points.size(), 9u);  // −0.2, −0.15, …, 0.2
  for (std::size_t i = 0; i < points.size(); ++i) {
    const json& p = points[i];
    EXPECT_NEAR(p.at("ds").get<double>(), -0.2 + 0.05 * static_cast<double>(i), 1e-12);
    // At z_G = 0.03 every one of these has an equilibrium (the restoring moment is 5.3 N·m).
    ASSERT_TRUE(p.at("equilibrium").get<bool>()) << p.dump();
    for (const char* key : {"u", "w", "theta_deg", "zdot"}) {
      EXPECT_TRUE(p.at(key).is_number()) << key;
    }
    EXPECT_GT(p.at("u").get<double>(), 0.0);
    expect_sorted_poles(p.at("poles3"), 3);
    expect_sorted_poles(p.at("poles4"), 4);
  }
  // More elevator, steeper dive.
  for (std::size_t i = 1; i < points.size(); ++i) {
    EXPECT_GT(points[i]["zdot"].get<double>(), points[i - 1]["zdot"].get<double>());
  }
}

TEST_F(LauvsimCli, TrimSaysWhenThereIsNoEquilibrium) {
  // At z_G = 0.01 the largest restoring moment is z_G·W = 1.77 N·m. At δs = 0.3
  // the fin pair alone gives M_uuδs u² δs ≈ −3.84 · 1.36² · 0.3 ≈ −2.1 N·m, and the
  // lift and Munk moments of the heave velocity it induces add to it: no pitch
  // angle balances them (the unit tests confirm this with a 1-D scan of the spec
  // §4 equations). δs = 0.5 is beyond the ±25° fin saturation.
  const json j =
      run_json({"trim", "--vehicle", kVehicle, "--thrust", "8.5", "--ds", "0,0.3,0.5", "--json"});
  const json& points = j.at("points");
  ASSERT_EQ(points.size(), 3u);
  EXPECT_TRUE(points[0].at("equilibrium").get<bool>());
  for (std::size_t i : {1u, 2u}) {
    const json& p = points[i];
    EXPECT_FALSE(p.at("equilibrium").get<bool>());
    EXPECT_FALSE(p.at("reason").get<std::string>().empty());
    EXPECT_FALSE(p.contains("u")) << "no number for a point that has no equilibrium";
    EXPECT_FALSE(p.contains("poles3"));
  }
  EXPECT_NE(points[2]["reason"].get<std::string>().find("saturation"), std::string::npos);
}

TEST_F(LauvsimCli, TrimTableByDefault) {
  const RunResult r = run({"trim", "--vehicle", kVehicle, "--thrust", "8.5", "--ds", "0,0.3"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("LAUV"), std::string::npos);
  EXPECT_NE(r.out.find("no equilibrium"), std::string::npos);
  EXPECT_FALSE(json::accept(r.out)) << "the default output is a table, not JSON";
}

TEST_F(LauvsimCli, StabilityJsonVerdictAgreesWithPoles) {
  struct Gains {
    const char *kp, *ki, *kd;
  };
  // Eq. 7 with δs > 0 diving: k_p < 0 is the restoring direction, k_p > 0 the other.
  for (const Gains& g : {Gains{"-1", "-0.2", "0"}, Gains{"1", "0.1", "0.5"},
                         Gains{"-2", "0", "-0.5"}, Gains{"3", "0", "0"}}) {
    const json j = run_json({"stability", "--vehicle", kVehicle, "--thrust", "8.5", "--ds", "0",
                             "--kp", g.kp, "--ki", g.ki, "--kd", g.kd, "--json"});
    const bool integrator = std::string(g.ki) != "0";
    const std::size_t n = integrator ? 4 : 3;
    ASSERT_TRUE(j.at("equilibrium").get<bool>());
    const json& poly = j.at("polynomial");
    ASSERT_EQ(poly.size(), n + 1);
    EXPECT_DOUBLE_EQ(poly[0].get<double>(), 1.0);
    const json& routh = j.at("routh");
    EXPECT_EQ(routh.at("rows").size(), n + 1);
    EXPECT_EQ(routh.at("first_column").size(), n + 1);
    expect_sorted_poles(j.at("poles"), n);
    const std::string verdict = j.at("verdict");
    const double re = max_real(j.at("poles"));
    EXPECT_EQ(verdict == "stable", re < 0.0) << "kp " << g.kp << " max Re " << re;
    int rhp = 0;
    for (const auto& p : j.at("poles")) {
      rhp += p[0].get<double>() > 0.0 ? 1 : 0;
    }
    EXPECT_EQ(routh.at("sign_changes").get<int>(), rhp);
  }
}

TEST_F(LauvsimCli, StabilityTextShowsTheRouthArray) {
  const RunResult r = run({"stability", "--vehicle", kVehicle, "--thrust", "8.5", "--ds", "0.05",
                           "--kp", "-1", "--ki", "-0.1", "--kd", "-0.5"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  for (const char* s : {"characteristic polynomial", "Routh array", "s^4", "s^0", "poles"}) {
    EXPECT_NE(r.out.find(s), std::string::npos) << s << "\n" << r.out;
  }
}

TEST_F(LauvsimCli, SearchReportsWithAndWithoutLinearDamping) {
  const json j = run_json({"stability", "--vehicle", kVehicle, "--thrust", "8.5", "--ds", "0",
                           "--search", "-5:5", "--json"});
  EXPECT_EQ(j.at("search").at("points"), 41);
  const json& results = j.at("results");
  ASSERT_EQ(results.size(), 2u);
  EXPECT_TRUE(results[0].at("linear_damping").get<bool>());
  EXPECT_FALSE(results[1].at("linear_damping").get<bool>());
  for (const json& r : results) {
    ASSERT_TRUE(r.at("equilibrium").get<bool>());
    EXPECT_EQ(r.at("p").at("tested"), 41);
    EXPECT_EQ(r.at("pi").at("tested"), 41 * 41);
    EXPECT_EQ(r.at("any_stable").get<bool>(),
              r["p"]["stable_count"].get<int>() + r["pi"]["stable_count"].get<int>() > 0);
    EXPECT_EQ(r.at("p").at("stable_kp").size(), r["p"]["stable_count"].get<std::size_t>());
    EXPECT_EQ(r.at("p").at("routh_pole_disagreements"), 0);
    EXPECT_EQ(r.at("pi").at("routh_pole_disagreements"), 0);
  }
  EXPECT_EQ(j.at("any_stable").at("with_linear_damping"), results[0]["any_stable"]);
  EXPECT_EQ(j.at("any_stable").at("without_linear_damping"), results[1]["any_stable"]);

  const RunResult text =
      run({"stability", "--vehicle", kVehicle, "--thrust", "8.5", "--ds", "0", "--search", "-5:5"});
  EXPECT_EQ(text.exit_code, 0);
  EXPECT_NE(text.out.find("with linear damping"), std::string::npos);
  EXPECT_NE(text.out.find("without linear damping"), std::string::npos);
}

TEST_F(LauvsimCli, StabilityWithoutEquilibriumExitsOne) {
  const RunResult r = run({"stability", "--vehicle", kVehicle, "--thrust", "8.5", "--ds", "0.3",
                           "--kp", "-1", "--ki", "0", "--kd", "0", "--json"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("no equilibrium"), std::string::npos) << r.err;
  const json j = json::parse(r.out);
  EXPECT_FALSE(j.at("equilibrium").get<bool>());
}

TEST_F(LauvsimCli, BadArgumentsExitUsageWithAMessage) {
  const std::string v = kVehicle;
  const std::vector<std::vector<std::string>> cases = {
      {},
      {"nonsense"},
      {"trim", "--vehicle", v, "--thrust", "8.5"},
      {"trim", "--vehicle", v, "--thrust", "8.5", "--ds", "0,,0.1"},
      {"trim", "--vehicle", v, "--thrust", "8.5", "--ds", "0:0.1"},
      {"trim", "--vehicle", v, "--thrust", "8.5", "--ds", "0.1:0:0.01"},
      {"trim", "--vehicle", v, "--thrust", "8.5", "--ds", "0:1:0"},
      {"trim", "--vehicle", v, "--thrust", "8.5", "--ds", "nan"},
      {"trim", "--vehicle", v, "--thrust", "NaN", "--ds", "0"},
      {"trim", "--vehicle", v, "--thrust", "8.5", "--ds", "0", "--zg", "inf"},
      {"trim", "--vehicle", v, "--thrust", "8.5", "--ds", "0", "--frobnicate"},
      {"stability", "--vehicle", v, "--thrust", "8.5", "--ds", "0"},
      {"stability", "--vehicle", v, "--thrust", "8.5", "--ds", "0", "--search", "5:-5"},
      {"stability", "--vehicle", v, "--thrust", "8.5", "--ds", "0", "--search", "1:1"},
      {"stability", "--vehicle", v, "--thrust", "8.5", "--ds", "0", "--search", "a:b"},
      {"stability", "--vehicle", v, "--thrust", "8.5", "--ds", "0", "--search", "0:1", "--kp", "1"},
      {"stability", "--vehicle", v, "--thrust", "8.5", "--ds", "0", "--kp", "1", "--ki", "x",
       "--kd", "0"},
  };
  for (const auto& args : cases) {
    std::string line;
    for (const auto& a : args) {
      line += a + " ";
    }
    const RunResult r = run(args);
    EXPECT_EQ(r.exit_code, 64) << line << "\n" << r.out << r.err;
    EXPECT_FALSE(r.err.empty()) << line;
  }
  // A vehicle file that is not there is not a usage error but EX_NOINPUT.
  const std::string missing = (dir_ / "missing.yaml").string();
  const RunResult r = run({"trim", "--vehicle", missing, "--thrust", "8.5", "--ds", "0"});
  EXPECT_EQ(r.exit_code, 66) << r.err;
  EXPECT_NE(r.err.find("--vehicle: " + missing + ": no such file"), std::string::npos) << r.err;
}

TEST_F(LauvsimCli, InvalidVehicleFileExits78) {
  const fs::path unknown_key = write_file("bad.yaml", "name: LAUV\nwater_densty: 1000\n");
  const fs::path not_yaml = write_file("broken.yaml", "name: [unclosed\n");
  for (const fs::path& p : {unknown_key, not_yaml}) {
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"trim", "--vehicle", p.string(), "--thrust", "8.5", "--ds", "0"},
          std::vector<std::string>{"stability", "--vehicle", p.string(), "--thrust", "8.5", "--ds",
                                   "0", "--search", "0:1"}}) {
      const RunResult r = run(args);
      EXPECT_EQ(r.exit_code, 78) << r.err;
      EXPECT_NE(r.err.find(p.filename().string()), std::string::npos) << r.err;
    }
  }
}

TEST_F(LauvsimCli, HelpDocumentsUnitsAndExitsZero) {
  const RunResult trim = run({"trim", "--help"});
  EXPECT_EQ(trim.exit_code, 0);
  EXPECT_NE(trim.out.find("RADIANS"), std::string::npos);
  const RunResult stab = run({"stability", "--help"});
  EXPECT_EQ(stab.exit_code, 0);
  EXPECT_NE(stab.out.find("41"), std::string::npos);
}

// Without --vehicle every subcommand takes the LAUV's file: for the binary in
// the build folder the source tree's, which --help says.
TEST_F(LauvsimCli, WithoutVehicleTheLauvsFileIsUsed) {
  const json trim = run_json({"trim", "--thrust", "8.5", "--ds", "0", "--json"});
  EXPECT_EQ(trim.value("vehicle_file", ""), kVehicle);
  EXPECT_EQ(trim.value("vehicle", ""), "LAUV");
  const json stab =
      run_json({"stability", "--thrust", "8.5", "--ds", "0", "--search", "-1:1", "--json"});
  EXPECT_EQ(stab.value("vehicle_file", ""), kVehicle);
  const RunResult sim = run({"simulate", "--duration", "0.05", "--thrust", "8.5"});
  EXPECT_EQ(sim.exit_code, 0) << sim.err;
  for (const char* sub : {"trim", "stability", "simulate"}) {
    const RunResult help = run({sub, "--help"});
    EXPECT_NE(help.out.find("default: the LAUV's, config/vehicles/lauv.yaml of the source tree"),
              std::string::npos)
        << sub << ":\n"
        << help.out;
  }
}

// One loop needs all three gains; --help and the error say so.
TEST_F(LauvsimCli, StabilityGainsAreRequiredForOneLoop) {
  const RunResult help = run({"stability", "--help"});
  for (const char* gain : {"k_p", "k_i", "k_d"}) {
    const std::size_t at = help.out.find(gain);
    ASSERT_NE(at, std::string::npos) << help.out;
    const std::string line = help.out.substr(at, help.out.find('\n', at) - at);
    EXPECT_NE(line.find("REQUIRED for one loop (without --search)"), std::string::npos) << line;
  }
  const RunResult r = run({"stability", "--thrust", "8.5", "--ds", "0", "--kp", "-1"});
  EXPECT_EQ(r.exit_code, 64);
  EXPECT_NE(r.err.find("--ki: required for one loop"), std::string::npos) << r.err;
}

// `simulate` and `trim` reach the same point by two routes: time integration
// of the world, and Newton on the force balance. The vertical-plane analysis
// ignores the propeller's roll moment, so the vehicle file gets K_prop = 0.
TEST_F(LauvsimCli, SimulateSettlesOnTrimEquilibrium) {
  std::string text = slurp(kVehicle);
  const std::string from = "K_prop: -0.06";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "K_prop: 0.0");
  const std::string vehicle = write_file("vertical.yaml", text).string();
  for (const std::string ds : {"-0.05", "0", "0.1"}) {
    const json trim =
        run_json({"trim", "--vehicle", vehicle, "--thrust", "8.5", "--ds", ds, "--json"});
    const json& p = trim["points"][0];
    ASSERT_TRUE(p["equilibrium"].get<bool>()) << ds;
    for (const std::string integrator : {"ode", "rk4"}) {
      const json sim = run_json({"simulate", "--vehicle", vehicle, "--duration", "300", "--thrust",
                                 "8.5", "--fins", "0," + ds + ",0," + ds, "--integrator",
                                 integrator, "--initial", "z=1000,u=1", "--json"});
      const json& f = sim["final"];
      EXPECT_NEAR(f["nu"][0].get<double>(), p["u"].get<double>(), 1e-4) << ds << integrator;
      EXPECT_NEAR(f["nu"][2].get<double>(), p["w"].get<double>(), 1e-4) << ds << integrator;
      EXPECT_NEAR(f["theta_deg"].get<double>(), p["theta_deg"].get<double>(), 1e-4 * 180 / M_PI)
          << ds << integrator;
      EXPECT_NEAR(f["zdot"].get<double>(), p["zdot"].get<double>(), 1e-4) << ds << integrator;
    }
  }
}

TEST_F(LauvsimCli, SimulateWritesOneCsvRowPerStepAndRejectsBadInput) {
  const fs::path csv = dir_ / "run.csv";
  const RunResult ok = run({"simulate", "--vehicle", kVehicle, "--duration", "1", "--thrust", "8",
                            "--csv", csv.string()});
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  std::ifstream in(csv);
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(header, "t,x,y,z,phi,theta,psi,u,v,w,p,q,r,rpm,thrust,fin0,fin1,fin2,fin3");
  int rows = 0;
  while (std::getline(in, line))
    ++rows;
  EXPECT_EQ(rows, 101);  // t = 0 and 100 steps of 0.01 s
  for (const std::vector<std::string>& bad : {std::vector<std::string>{"--fins", "0,0,0"},
                                              {"--fins", "0,nan,0,0"},
                                              {"--initial", "z=abc"},
                                              {"--initial", "depth=3"},
                                              {"--thruster-cmd", "1.5"},
                                              {"--dt", "0"}}) {
    std::vector<std::string> args = {"simulate", "--vehicle", kVehicle, "--duration", "1"};
    args.insert(args.end(), bad.begin(), bad.end());
    const RunResult r = run(args);
    EXPECT_EQ(r.exit_code, 64) << bad[0] << " " << bad[1] << "\n" << r.err;
  }
}

}  // namespace
