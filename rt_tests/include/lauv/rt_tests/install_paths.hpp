// Where a measurement program finds the daemon and its default configuration:
// in the source and build trees it was built from when they are still there
// (a developer's machine), else where the package installed them (the
// vehicle's board, lauvsim-tools: docs/deployment.md).
#pragma once

#include <string>

namespace lauv::rt_tests {

/// The folder holding lauvsimd.yaml, vehicles/, devices/ and cyclonedds/,
/// without a trailing slash.
std::string config_dir();

/// The lauvsimd binary to start.
std::string lauvsimd_path();

}  // namespace lauv::rt_tests
