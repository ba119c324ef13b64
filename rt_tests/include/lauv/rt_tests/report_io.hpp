// The files every measurement program reads and writes: the text output of
// the baseline tools (cyclictest, ddsperf, the daemon's log) and its own JSON
// report.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace lauv::rt_tests {

/// The whole file; "" if it cannot be read (a tool that wrote nothing).
std::string read_text(const std::string& path);

/// Writes `report` indented, with a final newline; false (and a message on
/// stderr naming the file) if it could not be written.
bool write_json(const std::string& path, const nlohmann::json& report);

}  // namespace lauv::rt_tests
