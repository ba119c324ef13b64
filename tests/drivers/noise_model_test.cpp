// The scalar noise model: each term of y = quantise((1 + s) x + b + w) on its
// own, with statistical tolerances computed from the profile (5 standard
// errors of the estimator), never from the code.
#include "lauv/drivers/noise_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace lauv::drivers {
namespace {

using model::RandomStream;

struct Moments {
  double mean = 0.0;
  double variance = 0.0;
};

Moments moments(const std::vector<double>& x) {
  Moments m;
  for (double v : x)
    m.mean += v;
  m.mean /= static_cast<double>(x.size());
  for (double v : x)
    m.variance += (v - m.mean) * (v - m.mean);
  m.variance /= static_cast<double>(x.size() - 1);
  return m;
}

TEST(NoiseChannel, NoProfileIsTheIdentity) {
  RandomStream r(1);
  NoiseChannel c(NoiseProfile{}, 0.02, r);
  for (double x : {0.0, 1.5, -3.25, 1e6})
    EXPECT_EQ(c.apply(x, r), x);
}

TEST(NoiseChannel, ScaleFactorAndConstantBias) {
  NoiseProfile p;
  p.bias = 0.2;
  p.scale_factor = 0.01;
  RandomStream r(2);
  NoiseChannel c(p, 0.02, r);
  for (double x : {0.0, 1.0, -10.0, 250.0})
    EXPECT_NEAR(c.apply(x, r), 1.01 * x + 0.2, 1e-12);
}

TEST(NoiseChannel, WhiteNoiseHasItsMeanAndSigma) {
  NoiseProfile p;
  p.white_sigma = 0.5;
  const int n = 200000;
  RandomStream r(3);
  NoiseChannel c(p, 0.02, r);
  std::vector<double> y(n);
  for (double& v : y)
    v = c.apply(3.0, r);
  const Moments m = moments(y);
  EXPECT_NEAR(m.mean, 3.0, 5.0 * 0.5 / std::sqrt(n));
  // Standard error of a sample variance of a normal: σ² √(2 / (n − 1)).
  EXPECT_NEAR(m.variance, 0.25, 5.0 * 0.25 * std::sqrt(2.0 / (n - 1)));
}

TEST(NoiseChannel, InitialBiasIsDrawnAroundItsMean) {
  NoiseProfile p;
  p.bias = -0.1;
  p.bias_sigma = 0.3;
  const int n = 20000;
  std::vector<double> b(n);
  for (int i = 0; i < n; ++i) {
    RandomStream r(static_cast<std::uint64_t>(1000 + i));
    NoiseChannel c(p, 0.02, r);
    b[static_cast<std::size_t>(i)] = c.apply(0.0, r);  // no white noise, no walk: y = b
  }
  const Moments m = moments(b);
  EXPECT_NEAR(m.mean, -0.1, 5.0 * 0.3 / std::sqrt(n));
  EXPECT_NEAR(m.variance, 0.09, 5.0 * 0.09 * std::sqrt(2.0 / (n - 1)));
}

// A random walk of σ_rw per √s sampled every dt has variance σ_rw² t at time t.
TEST(NoiseChannel, BiasRandomWalkVarianceGrowsLinearlyWithTime) {
  NoiseProfile p;
  p.bias_walk_sigma = 0.1;
  const double dt = 0.02;
  const int channels = 4000;
  const std::vector<int> checkpoints = {50, 200, 800};  // 1 s, 4 s, 16 s
  std::vector<std::vector<double>> at(checkpoints.size(), std::vector<double>(channels));
  for (int k = 0; k < channels; ++k) {
    RandomStream r(static_cast<std::uint64_t>(77 + k));
    NoiseChannel c(p, dt, r);
    std::size_t next = 0;
    for (int i = 1; i <= checkpoints.back(); ++i) {
      const double y = c.apply(0.0, r);
      if (i == checkpoints[next])
        at[next++][static_cast<std::size_t>(k)] = y;
    }
  }
  for (std::size_t j = 0; j < checkpoints.size(); ++j) {
    const double t = checkpoints[j] * dt;
    const double expected = 0.01 * t;
    const Moments m = moments(at[j]);
    EXPECT_NEAR(m.mean, 0.0, 5.0 * std::sqrt(expected / channels)) << "t = " << t;
    EXPECT_NEAR(m.variance, expected, 5.0 * expected * std::sqrt(2.0 / (channels - 1)))
        << "t = " << t;
  }
}

TEST(NoiseChannel, QuantisesToMultiplesOfTheStep) {
  EXPECT_DOUBLE_EQ(quantise(0.014, 0.01), 0.01);
  EXPECT_DOUBLE_EQ(quantise(0.016, 0.01), 0.02);
  EXPECT_DOUBLE_EQ(quantise(-0.016, 0.01), -0.02);
  EXPECT_EQ(quantise(0.123456, 0.0), 0.123456);

  NoiseProfile p;
  p.quantisation = 0.25;
  RandomStream r(5);
  NoiseChannel c(p, 0.02, r);
  for (double x = -3.0; x < 3.0; x += 0.0137) {
    const double y = c.apply(x, r);
    EXPECT_NEAR(y / 0.25, std::round(y / 0.25), 1e-12) << x;
    EXPECT_LE(std::abs(y - x), 0.125 + 1e-12) << x;
  }
}

// With white noise much wider than the step, the quantisation error is
// uniform on a step: it adds q²/12 to the variance (Sheppard's correction).
TEST(NoiseChannel, QuantisationAddsAStepSquaredOverTwelve) {
  NoiseProfile p;
  p.white_sigma = 1.0;
  p.quantisation = 1.0;
  const int n = 400000;
  RandomStream r(6);
  NoiseChannel c(p, 0.02, r);
  std::vector<double> y(n);
  for (double& v : y)
    v = c.apply(0.3, r);
  const double expected = 1.0 + 1.0 / 12.0;
  EXPECT_NEAR(moments(y).variance, expected, 5.0 * expected * std::sqrt(2.0 / (n - 1)));
}

// A channel draws the same number of deviates whatever its profile, so the
// channels after it in the same stream see the same numbers.
TEST(NoiseChannel, DrawsDoNotDependOnTheProfile) {
  NoiseProfile noisy;
  noisy.white_sigma = 2.0;
  noisy.bias_sigma = 1.0;
  noisy.bias_walk_sigma = 0.5;
  RandomStream a(9), b(9);
  NoiseChannel ca(noisy, 0.1, a);
  NoiseChannel cb(NoiseProfile{}, 0.1, b);
  for (int i = 0; i < 100; ++i) {
    ca.apply(1.0, a);
    cb.apply(1.0, b);
  }
  EXPECT_EQ(a.uniform(), b.uniform());
}

}  // namespace
}  // namespace lauv::drivers
