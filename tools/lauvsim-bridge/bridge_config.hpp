// lauvsim-bridge's configuration (config/bridge/shore-link.yaml): the two DDS
// domains and their Cyclone profiles, the topics forwarded each way with
// their rate limits, and the link's bandwidth budget. Its keys are declared
// once, below (serialize(), model/config_field.hpp), and read as strictly as
// every other lauvsim file: an unknown key (a typo such as
// budget_byte_per_s), a duplicate or missing key, a wrong type, a value out of
// its range or a broken rule is a model::ConfigFileError "file:line: key:
// problem", before any DDS entity exists.
//
// Loading is read, then override, then validate (as the daemon's): the
// command line replaces what it replaces and marks it in the ConfigOrigin
// (origin.override_key), and the one validation checks every rule, so a value
// from the command line fails as "command line: --option: problem".
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "lauv/dds/domain.hpp"
#include "lauv/dds/topics.hpp"
#include "lauv/drivers/topic_catalogue.hpp"
#include "lauv/model/config_field.hpp"

namespace lauv::bridge {

enum class ToWhere { kShore, kVehicle };

/// QoS of the side that is not the catalogue's: `latched` (reliable,
/// keep-last 1, transient-local: a shore console that starts late sees the
/// last value at once) or `best_effort` (the catalogue's sensor QoS).
enum class FarQos { kLatched, kBestEffort };

/// One entry of to_shore or to_vehicle, as the file gives it.
struct TopicEntry {
  std::string topic;  // the catalogue's name: "truth", "lauvsim/telemetry", "abort"
  double rate_hz = 1.0;
};
/// A to_shore entry: written on the shore side with the QoS it names.
struct ShoreTopic : TopicEntry {
  FarQos shore_qos = FarQos::kLatched;
};
/// A to_vehicle entry: written on the vehicle side with the catalogue's QoS
/// (so shore_qos is an unknown key there).
struct VehicleTopic : TopicEntry {};

struct BridgeConfig {
  std::string vehicle = "lauv_1";
  dds::DomainConfig vehicle_side;  // the daemon's domain
  dds::DomainConfig shore_side;
  double budget_bytes_per_s = 1000;  // serialized payload, both directions; 0: no budget
  double report_period_s = 10;
  std::vector<ShoreTopic> to_shore;
  std::vector<VehicleTopic> to_vehicle;
};

/// A forwarded topic, resolved against the catalogue and the vehicle name.
struct Route {
  const dds::TopicSpec* spec = nullptr;
  std::string topic;  // full name, "<vehicle>/truth" or "lauvsim/telemetry"
  double rate_hz = 1.0;
  ToWhere to = ToWhere::kShore;
  FarQos far_qos = FarQos::kLatched;
};

/// Every route of a validated configuration: to_shore, then to_vehicle.
std::vector<Route> routes(const BridgeConfig& c);

/// Reads `path` without validating it: for a caller that replaces values
/// (the command line, marking them with origin.override_key) and then calls
/// validate(). Throws model::ConfigFileError.
BridgeConfig read_config(const std::filesystem::path& path, model::ConfigOrigin& origin);
/// The one check of every range and rule. Throws model::ConfigFileError.
void validate(const BridgeConfig& c, const model::ConfigOrigin& origin);
/// Reads and validates `path`. Throws model::ConfigFileError.
BridgeConfig load_config(const std::filesystem::path& path);
/// The same from text in memory; relative profile paths resolve against
/// `base_dir`, `source` names the text in errors.
BridgeConfig parse_config(const std::string& yaml_text, const std::string& source,
                          const std::filesystem::path& base_dir);

// ---------------------------------------------------------------------------
// The declaration.

/// "" if `topic` is in the catalogue and the daemon publishes it (to the
/// shore) or subscribes to it (to the vehicle), else why not.
std::string route_problem(const std::string& topic, ToWhere to);
/// "" if list[i] names a topic no earlier entry of the list (`list_key`) names.
template <class Entry>
std::string duplicate_topic_problem(const std::vector<Entry>& list, std::size_t i,
                                    const std::string& list_key) {
  for (std::size_t j = 0; j < i && i < list.size(); ++j) {
    if (list[j].topic == list[i].topic)
      return "'" + list[i].topic + "' is listed twice (also " + list_key + "[" + std::to_string(j) +
             "])";
  }
  return "";
}
/// "" if the profile is empty (the built-in one) or a readable file.
std::string profile_problem(const std::filesystem::path& profile);

template <class A>
void serialize_topic(A& a, TopicEntry& t) {
  a.field("topic", t.topic,
          {.required = true,
           .doc = "a catalogue name (docs/topics.md); to_shore: one the daemon publishes (truth, "
                  "gps, lauvsim/telemetry, ...), to_vehicle: one it subscribes to (abort)"});
  a.field("rate_hz", t.rate_hz,
          {.unit = "Hz",
           .range = model::above_up_to(0, 1000),
           .required = true,
           .doc = "at most this many samples a second, the newest each time"});
}
template <class A>
void serialize(A& a, ShoreTopic& t) {
  serialize_topic(a, t);
  a.choice("shore_qos", t.shore_qos,
           {{"latched", FarQos::kLatched}, {"best_effort", FarQos::kBestEffort}},
           {.doc = "latched (reliable, keep-last 1, transient-local) or best_effort (the sensor "
                   "QoS)"});
}
template <class A>
void serialize(A& a, VehicleTopic& t) {
  serialize_topic(a, t);
}

/// One side's domain, profile and security (dds::DomainConfig's file keys).
template <class A>
void serialize_side(A& a, dds::DomainConfig& d, const char* domain_doc) {
  a.field("domain", d.domain_id,
          {.range = model::between(0, dds::kMaxDomainId),
           .required = true,
           .why = "Cyclone's default port mapping ends there",
           .doc = domain_doc});
  a.field("profile", d.profile,
          {.what = "Cyclone DDS profile",
           .doc = "Cyclone XML, relative to this file; none or \"\": the built-in loopback"});
  a.rule("profile", [&](const auto&) { return profile_problem(d.profile); });
  a.section("security", d.security,
            {.doc = "DDS Security on this side: the bridge's identity (docs/security.md); none: "
                    "off"});
}

/// The routes of `list` (to_shore or to_vehicle): the catalogue, the direction, no topic twice.
template <class A, class Entry>
void route_rules(A& a, const char* list_key, const std::vector<Entry>& list, ToWhere to) {
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string key = std::string(list_key) + "[" + std::to_string(i) + "].topic";
    a.rule(key.c_str(), [&list, i, to](const auto&) { return route_problem(list[i].topic, to); });
    a.rule(key.c_str(), [&list, i, list_key](const auto&) {
      return duplicate_topic_problem(list, i, list_key);
    });
  }
}

template <class A>
void serialize(A& a, BridgeConfig& c) {
  a.field("vehicle", c.vehicle,
          {.doc = "the daemon's vehicle name: per-vehicle topics are `<vehicle>/<device>`"});
  a.rule("vehicle", [&](const auto&) { return drivers::vehicle_name_problem(c.vehicle); });
  a.group("vehicle_side",
          [&](auto& s) { serialize_side(s, c.vehicle_side, "the daemon's (its dds.domain)"); },
          {.required = true, .doc = "the daemon's domain, on the vehicle's own computer"});
  a.group("shore_side",
          [&](auto& s) { serialize_side(s, c.shore_side, "must differ from the vehicle's"); },
          {.required = true, .doc = "the radio link's domain"});
  a.rule("shore_side.domain", [&](const auto&) -> std::string {
    return c.vehicle_side.domain_id == c.shore_side.domain_id
               ? "the vehicle and shore domains must differ (both are " +
                     std::to_string(c.shore_side.domain_id) + ")"
               : "";
  });
  a.field("budget_bytes_per_s", c.budget_bytes_per_s,
          {.unit = "B/s",
           .range = model::at_least(0),
           .doc = "serialized payload, both directions together; a warning each report period "
                  "over it; 0: no budget"});
  a.field("report_period_s", c.report_period_s,
          {.unit = "s",
           .range = model::between(0.1, 3600),
           .doc = "how often the bytes/s line is logged"});
  a.sections("to_shore", c.to_shore,
             {.doc = "topics the daemon publishes, forwarded to the shore"});
  a.sections("to_vehicle", c.to_vehicle,
             {.doc = "topics the daemon subscribes to (the abort), forwarded to the vehicle"});
  route_rules(a, "to_shore", c.to_shore, ToWhere::kShore);
  route_rules(a, "to_vehicle", c.to_vehicle, ToWhere::kVehicle);
  a.rule("to_shore", [&](const auto&) -> std::string {
    return c.to_shore.empty() && c.to_vehicle.empty()
               ? "no topics to forward (to_shore and to_vehicle are both empty)"
               : "";
  });
}

}  // namespace lauv::bridge
