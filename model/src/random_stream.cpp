#include "lauv/model/random_stream.hpp"

#include <cmath>
#include <numbers>

namespace lauv::model {

std::uint64_t RandomStream::derive_seed(std::uint64_t master, std::uint64_t stream_id) {
  // splitmix64 of the combination: well-mixed, cheap, and fixed by its definition.
  std::uint64_t z = master ^ (stream_id + 0x9E3779B97F4A7C15ULL + (master << 6) + (master >> 2));
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

std::uint64_t RandomStream::hash_name(const char* name) {
  std::uint64_t h = 0xCBF29CE484222325ULL;
  for (const char* c = name; *c != '\0'; ++c) {
    h ^= static_cast<unsigned char>(*c);
    h *= 0x100000001B3ULL;
  }
  return h;
}

double RandomStream::uniform() {
  return static_cast<double>(engine_() >> 11) * 0x1.0p-53;
}

double RandomStream::normal() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  double u1 = uniform();
  while (u1 <= 0.0)
    u1 = uniform();  // log(0) guard; probability 2^-53
  const double u2 = uniform();
  const double r = std::sqrt(-2.0 * std::log(u1));
  const double a = 2.0 * std::numbers::pi * u2;
  spare_ = r * std::sin(a);
  has_spare_ = true;
  return r * std::cos(a);
}

}  // namespace lauv::model
