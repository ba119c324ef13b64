// The vehicle file loader: the shipped LAUV file against the spec's numbers, then
// one test per kind of bad file. Bad files are the good one with one edit (a string
// replace), written to a temporary directory; the expected line is found in the
// edited text, not taken from the loader.
#include "lauv/model/vehicle_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

namespace lauv::model {
namespace {

namespace fs = std::filesystem;

const fs::path kShipped = fs::path(LAUV_SOURCE_DIR) / "config/vehicles/lauv.yaml";

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t count(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (auto pos = text.find(needle); pos != std::string::npos; pos = text.find(needle, pos + 1)) {
    ++n;
  }
  return n;
}

// 1-based line on which `needle` (which must occur once) starts.
int line_of(const std::string& text, const std::string& needle) {
  EXPECT_EQ(count(text, needle), 1u) << needle;
  const auto pos = text.find(needle);
  return 1 +
         static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
}

std::string replace_once(const std::string& text, const std::string& from, const std::string& to) {
  EXPECT_EQ(count(text, from), 1u) << "'" << from << "' must occur once in the shipped file";
  std::string out = text;
  const auto pos = out.find(from);
  if (pos != std::string::npos) {
    out.replace(pos, from.size(), to);
  }
  return out;
}

// A fresh directory per test (ctest runs tests in parallel processes).
class VehicleFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("lauv_vehicle_file_test_" + std::string(info->name()) + "_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    good_ = read_text(kShipped);
    ASSERT_FALSE(good_.empty());
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& text, const std::string& name = "bad.yaml") {
    const fs::path path = dir_ / name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }

  // Loads `text` from a file and returns the error it must raise.
  VehicleFileError error_of(const std::string& text) {
    const fs::path path = write(text);
    try {
      (void)load_vehicle_file(path);
    } catch (const VehicleFileError& e) {
      return e;
    }
    ADD_FAILURE() << "loading did not fail";
    return VehicleFileError("", -1, "", "");
  }

  // The error names the file, the line and the key, in the message too.
  void expect_error(const VehicleFileError& e, int line, const std::string& key,
                    const std::string& fragment) {
    const std::string file = (dir_ / "bad.yaml").string();
    EXPECT_EQ(e.file(), file);
    EXPECT_EQ(e.line(), line);
    EXPECT_EQ(e.key(), key);
    const std::string what = e.what();
    const std::string prefix = file + ":" + std::to_string(line) + ": " + key + ": ";
    EXPECT_EQ(what.rfind(prefix, 0), 0u) << what;
    EXPECT_NE(what.find(fragment), std::string::npos) << what;
  }

  // One edit of the good file, the key it must be blamed on, a message fragment.
  struct Case {
    const char* from;
    const char* to;
    const char* key;
    const char* fragment;
  };
  template <std::size_t N>
  void expect_each_refused(const Case (&cases)[N]) {
    for (const Case& c : cases) {
      SCOPED_TRACE(c.to);
      const std::string text = replace_once(good_, c.from, c.to);
      expect_error(error_of(text), line_of(text, c.to), c.key, c.fragment);
    }
  }

  fs::path dir_;
  std::string good_;
};

// ---------------------------------------------------------------------------
// The shipped file.

TEST_F(VehicleFileTest, ShippedFileHoldsTheSpecNumbers) {
  const VehicleParams p = load_vehicle_file(kShipped);
  EXPECT_EQ(p.name, "LAUV");
  EXPECT_DOUBLE_EQ(p.water_density, 1000.0);
  EXPECT_DOUBLE_EQ(p.gravity, 9.81);
  // Spec §2 table.
  EXPECT_DOUBLE_EQ(p.mass.mass, 18.0);
  EXPECT_DOUBLE_EQ(p.mass.weight, 176.58);
  EXPECT_DOUBLE_EQ(p.mass.buoyancy, 177.58);
  EXPECT_EQ(p.mass.r_g, Vector3(0.0, 0.0, 0.01));
  EXPECT_DOUBLE_EQ(p.mass.I_x, 0.04);
  EXPECT_DOUBLE_EQ(p.mass.I_y, 2.1);
  EXPECT_DOUBLE_EQ(p.mass.I_z, 2.1);
  EXPECT_DOUBLE_EQ(p.added_mass.X_udot, -1.0);
  EXPECT_DOUBLE_EQ(p.added_mass.Y_vdot, -16.0);
  EXPECT_DOUBLE_EQ(p.added_mass.Z_wdot, -16.0);
  EXPECT_DOUBLE_EQ(p.added_mass.K_pdot, 0.0);
  EXPECT_DOUBLE_EQ(p.added_mass.M_qdot, 0.0);
  EXPECT_DOUBLE_EQ(p.added_mass.N_rdot, 0.0);
  const LinearDamping& dl = p.linear_damping;
  EXPECT_DOUBLE_EQ(dl.X_u, -2.4);
  EXPECT_DOUBLE_EQ(dl.Y_v, -23.0);
  EXPECT_DOUBLE_EQ(dl.Z_w, -23.0);
  EXPECT_DOUBLE_EQ(dl.K_p, -0.3);
  EXPECT_DOUBLE_EQ(dl.M_q, -9.7);
  EXPECT_DOUBLE_EQ(dl.N_r, -9.7);
  EXPECT_DOUBLE_EQ(dl.Y_r, 11.5);
  EXPECT_DOUBLE_EQ(dl.Z_q, -11.5);
  EXPECT_DOUBLE_EQ(dl.M_w, 3.1);
  EXPECT_DOUBLE_EQ(dl.N_v, -3.1);
  const QuadraticDamping& dq = p.quadratic_damping;
  EXPECT_DOUBLE_EQ(dq.X_uu, -2.4);
  EXPECT_DOUBLE_EQ(dq.Y_vv, -80.0);
  EXPECT_DOUBLE_EQ(dq.Z_ww, -80.0);
  EXPECT_DOUBLE_EQ(dq.K_pp, -0.0006);
  EXPECT_DOUBLE_EQ(dq.M_qq, -9.1);
  EXPECT_DOUBLE_EQ(dq.N_rr, -9.1);
  EXPECT_DOUBLE_EQ(dq.Y_rr, 0.3);
  EXPECT_DOUBLE_EQ(dq.Z_qq, -0.3);
  EXPECT_DOUBLE_EQ(dq.M_ww, 1.5);
  EXPECT_DOUBLE_EQ(dq.N_vv, -1.5);
  EXPECT_DOUBLE_EQ(p.lift.Y_uv, -20.6);
  EXPECT_DOUBLE_EQ(p.lift.Z_uw, -20.6);
  EXPECT_DOUBLE_EQ(p.lift.Y_ur, 3.84);
  EXPECT_DOUBLE_EQ(p.lift.Z_uq, -3.84);
  EXPECT_DOUBLE_EQ(p.lift.M_uw, -6.0);
  EXPECT_DOUBLE_EQ(p.lift.N_uv, 6.0);
  EXPECT_DOUBLE_EQ(p.lift.M_uq, -1.53);
  EXPECT_DOUBLE_EQ(p.lift.N_ur, -1.53);
  EXPECT_DOUBLE_EQ(p.fins.Y_uudr, 9.6);
  EXPECT_DOUBLE_EQ(p.fins.Z_uuds, -9.6);
  EXPECT_DOUBLE_EQ(p.fins.N_uudr, -3.84);
  EXPECT_DOUBLE_EQ(p.fins.M_uuds, -3.84);
  EXPECT_DOUBLE_EQ(p.fins.x_fin, -0.40);
  EXPECT_DOUBLE_EQ(p.fins.r_fin, 0.10);
  // Spec §3, degrees in the file, radians in memory: 25° = 0.4363 rad, 333°/s = 5.8119 rad/s.
  EXPECT_NEAR(p.fins.max_angle, 0.4363, 5e-5);
  EXPECT_NEAR(p.fins.max_angle, 25.0 * std::numbers::pi / 180.0, 1e-15);
  EXPECT_NEAR(p.fins.max_rate, 5.8119464, 1e-7);
  EXPECT_DOUBLE_EQ(p.thruster.max_rpm, 2500.0);
  EXPECT_DOUBLE_EQ(p.thruster.time_constant, 0.15);
  EXPECT_DOUBLE_EQ(p.thruster.max_thrust, 14.4);
  EXPECT_DOUBLE_EQ(p.thruster.K_prop, -0.06);
  EXPECT_DOUBLE_EQ(p.hull.length, 1.08);
  EXPECT_DOUBLE_EQ(p.hull.diameter, 0.15);
}

TEST_F(VehicleFileTest, ParsingFromMemoryGivesTheSameAndNamesTheSource) {
  const VehicleParams a = load_vehicle_file(kShipped);
  const VehicleParams b = parse_vehicle_yaml(good_, "in-memory");
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.mass.r_g, b.mass.r_g);
  EXPECT_EQ(a.fins.max_rate, b.fins.max_rate);
  EXPECT_EQ(a.quadratic_damping.K_pp, b.quadratic_damping.K_pp);
  try {
    (void)parse_vehicle_yaml(replace_once(good_, "X_u: -2.4", "X_u: abc"), "in-memory");
    FAIL() << "no error";
  } catch (const VehicleFileError& e) {
    EXPECT_EQ(e.file(), "in-memory");
    EXPECT_EQ(std::string(e.what()).rfind("in-memory:", 0), 0u);
  }
}

TEST_F(VehicleFileTest, ShippedParamsPassValidation) {
  EXPECT_NO_THROW(validate_vehicle_params(load_vehicle_file(kShipped), "lauv"));
}

// ---------------------------------------------------------------------------
// One test per kind of bad file.

TEST_F(VehicleFileTest, UnreadableFile) {
  const fs::path missing = dir_ / "no_such_vehicle.yaml";
  try {
    (void)load_vehicle_file(missing);
    FAIL() << "no error";
  } catch (const VehicleFileError& e) {
    EXPECT_EQ(e.file(), missing.string());
    EXPECT_EQ(e.line(), 0);
    EXPECT_EQ(std::string(e.what()).rfind(missing.string() + ": ", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("cannot read"), std::string::npos) << e.what();
  }
  // A directory is not a vehicle file either.
  try {
    (void)load_vehicle_file(dir_);
    FAIL() << "no error";
  } catch (const VehicleFileError& e) {
    EXPECT_EQ(e.line(), 0);
    EXPECT_NE(std::string(e.what()).find("cannot read"), std::string::npos) << e.what();
  }
}

TEST_F(VehicleFileTest, MalformedYaml) {
  const std::string text = replace_once(good_, "X_u: -2.4 ", "X_u: -2.4: 1 ");
  const VehicleFileError e = error_of(text);
  EXPECT_EQ(e.line(), line_of(text, "X_u: -2.4: 1"));
  EXPECT_EQ(e.key(), "");
  const std::string file = (dir_ / "bad.yaml").string();
  EXPECT_EQ(
      std::string(e.what()).rfind(file + ":" + std::to_string(e.line()) + ": malformed YAML", 0),
      0u)
      << e.what();
}

TEST_F(VehicleFileTest, InputOnWhichYamlCppLoopsForEverIsAnErrorAtOnce) {
  // yaml-cpp 0.7's LoadAll never returns on these, allocating until the OOM
  // killer comes (found by tests/fuzz; jbeder/yaml-cpp#1040).
  for (const char* text : {",", ",?[*", "a: 1\n,\n"}) {
    SCOPED_TRACE(text);
    const VehicleFileError e = error_of(text);
    EXPECT_NE(std::string(e.what()), "") << e.what();
  }
}

TEST_F(VehicleFileTest, TwoDocumentsAreRefusedAtTheSecond) {
  const VehicleFileError e = error_of(good_ + "---\nname: LAUV\n");
  EXPECT_EQ(e.line(), line_of(good_ + "---\nname: LAUV\n", "---") + 1);
  EXPECT_NE(std::string(e.what()).find("expected one YAML document"), std::string::npos)
      << e.what();
}

TEST_F(VehicleFileTest, EmptyFile) {
  const VehicleFileError e = error_of("# nothing but a comment\n");
  EXPECT_EQ(e.line(), 0);
  EXPECT_NE(std::string(e.what()).find("empty"), std::string::npos) << e.what();
}

TEST_F(VehicleFileTest, UnknownKey) {
  // A typo in a nested key...
  std::string text = replace_once(good_, "    X_u: -2.4", "    X_uq: -2.4");
  expect_error(error_of(text), line_of(text, "X_uq:"), "damping.linear.X_uq", "unknown key");
  // ...and an extra top-level key.
  text = good_ + "colour: yellow\n";
  expect_error(error_of(text), line_of(text, "colour:"), "colour", "unknown key");
}

TEST_F(VehicleFileTest, DuplicateKey) {
  const std::string text = replace_once(good_, "  I_z: 2.1", "  I_y: 2.2\n  I_z: 2.1");
  expect_error(error_of(text), line_of(text, "I_y: 2.2"), "mass.I_y", "duplicate key");
}

TEST_F(VehicleFileTest, MissingKey) {
  // Remove the whole I_y line: the error points at its section, "mass:".
  const auto start = good_.find("  I_y: 2.1");
  ASSERT_NE(start, std::string::npos);
  std::string text = good_;
  text.erase(start, good_.find('\n', start) + 1 - start);
  expect_error(error_of(text), line_of(text, "\nmass:") + 1, "mass.I_y", "missing key");
}

TEST_F(VehicleFileTest, WrongType) {
  std::string text = replace_once(good_, "X_u: -2.4", "X_u: abc");
  expect_error(error_of(text), line_of(text, "X_u: abc"), "damping.linear.X_u",
               "expected a number, got 'abc'");
  text = replace_once(good_, "r_g: [0.0, 0.0, 0.01]", "r_g: [0.0, 0.01]");
  expect_error(error_of(text), line_of(text, "r_g:"), "mass.r_g",
               "expected a sequence of 3 numbers");
  text = replace_once(good_, "r_g: [0.0, 0.0, 0.01]", "r_g: [0.0, zero, 0.01]");
  expect_error(error_of(text), line_of(text, "r_g:"), "mass.r_g[1]", "got 'zero'");
  text = replace_once(good_, "max_rpm: 2500.0", "max_rpm: [2500.0]");
  expect_error(error_of(text), line_of(text, "max_rpm:"), "thruster.max_rpm",
               "expected a number, got a sequence");
  text = replace_once(good_, "max_thrust: 14.4", "max_thrust: \"14.4\"");
  expect_error(error_of(text), line_of(text, "max_thrust:"), "thruster.max_thrust",
               "expected a number, got the string '14.4'");
  text = replace_once(good_, "  diameter: 0.15", "  diameter:");
  expect_error(error_of(text), line_of(text, "diameter:"), "hull.diameter",
               "expected a number, got nothing");
  const auto hull = good_.find("\nhull:\n") + 1;
  text = good_.substr(0, hull) + "hull: 3\n";  // the hull section is the last one
  expect_error(error_of(text), line_of(text, "hull: 3"), "hull", "expected a mapping");
}

TEST_F(VehicleFileTest, NonFiniteValue) {
  for (const char* bad : {".nan", ".inf", "-.inf", "1e999"}) {
    const std::string text = replace_once(good_, "Z_w: -23.0", std::string("Z_w: ") + bad);
    expect_error(error_of(text), line_of(text, "Z_w: "), "damping.linear.Z_w",
                 std::string("expected a finite number, got '") + bad + "'");
  }
}

TEST_F(VehicleFileTest, NegativeMass) {
  const std::string text = replace_once(good_, "  mass: 18.0", "  mass: -18.0");
  expect_error(error_of(text), line_of(text, "mass: -18.0"), "mass.mass", "must be > 0");
}

TEST_F(VehicleFileTest, MassMatrixNotPositiveDefinite) {
  // A positive Y_vdot of 40 kg would be negative added mass: M(2,2) = 18 − 40 < 0.
  std::string text = replace_once(good_, "Y_vdot: -16.0", "Y_vdot: 40.0");
  expect_error(error_of(text), line_of(text, "Y_vdot:"), "added_mass.Y_vdot",
               "not positive definite");
  // Every diagonal entry is positive but the CG offset couples too strongly:
  // the sway–roll block [34, −18 z_G; −18 z_G, 0.04] needs 34·0.04 > (18 z_G)², z_G < 0.0648.
  text = replace_once(good_, "r_g: [0.0, 0.0, 0.01]", "r_g: [0.0, 0.0, 0.07]");
  expect_error(error_of(text), line_of(text, "r_g:"), "mass.r_g", "not positive definite");
}

TEST_F(VehicleFileTest, RigidBodyInertiaAboutCgNotPositiveDefinite) {
  // z_G = 0.05 passes the M check (z_G < 0.0648, above) but the roll inertia
  // about the CG that ODE integrates is I_x − m z_G² = 0.04 − 18·0.0025 < 0.
  const std::string text = replace_once(good_, "r_g: [0.0, 0.0, 0.01]", "r_g: [0.0, 0.0, 0.05]");
  expect_error(error_of(text), line_of(text, "r_g:"), "mass.r_g", "about the CG");
}

TEST_F(VehicleFileTest, InconsistentFinMoment) {
  // M_uuds must be −x_fin·Z_uuds = −(−0.4)(−9.6) = −3.84.
  std::string text = replace_once(good_, "M_uuds: -3.84", "M_uuds: -3.0");
  expect_error(error_of(text), line_of(text, "M_uuds:"), "fins.M_uuds", "r_i × F_i");
  // Moving the fins forward without updating the moments is caught too (N_uudr first
  // would also be wrong; M_uuds is checked first).
  text = replace_once(good_, "N_uudr: -3.84", "N_uudr: 3.84");
  expect_error(error_of(text), line_of(text, "N_uudr:"), "fins.N_uudr", "x_fin × Y_uudr");
}

TEST_F(VehicleFileTest, PositiveDiagonalDamping) {
  std::string text = replace_once(good_, "X_u: -2.4", "X_u: 2.4");
  expect_error(error_of(text), line_of(text, "X_u: 2.4"), "damping.linear.X_u", "inject energy");
  text = replace_once(good_, "N_rr: -9.1", "N_rr: 9.1");
  expect_error(error_of(text), line_of(text, "N_rr:"), "damping.quadratic.N_rr", "inject energy");
  // Off-diagonal terms have either sign (Y_r = +11.5 in the LAUV file): not rejected.
  EXPECT_NO_THROW((void)parse_vehicle_yaml(replace_once(good_, "Y_r: 11.5", "Y_r: -11.5"), "x"));
}

TEST_F(VehicleFileTest, OtherImpossibleValues) {
  // Each edit of the good file, the key it must be blamed on, and a message fragment.
  const Case cases[] = {
      {"water_density: 1000.0", "water_density: 0", "water_density", "must be > 0"},
      {"gravity: 9.81", "gravity: -9.81", "gravity", "must be > 0"},
      {"weight: 176.58", "weight: 176.85", "mass.weight", "mass × gravity"},
      {"buoyancy: 177.58", "buoyancy: 0", "mass.buoyancy", "must be > 0"},
      {"I_x: 0.04", "I_x: -0.04", "mass.I_x", "must be > 0"},
      {"length: 1.08", "length: 0", "hull.length", "must be > 0"},
      {"diameter: 0.15", "diameter: -0.15", "hull.diameter", "must be > 0"},
      {"time_constant: 0.15", "time_constant: 0", "thruster.time_constant", "must be > 0"},
      {"max_rpm: 2500.0", "max_rpm: -1", "thruster.max_rpm", "must be > 0"},
      {"max_thrust: 14.4", "max_thrust: 0", "thruster.max_thrust", "must be > 0"},
      {"max_angle_deg: 25.0", "max_angle_deg: 0", "fins.max_angle_deg", "must be in (0, 90) deg"},
      {"max_angle_deg: 25.0", "max_angle_deg: 95", "fins.max_angle_deg", "must be in (0, 90) deg"},
      {"max_rate_deg_s: 333.0", "max_rate_deg_s: -333", "fins.max_rate_deg_s", "must be > 0"},
      {"r_fin: 0.10", "r_fin: -0.10", "fins.r_fin", "must be >= 0"},
      {"name: LAUV", "name: \"\"", "name", "must not be empty"},
  };
  expect_each_refused(cases);
}

TEST_F(VehicleFileTest, NumbersNoVehicleOfThisKindHasAreRefused) {
  // Each is finite and of the right sign, but no LAUV-class vehicle has it,
  // or the fixed step could not integrate it.
  const Case cases[] = {
      {"water_density: 1000.0", "water_density: 1500", "water_density", "[900, 1100] kg/m³"},
      {"gravity: 9.81", "gravity: 3.71", "gravity", "9.78 (equator)"},
      {"  mass: 18.0 ", "  mass: 18000.0 ", "mass.mass", "[0.1, 10000] kg"},
      {"buoyancy: 177.58", "buoyancy: 400", "mass.buoyancy", "times the weight"},
      {"X_udot: -1.0", "X_udot: -200.0", "added_mass.X_udot", "more than 10 times"},
      {"X_u: -2.4 ", "X_u: -2000.0 ", "damping.linear.X_u", "damp slower than the step"},
      {"max_rpm: 2500.0", "max_rpm: 200000", "thruster.max_rpm", "a propeller's speed"},
      {"time_constant: 0.15", "time_constant: 1000", "thruster.time_constant", "rpm lag"},
      {"length: 1.08", "length: 40", "hull.length", "[0.1, 30] m"},
      {"diameter: 0.15", "diameter: 2", "hull.diameter", "no wider than the hull is long"},
      {"I_z: 2.1", "I_z: 50", "mass.I_z", "m·L²"},
      {"Z_w: -23.0", "Z_w: -1e-310", "damping.linear.Z_w", "normal floating-point number"},
      // Found by tests/fuzz (world): 5 m of roll moment per newton spun the
      // 0.04 kg·m² hull past what the fixed step can follow.
      {"K_prop: -0.06", "K_prop: -5.06", "thruster.K_prop", "Q/T = D·K_Q/K_T"},
      // Written normal, stored (in rad) subnormal.
      {"max_angle_deg: 25.0", "max_angle_deg: 1e-307", "fins.max_angle_deg", "subnormal"},
  };
  expect_each_refused(cases);
}

TEST_F(VehicleFileTest, ValidateInMemoryReportsLineZero) {
  VehicleParams p = load_vehicle_file(kShipped);
  p.mass.I_y = 0.0;
  try {
    validate_vehicle_params(p, "override");
    FAIL() << "no error";
  } catch (const VehicleFileError& e) {
    EXPECT_EQ(e.file(), "override");
    EXPECT_EQ(e.line(), 0);
    EXPECT_EQ(e.key(), "mass.I_y");
    EXPECT_EQ(std::string(e.what()).rfind("override: mass.I_y: must be > 0", 0), 0u) << e.what();
  }
  // Non-finite values set in memory are caught before any comparison.
  p = load_vehicle_file(kShipped);
  p.lift.M_uq = std::nan("");
  EXPECT_THROW(validate_vehicle_params(p, "override"), VehicleFileError);
  // An analysis overriding z_G to the paper's other value stays valid.
  p = load_vehicle_file(kShipped);
  p.mass.r_g.z() = 0.03;
  EXPECT_NO_THROW(validate_vehicle_params(p, "override"));
}

}  // namespace
}  // namespace lauv::model
