#include "lauv/model/random_stream.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace lauv::model {
namespace {

TEST(RandomStream, SameSeedSameNumbersDifferentSeedDifferent) {
  RandomStream a(42), b(42), c(43);
  bool any_differs = false;
  for (int i = 0; i < 1000; ++i) {
    const double x = a.normal();
    EXPECT_EQ(x, b.normal());
    any_differs |= (x != c.normal());
  }
  EXPECT_TRUE(any_differs);
}

TEST(RandomStream, UniformIsTheTop53BitsOfMt19937_64) {
  // The standard fixes mt19937_64's sequence: its 10000th output from the
  // default seed is 9981545732273789042 ([rand.predef]).
  RandomStream s(5489u);
  std::mt19937_64 ref(5489u);
  for (int i = 0; i < 9999; ++i) {
    EXPECT_EQ(s.uniform(), static_cast<double>(ref() >> 11) * 0x1.0p-53);
  }
  EXPECT_EQ(s.uniform(), static_cast<double>(9981545732273789042ULL >> 11) * 0x1.0p-53);
}

TEST(RandomStream, NormalHasZeroMeanUnitVariance) {
  RandomStream s(7);
  const int n = 200000;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = s.normal();
    sum += x;
    sum2 += x * x;
  }
  const double mean = sum / n;
  const double var = sum2 / n - mean * mean;
  // 5-sigma bounds of the estimators (seeded: deterministic, never flaky).
  EXPECT_NEAR(mean, 0.0, 5.0 / std::sqrt(n));
  EXPECT_NEAR(var, 1.0, 5.0 * std::sqrt(2.0 / n));
}

TEST(RandomStream, DerivedSeedsDifferPerStream) {
  const auto a = RandomStream::derive_seed(1, RandomStream::hash_name("auv1/imu"));
  const auto b = RandomStream::derive_seed(1, RandomStream::hash_name("auv1/dvl"));
  const auto c = RandomStream::derive_seed(2, RandomStream::hash_name("auv1/imu"));
  EXPECT_NE(a, b);
  EXPECT_NE(a, c);
  EXPECT_EQ(a, RandomStream::derive_seed(1, RandomStream::hash_name("auv1/imu")));
  // FNV-1a of "a" is 0xaf63dc4c8601ec8c (the published test vector).
  EXPECT_EQ(RandomStream::hash_name("a"), 0xaf63dc4c8601ec8cULL);
}

}  // namespace
}  // namespace lauv::model
