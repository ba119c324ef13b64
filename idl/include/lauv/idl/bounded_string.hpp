// IDL's bounded strings (string<31>) are fixed char arrays in the C structs.
// What arrives from a peer need not be NUL-terminated within the array, and
// what is written must be cut to fit: these two say how, once.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <string_view>

namespace lauv::idl {

/// The text of a bounded string field, up to its NUL or its end.
template <std::size_t N>
std::string_view bounded_text(const char (&field)[N]) noexcept {
  return {field, strnlen(field, N)};
}

/// Writes `text` into a bounded string field, cut to N − 1 characters, NUL-terminated.
template <std::size_t N>
void set_bounded_text(char (&field)[N], std::string_view text) noexcept {
  const std::size_t n = std::min(text.size(), N - 1);
  std::memcpy(field, text.data(), n);
  field[n] = '\0';
}

}  // namespace lauv::idl
