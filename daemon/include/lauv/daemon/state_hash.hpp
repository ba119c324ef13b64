// A running hash of the full simulation state of every tick, printed at exit
// (`state-hash: <hex>`) so that two runs can be compared bit for bit: the same
// configuration, seed and commands must give the same hash in every run mode.
// FNV-1a over the IEEE-754 bytes of each value, chained tick after tick.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>

namespace lauv::daemon {

class StateHash {
 public:
  void add(double v) noexcept {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    add(bits);
  }
  void add(std::uint64_t v) noexcept {
    for (int i = 0; i < 8; ++i) {
      h_ ^= (v >> (8 * i)) & 0xFFu;
      h_ *= 0x100000001B3ULL;
    }
  }
  std::uint64_t value() const noexcept { return h_; }
  /// 16 lowercase hex digits.
  std::string hex() const;

 private:
  std::uint64_t h_ = 0xCBF29CE484222325ULL;
};

}  // namespace lauv::daemon
