// The vehicle-to-shore chain as the shore tests run it, each part a real
// process: lauvsimd (fast mode at speed 1, so sim time runs like wall time
// without needing real-time rights) on a vehicle domain, and lauvsim-bridge
// with the shipped profile (config/bridge/shore-link.yaml, both Cyclone
// profiles) to a shore domain. Needs LAUVSIMD_EXE and BRIDGE_EXE.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "config_text.hpp"
#include "daemon_process.hpp"
#include "test_dir.hpp"

namespace lauv::test_support {

/// The shipped bridge profile with its Cyclone profile paths made absolute.
inline std::string shore_bridge_text() {
  std::string t = read_text(LAUV_SOURCE_DIR "/config/bridge/shore-link.yaml");
  t = replace_once(t, "../cyclonedds/vehicle-local.xml",
                   LAUV_SOURCE_DIR "/config/cyclonedds/vehicle-local.xml");
  return replace_once(t, "../cyclonedds/shore-link.xml",
                      LAUV_SOURCE_DIR "/config/cyclonedds/shore-link.xml");
}

/// The default daemon configuration, DDS on in `domain`, fast mode at speed 1.
inline std::string shore_daemon_text(int domain) {
  return set_key(with_dds(set_key(default_config_text(), "mode:", "fast"), domain),
                 "speed:", "1.0");
}

inline std::unique_ptr<DaemonProcess> start_shore_daemon(const TestDir& dir,
                                                         const std::string& text) {
  LaunchOptions o;
  // At the surface, with its acoustic devices heard there too: every stream has samples.
  o.args = {"--config", dir.write("lauvsimd.yaml", with_acoustics_at_surface(text, dir)).string()};
  return std::make_unique<DaemonProcess>(dir.path(), o);
}

/// lauvsim-bridge with the profile `text`; output in <dir>/<name>.stderr.
inline std::unique_ptr<DaemonProcess> start_bridge(const TestDir& dir, const std::string& text,
                                                   int vehicle_domain, int shore_domain,
                                                   const std::vector<std::string>& extra = {},
                                                   const std::string& name = "bridge") {
  LaunchOptions o;
  o.exe = BRIDGE_EXE;
  o.name = name;
  o.args = {"--config",         dir.write(name + ".yaml", text).string(),
            "--vehicle-domain", std::to_string(vehicle_domain),
            "--shore-domain",   std::to_string(shore_domain)};
  o.args.insert(o.args.end(), extra.begin(), extra.end());
  return std::make_unique<DaemonProcess>(dir.path(), o);
}

}  // namespace lauv::test_support
