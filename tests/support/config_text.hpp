// The daemon configuration the tests start from: config/lauvsimd.yaml as
// shipped, with its vehicle file made absolute so the text works from any
// folder, plus small edits. Every edit must match exactly once, so a change
// to the shipped file makes a test fail loudly instead of quietly testing
// something else. Expected line numbers are found in the edited text itself,
// not taken from the code under test.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "test_dir.hpp"

namespace lauv::test_support {

inline const std::string kVehicleFile = LAUV_SOURCE_DIR "/config/vehicles/lauv.yaml";
inline const std::string kDeviceFile = LAUV_SOURCE_DIR "/config/devices/lauv.yaml";

/// `text` with the single occurrence of `from` replaced by `to`.
inline std::string replace_once(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  if (at == std::string::npos || text.find(from, at + 1) != std::string::npos) {
    ADD_FAILURE() << "'" << from << "' does not occur exactly once in the configuration text";
    return text;
  }
  return text.replace(at, from.size(), to);
}

/// Replaces the one line that starts with `prefix` (e.g. "  period_ms:") by
/// `prefix` + " " + `value`; its comment goes.
inline std::string set_key(std::string text, const std::string& prefix, const std::string& value) {
  std::size_t found = std::string::npos;
  int matches = 0;
  for (std::size_t start = 0; start < text.size();) {
    const std::size_t end = text.find('\n', start);
    if (text.compare(start, prefix.size(), prefix) == 0) {
      found = start;
      ++matches;
    }
    if (end == std::string::npos)
      break;
    start = end + 1;
  }
  if (matches != 1) {
    ADD_FAILURE() << "no single line starts with '" << prefix << "' (" << matches << " do)";
    return text;
  }
  const std::size_t end = text.find('\n', found);
  return text.replace(found, (end == std::string::npos ? text.size() : end) - found,
                      prefix + " " + value);
}

/// 1-based number of the first line containing `needle`; 0 if none does.
inline int line_of(const std::string& text, const std::string& needle) {
  const std::size_t at = text.find(needle);
  if (at == std::string::npos)
    return 0;
  int line = 1;
  for (std::size_t i = 0; i < at; ++i)
    line += text[i] == '\n' ? 1 : 0;
  return line;
}

/// config/lauvsimd.yaml with absolute vehicle and device files and DDS off
/// (tests that use DDS turn it on with their own domain: with_dds()).
inline std::string default_config_text() {
  std::string text =
      replace_once(read_text(LAUV_SOURCE_DIR "/config/lauvsimd.yaml"),
                   "vehicle_file: vehicles/lauv.yaml", "vehicle_file: " + kVehicleFile);
  text = replace_once(text, "devices: devices/lauv.yaml", "devices: " + kDeviceFile);
  return set_key(text, "  enabled:", "false");
}

/// DDS on, in `domain` (each test its own, design.md), loopback profile.
inline std::string with_dds(const std::string& text, int domain) {
  return set_key(set_key(text, "  enabled:", "true"), "  domain:", std::to_string(domain));
}

/// The default for runs of the binary: mode fast, STATUS/telemetry every 0.1 s.
inline std::string fast_config_text() {
  std::string text = set_key(default_config_text(), "mode:", "fast");
  return set_key(text, "  period_s:", "0.1");
}

/// `text` with lauv_1's device file a copy of the shipped one, written into
/// `dir`, whose acoustic devices work at the surface too (LBL and echo
/// sounder min_depth_m -1). On the LAUV they are silent at the surface; a test
/// of a dialect that needs a sample of every stream from a vehicle afloat
/// uses this.
inline std::string with_acoustics_at_surface(const std::string& text, const TestDir& dir) {
  std::string devices = read_text(kDeviceFile);
  devices = replace_once(devices, "  min_depth_m: 0.5            # no reply with the vehicle",
                         "  min_depth_m: -1.0           # no reply with the vehicle");
  devices = replace_once(devices, "  min_depth_m: 0.2            # not used at the surface",
                         "  min_depth_m: -1.0           # not used at the surface");
  const auto file = dir.write("devices-acoustics-at-surface.yaml", devices);
  return replace_once(text, "devices: " + kDeviceFile, "devices: " + file.string());
}

/// Adds a vehicle (LAUV file) after the existing ones, `north` m ahead.
inline std::string add_vehicle(const std::string& text, const std::string& name, double north) {
  return replace_once(text, "\nlogging:",
                      "\n  - name: " + name + "\n    vehicle_file: " + kVehicleFile +
                          "\n    initial:\n      position: [" + std::to_string(north) +
                          ", 0.0, 0.5]\n\nlogging:");
}

/// A varying ocean current: its Gauss-Markov stream is the one random source
/// the seed drives before the sensors exist (model/src/world.cpp).
inline std::string with_random_current(const std::string& text) {
  return set_key(text, "    sigma:", "0.05");
}

/// A short open-loop scenario for lauv_1 with commands through the first 1.5 s.
inline const char* const kShortScenario =
    "commands:\n"
    "  - {t: 0.0, vehicle: lauv_1, thruster: 0.77}\n"
    "  - {t: 0.5, vehicle: lauv_1, fins_deg: [0, 8, 0, 8]}\n"
    "  - {t: 1.2, vehicle: lauv_1, fins_deg: [5, 0, -5, 0]}\n"
    "  - {t: 1.5, vehicle: lauv_1, thruster: 0.3}\n";

// kShortScenario's commands and one fault of each kind (docs/faults.md),
// all within its 2 s, some overlapping, some to the end of the run.
inline const char* const kEveryFaultScenario =
    "commands:\n"
    "  - {t: 0.0, vehicle: lauv_1, thruster: 0.77}\n"
    "  - {t: 0.5, vehicle: lauv_1, fins_deg: [0, 8, 0, 8]}\n"
    "  - {t: 1.2, vehicle: lauv_1, fins_deg: [5, 0, -5, 0]}\n"
    "  - {t: 1.5, vehicle: lauv_1, thruster: 0.3}\n"
    "faults:\n"
    "  - {t: 0.1, duration: 0.5, vehicle: lauv_1, kind: stuck, device: depth}\n"
    "  - {t: 0.2, duration: 0.5, vehicle: lauv_1, kind: bias, device: imu, field: heading, "
    "bias: 0.2}\n"
    "  - {t: 0.3, vehicle: lauv_1, kind: drift, device: imu, field: angular_velocity, "
    "element: 2, drift: 0.01}\n"
    "  - {t: 0.4, duration: 1, vehicle: lauv_1, kind: noise, device: depth, sigma: 0.05}\n"
    "  - {t: 0.5, duration: 1, vehicle: lauv_1, kind: spikes, device: imu, field: "
    "specific_force, magnitude: 2, spike_rate: 5}\n"
    "  - {t: 0.6, duration: 0.5, vehicle: lauv_1, kind: dropout, device: ctd}\n"
    "  - {t: 0.7, duration: 0.5, vehicle: lauv_1, kind: delay, device: depth, delay: 0.25}\n"
    "  - {t: 0.8, duration: 0.5, vehicle: lauv_1, kind: invalid, device: dvl}\n"
    "  - {t: 0.0, duration: 1.5, vehicle: lauv_1, kind: no_fix, device: gps}\n"
    "  - {t: 0.9, duration: 0.5, vehicle: lauv_1, kind: fin_stuck, fin: 1}\n"
    "  - {t: 1.0, duration: 0.5, vehicle: lauv_1, kind: fin_range, fin: 0, max_angle_deg: 2}\n"
    "  - {t: 1.1, duration: 0.5, vehicle: lauv_1, kind: fin_slow, fin: 2, max_rate_deg_s: 20}\n"
    "  - {t: 0.2, duration: 0.5, vehicle: lauv_1, kind: thruster_efficiency, efficiency: 0.5}\n"
    "  - {t: 0.8, duration: 0.3, vehicle: lauv_1, kind: thruster_stuck, rpm: 1000}\n"
    "  - {t: 1.6, vehicle: lauv_1, kind: thruster_lost}\n"
    "  - {t: 0.5, duration: 1, vehicle: lauv_1, kind: leak, leak_rate: 2}\n";

}  // namespace lauv::test_support
