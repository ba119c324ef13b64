#include "lauv/recording/mcap_writer.hpp"

#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "mcap_format.hpp"

namespace lauv::recording {

using mcap::Encoder;
using mcap::Op;

namespace {

std::uint32_t crc_update(std::uint32_t crc, std::span<const std::uint8_t> b) {
  // zlib's crc32 is the CRC-32 (ISO-HDLC) the spec asks for; feed it in
  // pieces small enough for its uInt length.
  while (!b.empty()) {
    const std::size_t n = std::min<std::size_t>(b.size(), 1u << 30);
    crc = static_cast<std::uint32_t>(crc32(crc, b.data(), static_cast<uInt>(n)));
    b = b.subspan(n);
  }
  return crc;
}

}  // namespace

McapWriter::McapWriter(const std::filesystem::path& path, std::string_view profile,
                       std::string_view library, const McapWriterOptions& options)
    : path_(path), options_(options) {
  file_ = std::fopen(path.c_str(), "wb");
  if (file_ == nullptr)
    throw McapError("cannot create the recording '" + path.string() + "': " + std::strerror(errno));
  data_crc_ = static_cast<std::uint32_t>(crc32(0, nullptr, 0));
  scratch_.clear();
  Encoder e(scratch_);
  e.raw(mcap::kMagic);
  const std::size_t at = e.begin_record(Op::kHeader);
  e.string(profile);
  e.string(library);
  e.end_record(at);
  write_bytes(scratch_);  // a failure shows at the first flush(), as for any write
}

McapWriter::~McapWriter() {
  close();
}

void McapWriter::fail(const std::string& what, int err) {
  if (!failed_)
    error_ = what + " '" + path_.string() + "': " + std::strerror(err);
  failed_ = true;
}

bool McapWriter::write_bytes(std::span<const std::uint8_t> bytes) {
  if (failed_ || file_ == nullptr)
    return false;
  if (bytes.empty())
    return true;
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) {
    fail("cannot write the recording", errno != 0 ? errno : EIO);
    return false;
  }
  offset_ += bytes.size();
  data_crc_ = crc_update(data_crc_, bytes);
  return true;
}

void McapWriter::encode_schema(std::vector<std::uint8_t>& out, std::uint16_t id,
                               const Schema& s) const {
  Encoder e(out);
  const std::size_t at = e.begin_record(Op::kSchema);
  e.u16(id);
  e.string(s.name);
  e.string(s.encoding);
  e.bytes32({reinterpret_cast<const std::uint8_t*>(s.data.data()), s.data.size()});
  e.end_record(at);
}

void McapWriter::encode_channel(std::vector<std::uint8_t>& out, std::uint16_t id,
                                const Channel& c) const {
  Encoder e(out);
  const std::size_t at = e.begin_record(Op::kChannel);
  e.u16(id);
  e.u16(c.schema_id);
  e.string(c.topic);
  e.string(c.encoding);
  const std::size_t map_at = e.begin_length(4);
  for (const auto& [k, v] : c.metadata) {
    e.string(k);
    e.string(v);
  }
  e.end_length(map_at, 4);
  e.end_record(at);
}

std::uint16_t McapWriter::add_schema(std::string_view name, std::string_view encoding,
                                     std::string_view data) {
  if (file_ == nullptr)
    throw McapError("add_schema after close of '" + path_.string() + "'");
  if (schemas_.size() >= 65535)
    throw McapError("too many schemas in '" + path_.string() + "'");
  schemas_.push_back({std::string(name), std::string(encoding), std::string(data)});
  const auto id = static_cast<std::uint16_t>(schemas_.size());
  // Straight to the data section, ahead of the open chunk that will use it.
  scratch_.clear();
  encode_schema(scratch_, id, schemas_.back());
  if (!write_bytes(scratch_))
    ++write_failures_;
  return id;
}

std::uint16_t McapWriter::add_channel(std::uint16_t schema_id, std::string_view topic,
                                      std::string_view message_encoding,
                                      const std::map<std::string, std::string>& metadata) {
  if (file_ == nullptr)
    throw McapError("add_channel after close of '" + path_.string() + "'");
  if (schema_id > schemas_.size())
    throw McapError("channel '" + std::string(topic) + "': unknown schema id " +
                    std::to_string(schema_id));
  if (channels_.size() >= 65535)
    throw McapError("too many channels in '" + path_.string() + "'");
  channels_.push_back({schema_id, std::string(topic), std::string(message_encoding), metadata});
  const auto id = static_cast<std::uint16_t>(channels_.size());
  scratch_.clear();
  encode_channel(scratch_, id, channels_.back());
  if (!write_bytes(scratch_))
    ++write_failures_;
  return id;
}

bool McapWriter::write_message(std::uint16_t channel_id, std::uint32_t sequence,
                               std::uint64_t log_time, std::uint64_t publish_time,
                               std::span<const std::uint8_t> data) {
  if (failed_ || file_ == nullptr) {
    ++write_failures_;
    return false;
  }
  if (channel_id == 0 || channel_id > channels_.size()) {
    ++rejected_;
    return false;
  }
  if (!chunk_.empty() &&
      chunk_.size() + mcap::kRecordPrefix + 22 + data.size() > options_.chunk_size)
    close_chunk();
  if (failed_) {
    ++write_failures_;
    return false;
  }
  if (chunk_.empty()) {
    chunk_start_ = log_time;
    chunk_end_ = log_time;
  }
  chunk_start_ = std::min(chunk_start_, log_time);
  chunk_end_ = std::max(chunk_end_, log_time);
  chunk_index_[channel_id].emplace_back(log_time, chunk_.size());
  Encoder e(chunk_);
  e.u8(static_cast<std::uint8_t>(Op::kMessage));
  e.u64(2 + 4 + 8 + 8 + data.size());
  e.u16(channel_id);
  e.u32(sequence);
  e.u64(log_time);
  e.u64(publish_time);
  e.raw(data);
  return true;
}

bool McapWriter::close_chunk() {
  if (chunk_.empty())
    return !failed_;
  std::uint64_t messages = 0;
  for (const auto& [id, entries] : chunk_index_)
    messages += entries.size();
  if (failed_) {
    write_failures_ += messages;
  } else {
    ChunkIndexEntry ix{};
    ix.start_time = chunk_start_;
    ix.end_time = chunk_end_;
    ix.chunk_offset = offset_;
    ix.records_size = chunk_.size();
    const std::uint32_t crc = crc_update(static_cast<std::uint32_t>(crc32(0, nullptr, 0)), chunk_);
    scratch_.clear();
    Encoder e(scratch_);
    e.u8(static_cast<std::uint8_t>(Op::kChunk));
    const std::uint64_t content = 8 + 8 + 8 + 4 + 4 + 8 + chunk_.size();
    e.u64(content);
    e.u64(chunk_start_);
    e.u64(chunk_end_);
    e.u64(chunk_.size());  // uncompressed_size
    e.u32(crc);            // uncompressed_crc
    e.string("");          // compression: none
    e.u64(chunk_.size());  // records, uint64 length prefix
    ix.chunk_length = mcap::kRecordPrefix + content;
    bool ok = write_bytes(scratch_) && write_bytes(chunk_);

    // One MessageIndex per channel of the chunk, entries in log_time order.
    scratch_.clear();
    const std::uint64_t index_start = offset_;
    for (auto& [id, entries] : chunk_index_) {
      std::stable_sort(entries.begin(), entries.end(),
                       [](const auto& a, const auto& b) { return a.first < b.first; });
      ix.index_offsets[id] = index_start + scratch_.size();
      Encoder m(scratch_);
      const std::size_t at = m.begin_record(Op::kMessageIndex);
      m.u16(id);
      m.u32(static_cast<std::uint32_t>(entries.size() * 16));
      for (const auto& [t, off] : entries) {
        m.u64(t);
        m.u64(off);
      }
      m.end_record(at);
    }
    ix.index_length = scratch_.size();
    ok = ok && write_bytes(scratch_);
    // Hand the chunk to the kernel now: a chunk counts as written only once
    // it is, so a disk-full error is counted against the messages it lost.
    if (ok && std::fflush(file_) != 0) {
      fail("cannot write the recording", errno);
      ok = false;
    }
    if (ok) {
      for (const auto& [id, entries] : chunk_index_)
        channel_counts_[id] += entries.size();
      if (message_count_ == 0 || ix.start_time < first_time_)
        first_time_ = ix.start_time;
      last_time_ = message_count_ == 0 ? ix.end_time : std::max(last_time_, ix.end_time);
      message_count_ += messages;
      chunks_.push_back(std::move(ix));
    } else {
      write_failures_ += messages;
    }
  }
  chunk_.clear();
  chunk_index_.clear();
  return !failed_;
}

bool McapWriter::flush() {
  if (file_ == nullptr)
    return false;
  close_chunk();
  if (failed_)
    return false;
  if (std::fflush(file_) != 0) {
    fail("cannot write the recording", errno);
    return false;
  }
  if (options_.sync_on_flush && ::fdatasync(fileno(file_)) != 0 && errno != EINVAL) {
    fail("cannot sync the recording", errno);
    return false;
  }
  return true;
}

bool McapWriter::close() {
  if (file_ == nullptr)
    return !failed_;
  close_chunk();
  if (!failed_) {
    // DataEnd carries the CRC of everything before it (magic included).
    scratch_.clear();
    Encoder d(scratch_);
    const std::size_t at = d.begin_record(Op::kDataEnd);
    d.u32(data_crc_);
    d.end_record(at);
    write_bytes(scratch_);

    const std::uint64_t summary_start = offset_;
    std::vector<std::uint8_t> summary;
    struct Group {
      Op op;
      std::uint64_t start, length;
    };
    std::vector<Group> groups;
    auto group = [&](Op op, auto&& encode) {
      const std::size_t begin = summary.size();
      encode();
      if (summary.size() > begin)
        groups.push_back({op, summary_start + begin, summary.size() - begin});
    };
    group(Op::kSchema, [&] {
      for (std::size_t i = 0; i < schemas_.size(); ++i)
        encode_schema(summary, static_cast<std::uint16_t>(i + 1), schemas_[i]);
    });
    group(Op::kChannel, [&] {
      for (std::size_t i = 0; i < channels_.size(); ++i)
        encode_channel(summary, static_cast<std::uint16_t>(i + 1), channels_[i]);
    });
    group(Op::kStatistics, [&] {
      Encoder s(summary);
      const std::size_t rec = s.begin_record(Op::kStatistics);
      s.u64(message_count_);
      s.u16(static_cast<std::uint16_t>(schemas_.size()));
      s.u32(static_cast<std::uint32_t>(channels_.size()));
      s.u32(0);  // attachments
      s.u32(0);  // metadata
      s.u32(static_cast<std::uint32_t>(chunks_.size()));
      s.u64(first_time_);
      s.u64(last_time_);
      const std::size_t map_at = s.begin_length(4);
      for (const auto& [id, n] : channel_counts_) {
        s.u16(id);
        s.u64(n);
      }
      s.end_length(map_at, 4);
      s.end_record(rec);
    });
    group(Op::kChunkIndex, [&] {
      for (const ChunkIndexEntry& c : chunks_) {
        Encoder s(summary);
        const std::size_t rec = s.begin_record(Op::kChunkIndex);
        s.u64(c.start_time);
        s.u64(c.end_time);
        s.u64(c.chunk_offset);
        s.u64(c.chunk_length);
        const std::size_t map_at = s.begin_length(4);
        for (const auto& [id, off] : c.index_offsets) {
          s.u16(id);
          s.u64(off);
        }
        s.end_length(map_at, 4);
        s.u64(c.index_length);
        s.string("");
        s.u64(c.records_size);  // compressed_size: no compression
        s.u64(c.records_size);  // uncompressed_size
        s.end_record(rec);
      }
    });
    const std::uint64_t summary_offset_start = summary_start + summary.size();
    {
      Encoder s(summary);
      for (const Group& g : groups) {
        const std::size_t rec = s.begin_record(Op::kSummaryOffset);
        s.u8(static_cast<std::uint8_t>(g.op));
        s.u64(g.start);
        s.u64(g.length);
        s.end_record(rec);
      }
      // Footer; its CRC covers the summary, the offsets and the footer up to the CRC.
      s.u8(static_cast<std::uint8_t>(Op::kFooter));
      s.u64(8 + 8 + 4);
      s.u64(summary_start);
      s.u64(summary_offset_start);
      s.u32(crc_update(static_cast<std::uint32_t>(crc32(0, nullptr, 0)), summary));
      s.raw(mcap::kMagic);
    }
    write_bytes(summary);
  }
  bool ok = !failed_;
  if (std::fflush(file_) != 0 && ok) {
    fail("cannot write the recording", errno);
    ok = false;
  }
  if (ok && options_.sync_on_flush && ::fdatasync(fileno(file_)) != 0 && errno != EINVAL) {
    fail("cannot sync the recording", errno);
    ok = false;
  }
  if (std::fclose(file_) != 0 && ok) {
    fail("cannot close the recording", errno);
    ok = false;
  }
  file_ = nullptr;
  return ok;
}

}  // namespace lauv::recording
