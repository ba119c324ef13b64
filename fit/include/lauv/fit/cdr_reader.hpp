// Reads the serialized CDR of a recorded sample (recording/: the bytes as
// DDS carries them, the 4-byte encapsulation header first), without a DDS
// participant. The encapsulation id says the encoding: plain XCDR1 (CDR_BE
// 0x0000, CDR_LE 0x0001) or XCDR2 of a final type (CDR2_BE 0x0006, CDR2_LE
// 0x0007, the ids Cyclone DDS writes). The two differ only in alignment: a
// primitive is aligned to its size in XCDR1 and to min(size, 4) in XCDR2,
// counted from the first byte after the header. Appendable and mutable
// encodings (delimited, parameter lists) are refused: every lauvsim type is
// @final. Every read past the end throws CdrError naming what was read.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

namespace lauv::fit {

class CdrError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class CdrReader {
 public:
  /// Checks the encapsulation header. Throws CdrError for fewer than 4
  /// bytes or an encapsulation other than the four above.
  explicit CdrReader(std::span<const std::uint8_t> bytes);

  bool big_endian() const noexcept { return big_endian_; }
  bool xcdr2() const noexcept { return xcdr2_; }
  std::uint16_t encapsulation() const noexcept { return encapsulation_; }
  /// Bytes of the body read so far (after the 4-byte header).
  std::size_t position() const noexcept { return pos_; }

  std::uint8_t read_u8(std::string_view what);
  std::int32_t read_i32(std::string_view what);
  std::uint32_t read_u32(std::string_view what);
  std::int64_t read_i64(std::string_view what);
  std::uint64_t read_u64(std::string_view what);
  double read_f64(std::string_view what);
  /// A string: uint32 length counting the terminating NUL, the bytes, NUL.
  /// `bound` is the IDL bound (string<31>: 31); 0: unbounded.
  std::string read_string(std::string_view what, std::size_t bound = 0);

 private:
  std::uint64_t read_unsigned(std::size_t size, std::string_view what);
  void align(std::size_t size, std::string_view what);
  void need(std::size_t n, std::string_view what) const;

  std::span<const std::uint8_t> body_;
  std::size_t pos_ = 0;
  std::uint16_t encapsulation_ = 0;
  bool big_endian_ = false;
  bool xcdr2_ = false;
};

}  // namespace lauv::fit
