// A small MCAP writer (https://mcap.dev/spec), the open log format that
// Foxglove and the ROS 2 tools read. Why our own: Debian ships no MCAP library,
// and the subset a recorder needs (unindexed-compression chunks, message
// indexes, a summary) is a few hundred lines of the published layout.
//
// Layout, chosen so that a file cut anywhere (a SIGKILL, a power loss) stays
// readable up to the last chunk that reached the file:
//   magic, Header,
//   data section:  Schema and Channel records, each written BEFORE the first
//                  chunk that uses it, then Chunk records (Message records,
//                  compression "", CRC32 of the content), each followed by one
//                  MessageIndex record per channel it holds;
//   DataEnd (CRC of the data section), summary section (Schemas, Channels,
//   Statistics, ChunkIndexes), SummaryOffsets, Footer (CRC of the summary), magic.
// The summary is only written by close(); without it a reader scans the data
// section from the start (McapReader, @mcap/core's McapStreamReader).
//
// Errors: the constructor throws McapError if the file cannot be created; a
// failed write (disk full, I/O error) does not throw: the writer enters a
// failed state, keeps counting what it could not write, and never writes again
// (the file stays valid up to its last complete chunk).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <map>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace lauv::recording {

class McapError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct McapWriterOptions {
  /// A chunk is closed once its records reach this many bytes (or by flush()).
  std::size_t chunk_size = 1024 * 1024;
  /// fdatasync() after every flush(): survives a power loss, not only a kill.
  bool sync_on_flush = false;
};

class McapWriter {
 public:
  /// Creates (truncates) `path` and writes the magic and the Header record.
  /// Throws McapError naming the file and the reason if it cannot be opened.
  McapWriter(const std::filesystem::path& path, std::string_view profile, std::string_view library,
             const McapWriterOptions& options = {});
  /// close().
  ~McapWriter();
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  /// Writes a Schema record (e.g. encoding "omgidl", name "lauv::msg::Imu",
  /// data the IDL text); returns its id (1, 2, ...; 0 means "no schema").
  /// Throws McapError after 65535 schemas or after close().
  std::uint16_t add_schema(std::string_view name, std::string_view encoding, std::string_view data);
  /// Writes a Channel record (message_encoding e.g. "cdr"); returns its id (1, 2, ...).
  /// Throws McapError for an unknown schema id, after 65535 channels or after close().
  std::uint16_t add_channel(std::uint16_t schema_id, std::string_view topic,
                            std::string_view message_encoding,
                            const std::map<std::string, std::string>& metadata = {});

  /// Appends a Message record to the open chunk (closing it first if it is
  /// full; a closed chunk is written and fflush()ed at once, so it survives a
  /// kill of the process). Times are ns (log_time: when recorded; publish_time: when sent).
  /// False if the writer has failed or is closed (counted in write_failures())
  /// or the channel is unknown (counted in rejected_messages()).
  bool write_message(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time,
                     std::uint64_t publish_time, std::span<const std::uint8_t> data);

  /// Closes the open chunk, hands everything to the kernel (fflush) and, with
  /// sync_on_flush, to the disk. After it returns true, a kill of the process
  /// loses nothing written before. False once the writer has failed.
  bool flush();

  /// Last chunk, DataEnd, summary, SummaryOffsets, Footer, magic; closes the
  /// file. Idempotent. False if anything could not be written.
  bool close();

  bool failed() const noexcept { return failed_; }
  bool closed() const noexcept { return file_ == nullptr; }
  /// The first error, with the file name and errno text ("" if none).
  const std::string& error() const noexcept { return error_; }
  /// Messages (and other records) that could not be written because of a failure.
  std::uint64_t write_failures() const noexcept { return write_failures_; }
  /// Messages refused for an unknown channel id.
  std::uint64_t rejected_messages() const noexcept { return rejected_; }
  std::uint64_t message_count() const noexcept { return message_count_; }
  std::uint32_t chunk_count() const noexcept { return static_cast<std::uint32_t>(chunks_.size()); }
  /// Bytes handed to the file so far (its size once flushed).
  std::uint64_t bytes_written() const noexcept { return offset_; }
  const std::filesystem::path& path() const noexcept { return path_; }

 private:
  struct ChunkIndexEntry {
    std::uint64_t start_time, end_time, chunk_offset, chunk_length, index_length, records_size;
    std::map<std::uint16_t, std::uint64_t> index_offsets;
  };
  struct Schema {
    std::string name, encoding, data;
  };
  struct Channel {
    std::uint16_t schema_id;
    std::string topic, encoding;
    std::map<std::string, std::string> metadata;
  };

  bool write_bytes(std::span<const std::uint8_t> bytes);
  bool close_chunk();
  void fail(const std::string& what, int err);
  void encode_schema(std::vector<std::uint8_t>& out, std::uint16_t id, const Schema& s) const;
  void encode_channel(std::vector<std::uint8_t>& out, std::uint16_t id, const Channel& c) const;

  std::filesystem::path path_;
  McapWriterOptions options_;
  std::FILE* file_ = nullptr;
  std::uint64_t offset_ = 0;    // bytes handed to the FILE so far
  std::uint32_t data_crc_ = 0;  // running CRC32 of everything before DataEnd
  bool failed_ = false;
  std::string error_;
  std::uint64_t write_failures_ = 0;
  std::uint64_t rejected_ = 0;

  std::vector<Schema> schemas_;    // id = index + 1
  std::vector<Channel> channels_;  // id = index + 1
  std::map<std::uint16_t, std::uint64_t> channel_counts_;
  std::uint64_t message_count_ = 0;
  std::uint64_t first_time_ = 0, last_time_ = 0;

  // The open chunk: its records, time range and per-channel (log_time, offset).
  std::vector<std::uint8_t> chunk_;
  std::uint64_t chunk_start_ = 0, chunk_end_ = 0;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_index_;
  std::vector<ChunkIndexEntry> chunks_;
  std::vector<std::uint8_t> scratch_;
};

}  // namespace lauv::recording
