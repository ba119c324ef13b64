// A seeded, portable random stream: the same seed gives the same numbers on
// every compiler and standard library. std::normal_distribution is not
// portable (its algorithm is unspecified), so the normal deviates are drawn
// here with the Box–Muller transform from std::mt19937_64, whose output the
// standard does fix. One stream per noise source (design.md).
#pragma once

#include <cstdint>
#include <random>

namespace lauv::model {

class RandomStream {
 public:
  explicit RandomStream(std::uint64_t seed = 0) : engine_(seed) {}

  /// Derives the seed of an independent stream from a master seed and a
  /// stream identifier (e.g. a hash of "vehicle/sensor"), so that adding a
  /// stream changes no other stream's numbers.
  static std::uint64_t derive_seed(std::uint64_t master, std::uint64_t stream_id);
  /// FNV-1a hash of a name, for stream identifiers.
  static std::uint64_t hash_name(const char* name);

  /// Uniform in [0, 1), 53 random bits.
  double uniform();
  /// Standard normal N(0, 1).
  double normal();
  /// N(mean, sigma²).
  double normal(double mean, double sigma) { return mean + sigma * normal(); }

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace lauv::model
