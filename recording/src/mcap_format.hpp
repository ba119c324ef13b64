// The byte-level vocabulary of MCAP (https://mcap.dev/spec) that the writer
// and the reader share: magic, opcodes, little-endian integers, and the
// length-prefixed strings, byte arrays and maps the records are made of.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

namespace lauv::recording::mcap {

/// 0x89 "MCAP" '0' "\r\n": major version 0, at the start and at the end.
inline constexpr std::array<std::uint8_t, 8> kMagic{0x89, 'M', 'C', 'A', 'P', 0x30, '\r', '\n'};

enum class Op : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kAttachment = 0x09,
  kAttachmentIndex = 0x0A,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

/// opcode (1) + content length (8).
inline constexpr std::size_t kRecordPrefix = 9;

/// Appends little-endian fields to a byte buffer.
class Encoder {
 public:
  explicit Encoder(std::vector<std::uint8_t>& out) : out_(out) {}
  void u8(std::uint8_t v) { out_.push_back(v); }
  void u16(std::uint16_t v) { le(v, 2); }
  void u32(std::uint32_t v) { le(v, 4); }
  void u64(std::uint64_t v) { le(v, 8); }
  void raw(std::span<const std::uint8_t> b) { out_.insert(out_.end(), b.begin(), b.end()); }
  void string(std::string_view s) {
    u32(static_cast<std::uint32_t>(s.size()));
    out_.insert(out_.end(), s.begin(), s.end());
  }
  /// uint32 length prefix + bytes (Schema data).
  void bytes32(std::span<const std::uint8_t> b) {
    u32(static_cast<std::uint32_t>(b.size()));
    raw(b);
  }
  /// Writes a placeholder length of `width` bytes; returns its position.
  std::size_t begin_length(int width) {
    const std::size_t at = out_.size();
    le(0, width);
    return at;
  }
  /// Fills a placeholder with the bytes written after it.
  void end_length(std::size_t at, int width) {
    const std::uint64_t n = out_.size() - at - static_cast<std::size_t>(width);
    for (int i = 0; i < width; ++i)
      out_[at + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(n >> (8 * i));
  }
  /// Starts a record: opcode and a length to fill by end_record().
  std::size_t begin_record(Op op) {
    u8(static_cast<std::uint8_t>(op));
    return begin_length(8);
  }
  void end_record(std::size_t at) { end_length(at, 8); }

 private:
  void le(std::uint64_t v, int width) {
    for (int i = 0; i < width; ++i)
      out_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  std::vector<std::uint8_t>& out_;
};

/// Reads little-endian fields from a record's content; every read is bounds
/// checked and a short read sets ok() false (the caller reports the record as
/// malformed) instead of reading past the end.
class Decoder {
 public:
  explicit Decoder(std::span<const std::uint8_t> in) : in_(in) {}
  std::uint8_t u8() { return static_cast<std::uint8_t>(le(1)); }
  std::uint16_t u16() { return static_cast<std::uint16_t>(le(2)); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(le(4)); }
  std::uint64_t u64() { return le(8); }
  std::span<const std::uint8_t> take(std::uint64_t n) {
    if (!ok_ || n > in_.size() - pos_) {
      ok_ = false;
      return {};
    }
    const auto s = in_.subspan(pos_, static_cast<std::size_t>(n));
    pos_ += static_cast<std::size_t>(n);
    return s;
  }
  std::string_view string() {
    const auto b = take(u32());
    return {reinterpret_cast<const char*>(b.data()), b.size()};
  }
  std::span<const std::uint8_t> bytes32() { return take(u32()); }
  std::span<const std::uint8_t> rest() { return take(in_.size() - pos_); }
  bool ok() const noexcept { return ok_; }
  std::size_t remaining() const noexcept { return in_.size() - pos_; }

 private:
  std::uint64_t le(int width) {
    const auto b = take(static_cast<std::uint64_t>(width));
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < b.size(); ++i)
      v |= static_cast<std::uint64_t>(b[i]) << (8 * i);
    return v;
  }
  std::span<const std::uint8_t> in_;
  std::size_t pos_ = 0;
  bool ok_ = true;
};

}  // namespace lauv::recording::mcap
