#include "lauv/fit/cdr_reader.hpp"

#include <bit>
#include <cstring>

namespace lauv::fit {

namespace {
constexpr std::uint16_t kCdrBe = 0x0000, kCdrLe = 0x0001;
constexpr std::uint16_t kCdr2Be = 0x0006, kCdr2Le = 0x0007;

std::string hex16(std::uint16_t v) {
  static const char* digits = "0123456789abcdef";
  std::string s = "0x0000";
  for (int i = 0; i < 4; ++i)
    s[5 - static_cast<std::size_t>(i)] = digits[(v >> (4 * i)) & 0xF];
  return s;
}
}  // namespace

CdrReader::CdrReader(std::span<const std::uint8_t> bytes) {
  if (bytes.size() < 4)
    throw CdrError("CDR: " + std::to_string(bytes.size()) +
                   " bytes, shorter than the 4-byte encapsulation header");
  // The encapsulation id is big-endian whatever the body's byte order.
  encapsulation_ = static_cast<std::uint16_t>((bytes[0] << 8) | bytes[1]);
  switch (encapsulation_) {
    case kCdrBe:
      big_endian_ = true;
      break;
    case kCdrLe:
      break;
    case kCdr2Be:
      big_endian_ = true;
      xcdr2_ = true;
      break;
    case kCdr2Le:
      xcdr2_ = true;
      break;
    default:
      throw CdrError("CDR: encapsulation " + hex16(encapsulation_) +
                     " is not plain CDR (0x0000/0x0001) or final XCDR2 (0x0006/0x0007); "
                     "lauvsim types are @final");
  }
  body_ = bytes.subspan(4);
}

void CdrReader::need(std::size_t n, std::string_view what) const {
  if (body_.size() - pos_ < n)
    throw CdrError("CDR: truncated at " + std::string(what) + ": needs " + std::to_string(n) +
                   " bytes at offset " + std::to_string(pos_ + 4) + ", the sample has " +
                   std::to_string(body_.size() + 4));
}

void CdrReader::align(std::size_t size, std::string_view what) {
  const std::size_t a = xcdr2_ && size > 4 ? 4 : size;
  const std::size_t pad = (a - pos_ % a) % a;
  need(pad, what);
  pos_ += pad;
}

std::uint64_t CdrReader::read_unsigned(std::size_t size, std::string_view what) {
  align(size, what);
  need(size, what);
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < size; ++i) {
    const std::size_t at = big_endian_ ? i : size - 1 - i;
    v = (v << 8) | body_[pos_ + at];
  }
  pos_ += size;
  return v;
}

std::uint8_t CdrReader::read_u8(std::string_view what) {
  return static_cast<std::uint8_t>(read_unsigned(1, what));
}
std::int32_t CdrReader::read_i32(std::string_view what) {
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(read_unsigned(4, what)));
}
std::uint32_t CdrReader::read_u32(std::string_view what) {
  return static_cast<std::uint32_t>(read_unsigned(4, what));
}
std::int64_t CdrReader::read_i64(std::string_view what) {
  return static_cast<std::int64_t>(read_unsigned(8, what));
}
std::uint64_t CdrReader::read_u64(std::string_view what) {
  return read_unsigned(8, what);
}
double CdrReader::read_f64(std::string_view what) {
  return std::bit_cast<double>(read_unsigned(8, what));
}

std::string CdrReader::read_string(std::string_view what, std::size_t bound) {
  const std::uint32_t length = read_u32(what);
  if (length == 0)
    throw CdrError("CDR: " + std::string(what) + ": string length 0 (it counts its NUL)");
  if (bound > 0 && length - 1 > bound)
    throw CdrError("CDR: " + std::string(what) + ": string of " + std::to_string(length - 1) +
                   " characters, over its bound " + std::to_string(bound));
  need(length, what);
  if (body_[pos_ + length - 1] != 0)
    throw CdrError("CDR: " + std::string(what) + ": string not terminated by NUL");
  std::string s(reinterpret_cast<const char*>(body_.data() + pos_), length - 1);
  pos_ += length;
  return s;
}

}  // namespace lauv::fit
