// The end-of-run summary of lauvsim-autopilot: printed, and as JSON for test
// harnesses (--json-summary).
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <ostream>
#include <string>

#include "lauv/autopilot/autopilot.hpp"

namespace lauv::autopilot {

struct TopicCount {
  std::uint64_t samples = 0;
  std::uint64_t lost = 0;     // gaps in header.seq
  std::uint64_t ignored = 0;  // from a second writer (another simulator), dropped
};

struct RunSummary {
  std::string result;  // "complete", "failed", "interrupted", "no data"
  std::string reason;  // why, unless complete
  std::string mode;    // "free-running" or "lockstep"
  std::int64_t last_tick = -1;
  std::uint64_t thruster_commands = 0, fin_commands = 0, acks = 0;
  std::map<std::string, TopicCount> topics;  // by topic name
};

void print_summary(std::ostream& out, const Autopilot& ap, const RunSummary& run);
/// Throws std::runtime_error if the file cannot be written.
void write_json_summary(const std::filesystem::path& path, const Autopilot& ap,
                        const RunSummary& run);

}  // namespace lauv::autopilot
