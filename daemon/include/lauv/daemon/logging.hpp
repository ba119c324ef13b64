// The daemon's logger (spdlog), set up from the configuration: under systemd
// (JOURNAL_STREAM set, sink auto) it writes to the journal with syslog levels
// so `journalctl -p warning` works; otherwise to stderr, or to a file. Only
// non-real-time threads log; the loop goes through LoopLog.
#pragma once

#include <spdlog/spdlog.h>

#include <memory>
#include <string>

#include "lauv/daemon/daemon_config.hpp"

namespace lauv::daemon {

/// Builds the logger and makes it spdlog's default. Throws std::runtime_error
/// if a log file cannot be opened. Returns the sink chosen ("journal", ...).
std::string setup_logging(const LoggingConfig& config);

}  // namespace lauv::daemon
