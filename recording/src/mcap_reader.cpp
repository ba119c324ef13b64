#include "lauv/recording/mcap_reader.hpp"

#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <optional>
#include <system_error>

#include "mcap_format.hpp"

namespace lauv::recording {

using mcap::Decoder;
using mcap::Op;

const McapChannelInfo* McapReadResult::channel(std::uint16_t id) const {
  for (const McapChannelInfo& c : channels)
    if (c.id == id)
      return &c;
  return nullptr;
}

const McapSchemaInfo* McapReadResult::schema(std::uint16_t id) const {
  for (const McapSchemaInfo& s : schemas)
    if (s.id == id)
      return &s;
  return nullptr;
}

const char* to_string(McapStatus s) noexcept {
  switch (s) {
    case McapStatus::kClosed:
      return "closed";
    case McapStatus::kTruncated:
      return "truncated";
    case McapStatus::kCorrupt:
      return "corrupt";
  }
  return "?";
}

namespace {

struct FileCloser {
  void operator()(std::FILE* f) const noexcept { std::fclose(f); }
};

std::uint32_t crc_of(std::uint32_t crc, std::span<const std::uint8_t> b) {
  while (!b.empty()) {
    const std::size_t n = std::min<std::size_t>(b.size(), 1u << 30);
    crc = static_cast<std::uint32_t>(crc32(crc, b.data(), static_cast<uInt>(n)));
    b = b.subspan(n);
  }
  return crc;
}

const char* op_name(std::uint8_t op) {
  switch (static_cast<Op>(op)) {
    case Op::kHeader:
      return "Header";
    case Op::kFooter:
      return "Footer";
    case Op::kSchema:
      return "Schema";
    case Op::kChannel:
      return "Channel";
    case Op::kMessage:
      return "Message";
    case Op::kChunk:
      return "Chunk";
    case Op::kMessageIndex:
      return "MessageIndex";
    case Op::kChunkIndex:
      return "ChunkIndex";
    case Op::kAttachment:
      return "Attachment";
    case Op::kAttachmentIndex:
      return "AttachmentIndex";
    case Op::kStatistics:
      return "Statistics";
    case Op::kMetadata:
      return "Metadata";
    case Op::kMetadataIndex:
      return "MetadataIndex";
    case Op::kSummaryOffset:
      return "SummaryOffset";
    case Op::kDataEnd:
      return "DataEnd";
  }
  return "unknown";
}

std::optional<McapSchemaInfo> parse_schema(std::span<const std::uint8_t> content) {
  Decoder d(content);
  McapSchemaInfo s;
  s.id = d.u16();
  s.name = d.string();
  s.encoding = d.string();
  const auto data = d.bytes32();
  s.data.assign(reinterpret_cast<const char*>(data.data()), data.size());
  if (!d.ok())
    return std::nullopt;
  return s;
}

std::optional<McapChannelInfo> parse_channel(std::span<const std::uint8_t> content) {
  Decoder d(content);
  McapChannelInfo c;
  c.id = d.u16();
  c.schema_id = d.u16();
  c.topic = d.string();
  c.message_encoding = d.string();
  Decoder map(d.bytes32());
  while (d.ok() && map.ok() && map.remaining() > 0) {
    std::string k(map.string());
    c.metadata[k] = std::string(map.string());
  }
  if (!d.ok() || !map.ok())
    return std::nullopt;
  return c;
}

std::optional<McapMessageInfo> parse_message(std::span<const std::uint8_t> content, bool keep) {
  Decoder d(content);
  McapMessageInfo m;
  m.channel_id = d.u16();
  m.sequence = d.u32();
  m.log_time = d.u64();
  m.publish_time = d.u64();
  const auto data = d.rest();
  if (!d.ok())
    return std::nullopt;
  if (keep)
    m.data.assign(data.begin(), data.end());
  return m;
}

class Scanner {
 public:
  Scanner(const std::filesystem::path& path, const McapReadOptions& options)
      : path_(path), options_(options) {}

  McapReadResult run() {
    std::error_code ec;
    r_.file_size = std::filesystem::file_size(path_, ec);
    file_.reset(std::fopen(path_.c_str(), "rb"));
    if (!file_ || ec)
      throw McapError("cannot open the recording '" + path_.string() +
                      "': " + std::strerror(errno != 0 ? errno : ENOENT));
    data_crc_ = static_cast<std::uint32_t>(crc32(0, nullptr, 0));
    summary_crc_ = data_crc_;
    std::vector<std::uint8_t> magic(mcap::kMagic.size());
    if (!read_exact(magic) || !std::equal(magic.begin(), magic.end(), mcap::kMagic.begin()))
      throw McapError("'" + path_.string() + "' is not an MCAP file (no MCAP magic at its start)");
    data_crc_ = crc_of(data_crc_, magic);
    std::uint8_t op = 0;
    if (next_record(op) != Next::kRecord || op != static_cast<std::uint8_t>(Op::kHeader))
      throw McapError("'" + path_.string() + "' has no MCAP Header record after its magic");
    Decoder h(content_);
    r_.profile = h.string();
    r_.library = h.string();
    if (!h.ok())
      throw McapError("'" + path_.string() + "' has a malformed MCAP Header record");
    data_crc_ = crc_of(data_crc_, prefix_);
    data_crc_ = crc_of(data_crc_, content_);
    r_.valid_bytes = pos_;
    scan();
    for (McapChannelInfo& c : r_.channels)
      c.message_count = counts_[c.id];
    return std::move(r_);
  }

 private:
  enum class Next { kRecord, kEnd, kCut };

  bool read_exact(std::span<std::uint8_t> out) {
    const std::size_t got = std::fread(out.data(), 1, out.size(), file_.get());
    pos_ += got;
    return got == out.size();
  }

  /// Reads the next record into prefix_/content_.
  Next next_record(std::uint8_t& op) {
    record_start_ = pos_;
    const std::size_t got = std::fread(prefix_.data(), 1, prefix_.size(), file_.get());
    pos_ += got;
    if (got == 0)
      return Next::kEnd;
    if (got < prefix_.size()) {
      stop(McapStatus::kTruncated,
           "the file ends inside a record header at byte " + std::to_string(record_start_));
      return Next::kCut;
    }
    op = prefix_[0];
    std::uint64_t len = 0;
    for (int i = 0; i < 8; ++i)
      len |= static_cast<std::uint64_t>(prefix_[static_cast<std::size_t>(1 + i)]) << (8 * i);
    const std::uint64_t left = r_.file_size > pos_ ? r_.file_size - pos_ : 0;
    if (len > left) {
      stop(McapStatus::kTruncated, std::string("the file ends inside a ") + op_name(op) +
                                       " record at byte " + std::to_string(record_start_) + " (" +
                                       std::to_string(len) + " bytes long, " +
                                       std::to_string(left) + " left)");
      return Next::kCut;
    }
    content_.resize(static_cast<std::size_t>(len));
    if (!read_exact(content_)) {
      stop(McapStatus::kTruncated, "cannot read the record at byte " +
                                       std::to_string(record_start_) + ": " + std::strerror(errno));
      return Next::kCut;
    }
    return Next::kRecord;
  }

  void stop(McapStatus s, std::string reason) {
    r_.status = s;
    r_.reason = std::move(reason);
  }
  void corrupt(const std::string& what) {
    stop(McapStatus::kCorrupt,
         std::string(what) + " (record at byte " + std::to_string(record_start_) + ")");
  }

  void add_schema(const McapSchemaInfo& s) {
    if (r_.schema(s.id) == nullptr)
      r_.schemas.push_back(s);
  }
  void add_channel(const McapChannelInfo& c) {
    if (r_.channel(c.id) == nullptr)
      r_.channels.push_back(c);
  }
  void add_message(McapMessageInfo&& m) {
    if (r_.message_count == 0) {
      r_.first_log_time = r_.last_log_time = m.log_time;
    } else {
      r_.first_log_time = std::min(r_.first_log_time, m.log_time);
      r_.last_log_time = std::max(r_.last_log_time, m.log_time);
    }
    ++r_.message_count;
    ++counts_[m.channel_id];
    if (options_.keep_messages)
      r_.messages.push_back(std::move(m));
  }

  /// A chunk's records; false (with the reason set) if it is corrupt.
  bool read_chunk() {
    Decoder d(content_);
    d.u64();  // message_start_time
    d.u64();  // message_end_time
    const std::uint64_t uncompressed_size = d.u64();
    const std::uint32_t crc = d.u32();
    const std::string compression(d.string());
    const auto records = d.take(d.u64());
    if (!d.ok()) {
      corrupt("malformed Chunk record");
      return false;
    }
    const std::string name = "chunk " + std::to_string(r_.valid_chunks);
    if (!compression.empty()) {
      corrupt(name + " uses compression '" + compression + "', which this reader does not support");
      return false;
    }
    if (records.size() != uncompressed_size) {
      corrupt(name + ": records length differs from its uncompressed_size");
      return false;
    }
    if (crc != 0 && crc_of(static_cast<std::uint32_t>(crc32(0, nullptr, 0)), records) != crc) {
      corrupt(name + ": CRC mismatch");
      return false;
    }
    std::vector<McapMessageInfo> messages;
    std::vector<McapSchemaInfo> schemas;
    std::vector<McapChannelInfo> channels;
    Decoder in(records);
    while (in.remaining() > 0) {
      const std::uint8_t op = in.u8();
      const auto body = in.take(in.u64());
      if (!in.ok()) {
        corrupt(name + ": a record inside it overruns the chunk");
        return false;
      }
      bool ok = true;
      if (op == static_cast<std::uint8_t>(Op::kMessage)) {
        auto m = parse_message(body, options_.keep_messages);
        if ((ok = m.has_value())) {
          m->chunk = r_.valid_chunks;
          messages.push_back(std::move(*m));
        }
      } else if (op == static_cast<std::uint8_t>(Op::kSchema)) {
        auto s = parse_schema(body);
        if ((ok = s.has_value()))
          schemas.push_back(std::move(*s));
      } else if (op == static_cast<std::uint8_t>(Op::kChannel)) {
        auto c = parse_channel(body);
        if ((ok = c.has_value()))
          channels.push_back(std::move(*c));
      }
      if (!ok) {
        corrupt(name + ": malformed " + op_name(op) + " record inside it");
        return false;
      }
    }
    // The chunk is whole: only now do its contents count.
    for (const auto& s : schemas)
      add_schema(s);
    for (const auto& c : channels)
      add_channel(c);
    for (auto& m : messages)
      add_message(std::move(m));
    ++r_.valid_chunks;
    return true;
  }

  void scan() {
    bool in_data = true;
    for (;;) {
      std::uint8_t op = 0;
      const Next n = next_record(op);
      if (n == Next::kCut)
        return;
      if (n == Next::kEnd) {
        stop(McapStatus::kTruncated, in_data ? "the file ends in the data section (no DataEnd)"
                                             : "the file ends in the summary (no Footer)");
        return;
      }
      const Op o = static_cast<Op>(op);
      if (in_data) {
        if (o == Op::kDataEnd) {
          Decoder d(content_);
          const std::uint32_t crc = d.u32();
          if (!d.ok())
            return corrupt("malformed DataEnd record");
          if (crc != 0 && crc != data_crc_)
            return corrupt("data section CRC mismatch");
          in_data = false;
          r_.valid_bytes = pos_;
          continue;
        }
        data_crc_ = crc_of(data_crc_, prefix_);
        data_crc_ = crc_of(data_crc_, content_);
        if (o == Op::kSchema) {
          auto s = parse_schema(content_);
          if (!s)
            return corrupt("malformed Schema record");
          add_schema(*s);
        } else if (o == Op::kChannel) {
          auto c = parse_channel(content_);
          if (!c)
            return corrupt("malformed Channel record");
          add_channel(*c);
        } else if (o == Op::kMessage) {
          auto m = parse_message(content_, options_.keep_messages);
          if (!m)
            return corrupt("malformed Message record");
          add_message(std::move(*m));
        } else if (o == Op::kChunk) {
          if (!read_chunk())
            return;
        } else if (o == Op::kFooter || o == Op::kHeader) {
          return corrupt(std::string(op_name(op)) + " record inside the data section");
        }
        r_.valid_bytes = pos_;
        continue;
      }
      // Summary and summary-offset sections, then the Footer.
      if (o != Op::kFooter) {
        summary_crc_ = crc_of(summary_crc_, prefix_);
        summary_crc_ = crc_of(summary_crc_, content_);
        if (o == Op::kStatistics) {
          Decoder d(content_);
          const std::uint64_t count = d.u64();
          if (!d.ok())
            return corrupt("malformed Statistics record");
          if (count != r_.message_count)
            return corrupt("Statistics count " + std::to_string(count) +
                           " but the data section holds " + std::to_string(r_.message_count) +
                           " messages");
        }
        continue;
      }
      Decoder d(content_);
      d.u64();  // summary_start
      d.u64();  // summary_offset_start
      summary_crc_ = crc_of(summary_crc_, prefix_);
      summary_crc_ = crc_of(summary_crc_,
                            std::span(content_).first(std::min<std::size_t>(16, content_.size())));
      const std::uint32_t crc = d.u32();
      if (!d.ok())
        return corrupt("malformed Footer record");
      if (crc != 0 && crc != summary_crc_)
        return corrupt("summary CRC mismatch");
      std::vector<std::uint8_t> magic(mcap::kMagic.size());
      if (!read_exact(magic)) {
        stop(McapStatus::kTruncated, "the file ends before its closing magic");
        return;
      }
      if (!std::equal(magic.begin(), magic.end(), mcap::kMagic.begin()))
        return corrupt("no MCAP magic after the Footer");
      if (pos_ != r_.file_size)
        return corrupt(std::to_string(r_.file_size - pos_) + " bytes after the closing magic");
      r_.status = McapStatus::kClosed;
      r_.reason.clear();
      return;
    }
  }

  std::filesystem::path path_;
  McapReadOptions options_;
  std::unique_ptr<std::FILE, FileCloser> file_;
  McapReadResult r_;
  std::map<std::uint16_t, std::uint64_t> counts_;
  std::array<std::uint8_t, mcap::kRecordPrefix> prefix_{};
  std::vector<std::uint8_t> content_;
  std::uint64_t pos_ = 0, record_start_ = 0;
  std::uint32_t data_crc_ = 0, summary_crc_ = 0;
};

}  // namespace

McapReadResult read_mcap(const std::filesystem::path& path, const McapReadOptions& options) {
  return Scanner(path, options).run();
}

}  // namespace lauv::recording
