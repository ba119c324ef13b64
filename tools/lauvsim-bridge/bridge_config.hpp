// lauvsim-bridge's configuration (config/bridge/shore-link.yaml): the two DDS
// domains and their Cyclone profiles, the topics forwarded each way with
// their rate limits, and the link's bandwidth budget. Loaded and checked in
// one place so that a bad file is one clear error before any DDS entity
// exists.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "lauv/dds/domain.hpp"
#include "lauv/dds/topics.hpp"

namespace lauv::bridge {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class ToWhere { kShore, kVehicle };

/// QoS of the side that is not the catalogue's: `latched` (reliable,
/// keep-last 1, transient-local: a shore console that starts late sees the
/// last value at once) or `best_effort` (the catalogue's sensor QoS).
enum class FarQos { kLatched, kBestEffort };

struct Route {
  const dds::TopicSpec* spec = nullptr;
  std::string topic;  // full name, "<vehicle>/truth" or "lauvsim/telemetry"
  double rate_hz = 1.0;
  ToWhere to = ToWhere::kShore;
  FarQos far_qos = FarQos::kLatched;
};

struct BridgeConfig {
  std::string vehicle = "lauv_1";
  dds::DomainConfig vehicle_side;  // the daemon's domain
  dds::DomainConfig shore_side;
  double budget_bytes_per_s = 0;  // serialized payload, both directions; 0: no budget
  double report_period_s = 10;
  std::vector<Route> routes;
};

/// Parses the YAML text; relative profile paths are taken relative to
/// `base_dir` (the configuration file's folder). Throws ConfigError.
BridgeConfig parse_config(const std::string& yaml_text, const std::filesystem::path& base_dir);
/// Reads and parses `path`. Throws ConfigError.
BridgeConfig load_config(const std::filesystem::path& path);
/// Checks the values that the command line may have replaced. Throws ConfigError.
void validate(const BridgeConfig& c);

}  // namespace lauv::bridge
