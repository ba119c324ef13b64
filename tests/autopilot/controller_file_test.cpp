// The controller file: the shipped LAUV file is the compiled-in defaults,
// field by field (so the two cannot drift); a gain of the wrong sign, an
// unknown key and the other bad values are refused at their file:line: key;
// a mission naming a missing controller file is a clear error; --controller
// wins over the mission's key and a vehicle file replaces the plant; a
// changed gain changes what the autopilot commands; and the key tables of
// docs/autopilot.md are the declarations'.
#include "lauv/autopilot/controller_file.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <string>

#include "config_text.hpp"
#include "lauv/autopilot/autopilot.hpp"
#include "lauv/model/config_key_table.hpp"
#include "lauv/model/config_reader.hpp"
#include "lauv/model/vehicle_file.hpp"
#include "test_dir.hpp"

namespace lauv::autopilot {
namespace {

using test_support::line_of;
using test_support::read_text;
using test_support::replace_once;
using test_support::TestDir;

const std::string kShipped = LAUV_SOURCE_DIR "/config/missions/lauv-controller.yaml";
const std::string kMission = LAUV_SOURCE_DIR "/config/missions/dive-turn-surface.yaml";

void expect_same(const PidGains& a, const PidGains& b, const std::string& loop) {
  EXPECT_EQ(a.kp, b.kp) << loop;
  EXPECT_EQ(a.ki, b.ki) << loop;
  EXPECT_EQ(a.kd, b.kd) << loop;
  EXPECT_EQ(a.integral_limit, b.integral_limit) << loop;
  EXPECT_EQ(a.out_min, b.out_min) << loop;
  EXPECT_EQ(a.out_max, b.out_max) << loop;
  EXPECT_EQ(a.integral_band, b.integral_band) << loop;
}

void expect_same(const PlantModel& a, const PlantModel& b) {
  EXPECT_EQ(a.x_u, b.x_u);
  EXPECT_EQ(a.x_uu, b.x_uu);
  EXPECT_EQ(a.max_thrust, b.max_thrust);
  EXPECT_EQ(a.max_rpm, b.max_rpm);
  EXPECT_EQ(a.fin_max_angle, b.fin_max_angle);
}

void expect_same(const ControllerConfig& a, const ControllerConfig& b) {
  EXPECT_EQ(a.name, b.name);
  expect_same(a.gains.speed, b.gains.speed, "speed");
  expect_same(a.gains.depth, b.gains.depth, "depth");
  expect_same(a.gains.pitch, b.gains.pitch, "pitch");
  expect_same(a.gains.heading, b.gains.heading, "heading");
  EXPECT_EQ(a.gains.heading_error_limit, b.gains.heading_error_limit);
  expect_same(a.gains.roll, b.gains.roll, "roll");
  expect_same(a.plant, b.plant);
}

// Parses `yaml`, expecting a ConfigFileError at `line` naming `key` and containing `words`.
void expect_error(const std::string& yaml, int line, const std::string& key,
                  const std::string& words) {
  try {
    parse_controller(yaml, "c.yaml");
    ADD_FAILURE() << "accepted:\n" << yaml;
  } catch (const model::ConfigFileError& e) {
    EXPECT_EQ(e.file(), "c.yaml");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("c.yaml:" + std::to_string(line) + ": " + key),
              std::string::npos)
        << e.what();
  }
}

// `key: old` as the one line of `section` (the file's sections repeat keys).
std::string set_in(const std::string& text, const std::string& section, const std::string& from,
                   const std::string& to) {
  const std::size_t at = text.find("\n" + section + ":");
  EXPECT_NE(at, std::string::npos) << section;
  const std::size_t key = text.find(from, at);
  EXPECT_NE(key, std::string::npos) << from;
  std::string out = text;
  return out.replace(key, from.size(), to);
}

// Every number a declaration names, by dotted key (an archive of the test's
// own): compares two structs key by key, so a key added later is compared too.
struct Numbers {
  std::string prefix;
  std::map<std::string, double>* values;

  std::string child(const char* key) const { return prefix.empty() ? key : prefix + "." + key; }
  void field(const char* key, double& v, const model::Field&) { (*values)[child(key)] = v; }
  void field(const char* key, std::string&, const model::Field&) { (*values)[child(key)] = 0; }
  template <class Fn>
  void group(const char* key, Fn&& declare, const model::Field& = {}) {
    Numbers sub{child(key), values};
    declare(sub);
  }
  template <class T>
  void section(const char* key, T& v, const model::Field& = {}) {
    Numbers sub{child(key), values};
    serialize(sub, v);
  }
  template <class Fn>
  void rule(const char*, Fn&&) {}
  bool given(const char*) const { return false; }
};

std::map<std::string, double> numbers_of(ControllerConfig c) {
  std::map<std::string, double> values;
  Numbers n{"", &values};
  serialize(n, c);
  return values;
}

TEST(ControllerFile, ShippedFileIsTheCompiledInDefaults) {
  const ControllerConfig loaded = load_controller_file(kShipped);
  expect_same(loaded, ControllerConfig{});
  // The same through the declaration, every key...
  const std::map<std::string, double> defaults = numbers_of(ControllerConfig{});
  EXPECT_EQ(numbers_of(loaded), defaults);
  EXPECT_GE(defaults.size(), 5u * 7u + 1u + 5u + 1u);  // 5 loops, error_limit, plant, name
  // ... and the file writes every key out (none left to the defaults).
  model::ConfigOrigin origin;
  ControllerConfig read;
  model::ConfigReader::read_file(kShipped, "controller file", read, origin);
  for (const auto& [key, value] : defaults)
    EXPECT_NE(origin.line(key), 0) << key << " is not in " << kShipped;
}

TEST(ControllerFile, DefaultPlantIsTheLauvVehicleFile) {
  const model::VehicleParams lauv =
      model::load_vehicle_file(LAUV_SOURCE_DIR "/config/vehicles/lauv.yaml");
  expect_same(PlantModel::from_vehicle(lauv), PlantModel{});
}

TEST(ControllerFile, GainsOfTheWrongSignAreRefusedAtTheirLine) {
  const std::string s = read_text(kShipped);
  std::string t = set_in(s, "pitch", "kp: -1.2", "kp: 1.2");
  expect_error(t, line_of(t, "kp: 1.2"), "pitch.kp", "must be <= 0 rad/rad, got 1.2: positive δs");
  t = set_in(s, "depth", "kd: -0.1", "kd: 0.1");
  expect_error(t, line_of(t, "kd: 0.1 "), "depth.kd", "must be <= 0 rad·s/m");
  t = set_in(s, "heading", "kp: -0.6", "kp: 0.6");
  expect_error(t, line_of(t, "kp: 0.6"), "heading.kp", "a turn to port");
  t = set_in(s, "roll", "ki: 0.4", "ki: -0.4");
  expect_error(t, line_of(t, "ki: -0.4"), "roll.ki", "must be >= 0 1/s");
  t = set_in(s, "speed", "kp: 0.15", "kp: -0.15");
  expect_error(t, line_of(t, "kp: -0.15"), "speed.kp", "must be >= 0");
}

TEST(ControllerFile, OtherBadValuesAreRefusedAtTheirLine) {
  const std::string s = read_text(kShipped);
  std::string t = set_in(s, "roll", "kd: 0.02", "kdd: 0.02");
  expect_error(t, line_of(t, "kdd"), "roll.kdd", "unknown key");
  t = replace_once(s, "name: LAUV\n", "name: LAUV\nspeeed: {}\n");
  expect_error(t, line_of(t, "speeed"), "speeed", "unknown key");
  t = set_in(s, "pitch", "out_max: 0.29", "out_max: -0.5");
  expect_error(t, line_of(t, "out_max: -0.5"), "pitch.out_max", "above out_min");
  t = set_in(s, "speed", "out_min: 0.0", "out_min: 0.2");
  expect_error(t, line_of(t, "out_min: 0.2"), "speed.out_min", "command 0");
  t = set_in(s, "speed", "out_max: 1.0", "out_max: 1.5");
  expect_error(t, line_of(t, "out_max: 1.5"), "speed.out_max", "[-1, 1]");
  t = set_in(s, "heading", "error_limit: 0.6", "error_limit: 0");
  expect_error(t, line_of(t, "error_limit: 0 "), "heading.error_limit", "(0, 3.14");
  t = set_in(s, "depth", "integral_limit: 0.05", "integral_limit: -0.05");
  expect_error(t, line_of(t, "integral_limit: -0.05"), "depth.integral_limit", "must be >= 0");
  t = set_in(s, "plant", "X_u: -2.4", "X_u: 2.4");
  expect_error(t, line_of(t, "X_u: 2.4"), "plant.X_u", "dissipate");
  t = set_in(set_in(s, "plant", "X_u: -2.4", "X_u: 0"), "plant", "X_uu: -2.4", "X_uu: 0");
  expect_error(t, line_of(t, "X_uu: 0"), "plant.X_uu", "both be 0");
  t = set_in(s, "plant", "fin_max_angle_deg: 25.0", "fin_max_angle_deg: 90");
  expect_error(t, line_of(t, "fin_max_angle_deg: 90"), "plant.fin_max_angle_deg", "(0, 90) deg");
  t = set_in(s, "pitch", "kp: -1.2", "kp: strong");
  expect_error(t, line_of(t, "strong"), "pitch.kp", "strong");
  t = set_in(s, "pitch", "kp: -1.2", "kp: -1.2\n  kp: -1.3");
  expect_error(t, line_of(t, "kp: -1.3"), "pitch.kp", "duplicate");
}

TEST(ControllerFile, KeysLeftOutKeepTheLauvDefaults) {
  const ControllerConfig c = parse_controller("pitch: {kp: -2.0}\n", "c.yaml");
  EXPECT_EQ(c.gains.pitch.kp, -2.0);
  EXPECT_EQ(c.gains.pitch.kd, ControlGains{}.pitch.kd);
  expect_same(c.plant, PlantModel{});
}

TEST(ControllerFile, AMissionNamingAMissingControllerFileIsAClearError) {
  TestDir dir;
  const std::string text = std::string("name: m\ncontroller: no-such-controller.yaml\n") +
                           "phases:\n  - {name: a, speed: 1, depth: 1, heading_deg: 0, "
                           "duration: 5}\n";
  const auto path = dir.write("m.yaml", text);
  try {
    load_mission(path);
    FAIL() << "accepted";
  } catch (const MissionFileError& e) {
    EXPECT_EQ(e.file(), path.string());
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.key(), "controller");
    EXPECT_NE(std::string(e.what()).find("cannot read the controller file '" +
                                         (dir.path() / "no-such-controller.yaml").string() + "'"),
              std::string::npos)
        << e.what();
  }
}

TEST(ControllerFile, TheOptionWinsOverTheMissionAndAVehicleFileReplacesThePlant) {
  TestDir dir;
  const std::string phases =
      "phases:\n  - {name: a, speed: 1, depth: 1, heading_deg: 0, duration: 5}\n";
  dir.write("mine.yaml", "name: mine\npitch: {kp: -2.0}\nplant: {max_rpm: 3000}\n");
  dir.write("option.yaml", "name: option\npitch: {kp: -3.0}\n");
  const Mission named = load_mission(dir.write("m.yaml", "controller: mine.yaml\n" + phases));
  EXPECT_EQ(named.controller, dir.path() / "mine.yaml");  // beside the mission
  const Mission plain = load_mission(dir.write("plain.yaml", phases));
  EXPECT_TRUE(plain.controller.empty());

  ControllerChoice c = choose_controller(named, {}, {});
  EXPECT_EQ(c.config.name, "mine");
  EXPECT_EQ(c.config.gains.pitch.kp, -2.0);
  EXPECT_EQ(c.config.plant.max_rpm, 3000.0);
  EXPECT_EQ(c.gains_from, (dir.path() / "mine.yaml").string());

  c = choose_controller(named, dir.path() / "option.yaml", {});
  EXPECT_EQ(c.config.name, "option");
  EXPECT_EQ(c.config.gains.pitch.kp, -3.0);
  EXPECT_EQ(c.config.plant.max_rpm, 2500.0);  // option.yaml's (the default), not mine.yaml's

  c = choose_controller(plain, {}, {});
  expect_same(c.config, ControllerConfig{});
  EXPECT_EQ(c.gains_from, "the compiled-in LAUV defaults");

  const std::string lauv = LAUV_SOURCE_DIR "/config/vehicles/lauv.yaml";
  c = choose_controller(named, {}, lauv);
  EXPECT_EQ(c.config.gains.pitch.kp, -2.0);   // the gains stay the controller file's
  EXPECT_EQ(c.config.plant.max_rpm, 2500.0);  // the plant is the vehicle file's
  EXPECT_EQ(c.plant_from, lauv);

  EXPECT_THROW(choose_controller(plain, dir.path() / "none.yaml", {}), model::ConfigFileError);
}

Estimate below_reference() {
  Estimate e;
  e.depth = 4.9;  // 0.1 m above the 5 m held: no loop saturates
  e.speed = 1.5;
  e.speed_source = SpeedSource::kRpm;
  return e;
}

Mission hold() {
  return parse_mission(
      "phases:\n  - {name: hold, speed: 1.5, depth: 5, heading_deg: 0, duration: 10}\n", "m.yaml");
}

TEST(ControllerFile, AChangedGainChangesTheCommands) {
  const std::string s = read_text(kShipped);
  const ControllerConfig lauv = parse_controller(s, "c.yaml");
  const ControllerConfig stiffer =
      parse_controller(set_in(s, "pitch", "kp: -1.2", "kp: -2.4"), "c.yaml");
  EXPECT_EQ(stiffer.gains.pitch.kp, -2.4);

  // The inner loop alone: twice the proportional gain, twice its part.
  Pid a(lauv.gains.pitch), b(stiffer.gains.pitch);
  const double ua = a.update(-0.1, 0.0, 0.0), ub = b.update(-0.1, 0.0, 0.0);
  EXPECT_DOUBLE_EQ(ua, 0.12);
  EXPECT_DOUBLE_EQ(ub, 0.24);

  // And through the Autopilot's step, as the process runs it.
  Autopilot pa(hold(), lauv.plant, lauv.gains), pb(hold(), stiffer.plant, stiffer.gains);
  const ControlOutput oa = pa.step(below_reference(), 0), ob = pb.step(below_reference(), 0);
  EXPECT_EQ(oa.pitch_ref, ob.pitch_ref);  // the depth loop is the same
  EXPECT_NE(oa.ds, ob.ds);
  EXPECT_NE(oa.demand.fins[1], ob.demand.fins[1]);
  EXPECT_EQ(oa.demand.thruster, ob.demand.thruster);

  // A plant with more thrust asks for less command at the same speed.
  const ControllerConfig strong =
      parse_controller(set_in(s, "plant", "max_thrust: 14.4", "max_thrust: 28.8"), "c.yaml");
  Autopilot pc(hold(), strong.plant, strong.gains);
  EXPECT_LT(pc.step(below_reference(), 0).demand.thruster, oa.demand.thruster);
}

// docs/autopilot.md holds the key tables between the markers of
// tests/docs/config_key_tables_test.cpp (<!-- keys: NAME --> ... <!-- /keys -->);
// they must be what the declarations say. LAUV_UPDATE_DOCS=1 writes them
// there instead of checking (then read the diff).
void expect_table_in_docs(const std::string& name, const std::vector<model::ConfigKeyRow>& rows) {
  const std::string path = LAUV_SOURCE_DIR "/docs/autopilot.md";
  std::string doc = read_text(path);
  const std::string begin = "<!-- keys: " + name + " -->\n";
  const std::size_t b = doc.find(begin);
  ASSERT_NE(b, std::string::npos) << begin;
  const std::size_t start = b + begin.size(), e = doc.find("<!-- /keys -->", start);
  ASSERT_NE(e, std::string::npos) << name;
  const std::string expected = model::ConfigKeyTable::markdown(rows);
  if (std::getenv("LAUV_UPDATE_DOCS") != nullptr) {
    doc.replace(start, e - start, expected);
    std::ofstream(path, std::ios::binary) << doc;
    return;
  }
  EXPECT_EQ(doc.substr(start, e - start), expected)
      << "docs/autopilot.md's table '" << name
      << "' is not the declaration's (LAUV_UPDATE_DOCS=1 rewrites it)";
}

TEST(ControllerFile, KeyTablesOfTheDocsAreTheDeclarations) {
  expect_table_in_docs("controller", model::ConfigKeyTable::rows_of<ControllerConfig>());
  expect_table_in_docs("mission", model::ConfigKeyTable::rows_of<Mission>());
}

}  // namespace
}  // namespace lauv::autopilot
