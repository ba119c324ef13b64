// A tolerant MCAP reader for our own recordings and for checking them: it
// scans the file record by record from the start (it never trusts the
// summary), validates every chunk's CRC and the data-section and summary CRCs
// when present, and stops cleanly at the first record that is cut short or
// corrupt, reporting how far the file is valid. That is what a recording left
// by a killed process needs: everything up to its last complete chunk.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "lauv/recording/mcap_writer.hpp"  // McapError

namespace lauv::recording {

struct McapSchemaInfo {
  std::uint16_t id = 0;
  std::string name, encoding, data;
};

struct McapChannelInfo {
  std::uint16_t id = 0;
  std::uint16_t schema_id = 0;
  std::string topic, message_encoding;
  std::map<std::string, std::string> metadata;
  std::uint64_t message_count = 0;  // messages read from the valid part
};

struct McapMessageInfo {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time = 0, publish_time = 0;
  std::vector<std::uint8_t> data;
  std::uint32_t chunk = 0;  // index of the chunk it came from (0-based)
};

enum class McapStatus {
  kClosed,     // DataEnd, summary, Footer and closing magic present and consistent
  kTruncated,  // the file ends early (a killed writer): valid up to valid_bytes
  kCorrupt,    // a record is malformed or a CRC does not match: valid up to valid_bytes
};

struct McapReadResult {
  McapStatus status = McapStatus::kTruncated;
  std::string reason;  // why the scan stopped early ("" when closed)
  std::string profile, library;
  std::vector<McapSchemaInfo> schemas;
  std::vector<McapChannelInfo> channels;
  std::vector<McapMessageInfo> messages;  // empty unless keep_messages
  std::uint64_t message_count = 0;
  std::uint32_t valid_chunks = 0;  // complete chunks with a matching CRC
  std::uint64_t valid_bytes = 0;   // end of the last complete data record
  std::uint64_t file_size = 0;
  std::uint64_t first_log_time = 0, last_log_time = 0;  // 0, 0 without messages

  const McapChannelInfo* channel(std::uint16_t id) const;
  const McapSchemaInfo* schema(std::uint16_t id) const;
};

struct McapReadOptions {
  bool keep_messages = true;  // false: count only (large files)
};

/// Reads `path`. Throws McapError if it cannot be opened or does not start with
/// the MCAP magic and a Header; everything after that is reported in the result.
McapReadResult read_mcap(const std::filesystem::path& path, const McapReadOptions& options = {});

const char* to_string(McapStatus s) noexcept;

}  // namespace lauv::recording
