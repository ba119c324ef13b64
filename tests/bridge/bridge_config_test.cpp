// lauvsim-bridge's configuration file, in process: the shipped profile reads
// as it says; it is as strict as every other lauvsim file (a typo of a key, an
// unknown key inside a topic entry, a duplicate key, a wrong type are errors
// at their file:line: key); the routes' rules (the catalogue, the direction,
// rates, no topic twice, different domains) hold; the budget defaults to
// 1000 B/s; and a command-line value fails the same validation, named by its
// option. Expected lines are found in the edited text itself.
#include "bridge_config.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <string>

#include "config_text.hpp"
#include "lauv/model/config_key_table.hpp"
#include "lauv/model/config_reader.hpp"
#include "lauv/model/yaml_reader.hpp"

namespace lauv::bridge {
namespace {

using test_support::line_of;
using test_support::read_text;
using test_support::replace_once;

const std::string kDir = LAUV_SOURCE_DIR "/config/bridge";

std::string shipped_text() {
  return read_text(kDir + "/shore-link.yaml");
}

BridgeConfig parse(const std::string& text) {
  return parse_config(text, "b.yaml", kDir);
}

// Parses `text`, expecting a ConfigFileError at `line` naming `key` and containing `words`.
void expect_error(const std::string& text, int line, const std::string& key,
                  const std::string& words) {
  try {
    parse(text);
    ADD_FAILURE() << "accepted:\n" << text;
  } catch (const model::ConfigFileError& e) {
    EXPECT_EQ(e.file(), "b.yaml") << e.what();
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("b.yaml:" + std::to_string(line) + ": " + key),
              std::string::npos)
        << e.what();
  }
}

TEST(BridgeConfig, ShippedProfileReadsAsWritten) {
  const BridgeConfig c = load_config(kDir + "/shore-link.yaml");
  EXPECT_EQ(c.vehicle, "lauv_1");
  EXPECT_EQ(c.vehicle_side.domain_id, 73u);
  EXPECT_EQ(c.shore_side.domain_id, 74u);
  EXPECT_EQ(c.vehicle_side.profile, kDir + "/../cyclonedds/vehicle-local.xml");
  EXPECT_EQ(c.shore_side.profile, kDir + "/../cyclonedds/shore-link.xml");
  EXPECT_DOUBLE_EQ(c.budget_bytes_per_s, 1000.0);
  EXPECT_DOUBLE_EQ(c.report_period_s, 10.0);
  ASSERT_EQ(c.to_shore.size(), 8u);
  ASSERT_EQ(c.to_vehicle.size(), 1u);
  const std::vector<Route> r = routes(c);
  ASSERT_EQ(r.size(), 9u);
  EXPECT_EQ(r[0].topic, "lauv_1/truth");
  EXPECT_EQ(r[0].to, ToWhere::kShore);
  EXPECT_EQ(r[0].far_qos, FarQos::kLatched);
  EXPECT_DOUBLE_EQ(r[4].rate_hz, 0.5);  // lbl
  EXPECT_EQ(r[7].topic, "lauvsim/telemetry");
  EXPECT_EQ(r[8].topic, "lauv_1/abort");
  EXPECT_EQ(r[8].to, ToWhere::kVehicle);
  for (const Route& route : r)
    EXPECT_NE(route.spec, nullptr) << route.topic;
}

TEST(BridgeConfig, BudgetDefaultsTo1000AndZeroMeansNone) {
  const std::string without = replace_once(shipped_text(), "budget_bytes_per_s: 1000\n", "");
  EXPECT_DOUBLE_EQ(parse(without).budget_bytes_per_s, 1000.0);
  EXPECT_DOUBLE_EQ(BridgeConfig{}.budget_bytes_per_s, 1000.0);
  const std::string none =
      replace_once(shipped_text(), "budget_bytes_per_s: 1000\n", "budget_bytes_per_s: 0\n");
  EXPECT_DOUBLE_EQ(parse(none).budget_bytes_per_s, 0.0);
  expect_error(
      replace_once(shipped_text(), "budget_bytes_per_s: 1000\n", "budget_bytes_per_s: -5\n"),
      line_of(shipped_text(), "budget_bytes_per_s:"), "budget_bytes_per_s", "must be >= 0 B/s");
}

// The typo that used to switch the budget check off without a word.
TEST(BridgeConfig, BudgetTypoIsAnUnknownKeyAtItsLine) {
  const std::string text =
      replace_once(shipped_text(), "budget_bytes_per_s: 1000\n", "budget_byte_per_s: 10\n");
  expect_error(text, line_of(text, "budget_byte_per_s"), "budget_byte_per_s", "unknown key");
}

TEST(BridgeConfig, UnknownKeyInsideATopicEntryIsRefused) {
  std::string text = replace_once(shipped_text(), "{topic: gps, rate_hz: 1}",
                                  "{topic: gps, rate_hz: 1, qos: latched}");
  expect_error(text, line_of(text, "qos: latched"), "to_shore[2].qos", "unknown key");
  text = replace_once(shipped_text(), "{topic: dvl, rate_hz: 1}",
                      "{topic: dvl, rate_hz: 1, shore_qo: best_effort}");
  expect_error(text, line_of(text, "shore_qo:"), "to_shore[3].shore_qo", "unknown key");
  text = replace_once(shipped_text(), "{topic: abort, rate_hz: 5}",
                      "{topic: abort, rate_hz: 5, shore_qos: latched}");
  expect_error(text, line_of(text, "shore_qos: latched"), "to_vehicle[0].shore_qos",
               "unknown key");  // the vehicle side has the catalogue's QoS
  text = replace_once(shipped_text(), "{topic: gps, rate_hz: 1}",
                      "{topic: gps, rate_hz: 1, shore_qos: sometimes}");
  expect_error(text, line_of(text, "sometimes"), "to_shore[2].shore_qos", "best_effort");
}

TEST(BridgeConfig, UnknownDuplicateMissingAndMistypedKeysAreRefused) {
  const std::string s = shipped_text();
  std::string text = replace_once(s, "  domain: 74 ", "  domian: 74 ");
  expect_error(text, line_of(text, "domian"), "shore_side.domian", "unknown key");
  text = replace_once(s, "report_period_s: 10 ", "report_period_s: 10\nreport_period_s: 5 ");
  expect_error(text, line_of(text, "report_period_s: 5"), "report_period_s", "duplicate");
  text = replace_once(s, "{topic: gps, rate_hz: 1}", "{topic: gps, rate_hz: fast}");
  expect_error(text, line_of(text, "fast"), "to_shore[2].rate_hz", "fast");
  text = replace_once(s, "{topic: gps, rate_hz: 1}", "{topic: gps}");
  expect_error(text, line_of(text, "{topic: gps}"), "to_shore[2].rate_hz", "missing");
  text = replace_once(s, "  domain: 74 ", "  domain: -1 ");
  expect_error(text, line_of(text, "domain: -1"), "shore_side.domain", "");
  text = replace_once(s, "  domain: 74 ", "  domain: 233 ");
  expect_error(text, line_of(text, "domain: 233"), "shore_side.domain", "232");
}

TEST(BridgeConfig, RoutesMustBeInTheCatalogueGoTheRightWayAndAppearOnce) {
  const std::string s = shipped_text();
  std::string text = replace_once(s, "{topic: gps, rate_hz: 1}", "{topic: gsp, rate_hz: 1}");
  expect_error(text, line_of(text, "gsp"), "to_shore[2].topic", "'gsp' is not a topic");
  text = replace_once(s, "{topic: gps, rate_hz: 1}", "{topic: thruster/command, rate_hz: 1}");
  expect_error(text, line_of(text, "thruster/command"), "to_shore[2].topic", "goes the other way");
  text = replace_once(s, "{topic: abort, rate_hz: 5}", "{topic: imu, rate_hz: 5}");
  expect_error(text, line_of(text, "{topic: imu"), "to_vehicle[0].topic", "goes the other way");
  text = replace_once(s, "{topic: gps, rate_hz: 1}", "{topic: truth, rate_hz: 1}");
  expect_error(text, line_of(s, "{topic: gps, rate_hz: 1}"), "to_shore[2].topic",
               "'truth' is listed twice (also to_shore[0])");
  text = replace_once(s, "{topic: gps, rate_hz: 1}", "{topic: gps, rate_hz: 0}");
  expect_error(text, line_of(text, "rate_hz: 0}"), "to_shore[2].rate_hz", "(0, 1000] Hz");
  text = replace_once(s, "{topic: gps, rate_hz: 1}", "{topic: gps, rate_hz: 1001}");
  expect_error(text, line_of(text, "1001"), "to_shore[2].rate_hz", "(0, 1000] Hz");
}

TEST(BridgeConfig, DomainsMustDifferAndTheVehicleNameMustNameTopics) {
  const std::string s = shipped_text();
  std::string text = replace_once(s, "  domain: 74 ", "  domain: 73 ");
  expect_error(text, line_of(s, "  domain: 74 "), "shore_side.domain", "must differ");
  text = replace_once(s, "vehicle: lauv_1 ", "vehicle: lauv-1 ");
  expect_error(text, 3, "vehicle", "letters, digits and '_'");
  text = replace_once(s, "profile: ../cyclonedds/shore-link.xml",
                      "profile: ../cyclonedds/no-such.xml");
  expect_error(text, line_of(text, "no-such.xml"), "shore_side.profile", "cannot read");
}

TEST(BridgeConfig, EmptyListsAreRefused) {
  std::string text = "vehicle_side: {domain: 73}\nshore_side: {domain: 74}\n";
  expect_error(text, 1, "to_shore", "no topics to forward");
  text += "to_vehicle:\n  - {topic: abort, rate_hz: 5}\n";
  const BridgeConfig c = parse(text);
  EXPECT_TRUE(c.vehicle_side.profile.empty());  // the built-in loopback profile
  EXPECT_EQ(routes(c).size(), 1u);
  expect_error("vehicle_side: {domain: 73}\n", 1, "shore_side", "missing");
}

// The command line replaces values after reading; the one validation names
// the option that set a bad one.
TEST(BridgeConfig, CommandLineValuesPassTheSameValidation) {
  model::ConfigOrigin origin;
  BridgeConfig c = read_config(kDir + "/shore-link.yaml", origin);
  validate(c, origin);
  auto expect_option_error = [&](const std::string& option, const std::string& words) {
    try {
      validate(c, origin);
      ADD_FAILURE() << option << " accepted";
    } catch (const model::ConfigFileError& e) {
      EXPECT_EQ(e.file(), "command line") << e.what();
      EXPECT_EQ(e.line(), 0) << e.what();
      EXPECT_EQ(e.key(), option) << e.what();
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  c.shore_side.domain_id = 73;
  origin.override_key("shore_side.domain", "--shore-domain");
  expect_option_error("--shore-domain", "must differ");
  c.shore_side.domain_id = 161;
  c.vehicle_side.domain_id = 160;
  origin.override_key("vehicle_side.domain", "--vehicle-domain");
  validate(c, origin);
  c.budget_bytes_per_s = -1;
  origin.override_key("budget_bytes_per_s", "--budget");
  expect_option_error("--budget", "must be >= 0");
  c.budget_bytes_per_s = 10;
  c.report_period_s = 0;
  origin.override_key("report_period_s", "--report-period");
  expect_option_error("--report-period", "[0.1, 3600]");
  c.report_period_s = 1;
  c.vehicle_side.profile = "/nonexistent/vehicle.xml";
  origin.override_key("vehicle_side.profile", "--vehicle-profile");
  expect_option_error("--vehicle-profile", "cannot read");
  c.vehicle_side.profile.clear();  // "": the built-in loopback
  c.vehicle = "lauv_2";
  origin.override_key("vehicle", "--vehicle");
  validate(c, origin);
  EXPECT_EQ(routes(c)[0].topic, "lauv_2/truth");
  c.vehicle = "";
  expect_option_error("--vehicle", "1..31");
}

// docs/shore.md's key table (between the markers of
// tests/docs/config_key_tables_test.cpp) is the declaration's.
// LAUV_UPDATE_DOCS=1 writes it there instead of checking (then read the diff).
TEST(BridgeConfig, KeyTableOfTheDocsIsTheDeclaration) {
  const std::string path = LAUV_SOURCE_DIR "/docs/shore.md";
  std::string doc = read_text(path);
  const std::string begin = "<!-- keys: bridge -->\n";
  const std::size_t b = doc.find(begin);
  ASSERT_NE(b, std::string::npos) << begin;
  const std::size_t start = b + begin.size(), e = doc.find("<!-- /keys -->", start);
  ASSERT_NE(e, std::string::npos);
  const std::string expected =
      model::ConfigKeyTable::markdown(model::ConfigKeyTable::rows_of<BridgeConfig>());
  if (std::getenv("LAUV_UPDATE_DOCS") != nullptr) {
    doc.replace(start, e - start, expected);
    std::ofstream(path, std::ios::binary) << doc;
    return;
  }
  EXPECT_EQ(doc.substr(start, e - start), expected)
      << "docs/shore.md's key table is not the declaration's (LAUV_UPDATE_DOCS=1 rewrites it)";
}

}  // namespace
}  // namespace lauv::bridge
