// The Allan deviation of synthetic signals against their closed forms, and
// the noise fit recovering the terms the signal was made with.
// White noise of σ per sample: AVAR(m) = σ²/m exactly in expectation.
// A random walk of increments σ_d per sample (K = σ_d/√τ0): the cluster-mean
// difference weights m(2m² + 1)/3 increments' worth, so AVAR(m) =
// σ_d² (2m² + 1)/(6m) = K² τ/3 · (1 + 1/(2m²)) (worked out in the test).
#include "lauv/fit/allan_deviation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "lauv/model/random_stream.hpp"

namespace lauv::fit {
namespace {

constexpr double kTau0 = 0.02;  // 50 Hz

std::vector<double> white(std::size_t n, double sigma, std::uint64_t seed, double offset = 0) {
  model::RandomStream r(seed);
  std::vector<double> x(n);
  for (double& v : x)
    v = offset + sigma * r.normal();
  return x;
}

TEST(AllanDeviation, WhiteNoiseFallsAsOneOverTau) {
  const double sigma = 0.5;
  // An offset as the accelerometer's g: the estimator must not care.
  const auto x = white(1 << 17, sigma, 7, -9.81);
  const auto points = allan_deviation(x, kTau0);
  ASSERT_GE(points.size(), 10u);
  EXPECT_EQ(points[0].cluster, 1);
  EXPECT_DOUBLE_EQ(points[3].tau_s, 8 * kTau0);
  for (const AllanPoint& p : points) {
    if (p.cluster > 256)
      break;
    const double expected = sigma * sigma / static_cast<double>(p.cluster);
    // 4 standard deviations of an estimate with ν ≈ n/m degrees of freedom.
    EXPECT_NEAR(p.avar / expected, 1.0, 4.0 * std::sqrt(2.0 / p.dof)) << "m = " << p.cluster;
  }
}

TEST(AllanDeviation, RandomWalkRisesAsTauOverThree) {
  const double k = 0.01;  // unit/√s
  const double step = k * std::sqrt(kTau0);
  // The average of 40 walks: one walk's large-τ points scatter by tens of %.
  const int walks = 40;
  std::vector<double> mean_avar;
  std::vector<double> taus;
  for (int w = 0; w < walks; ++w) {
    model::RandomStream r(100 + static_cast<std::uint64_t>(w));
    std::vector<double> x(1 << 14);
    double b = 0;
    for (double& v : x) {
      b += step * r.normal();
      v = b;
    }
    const auto points = allan_deviation(x, kTau0);
    if (mean_avar.empty())
      mean_avar.assign(points.size(), 0.0);
    for (std::size_t i = 0; i < points.size(); ++i) {
      mean_avar[i] += points[i].avar / walks;
      if (w == 0)
        taus.push_back(points[i].tau_s);
    }
  }
  for (std::size_t i = 0; i < taus.size(); ++i) {
    const double m = taus[i] / kTau0;
    if (m > 64)
      break;
    const double expected = k * k * taus[i] / 3.0 * (1.0 + 1.0 / (2.0 * m * m));
    EXPECT_NEAR(mean_avar[i] / expected, 1.0, 0.1) << "m = " << m;
  }
}

TEST(AllanDeviation, FitRecoversWhiteNoiseAndRandomWalk) {
  const double sigma = 0.01, k = 2e-4;  // N = σ √τ0 = 1.41e-3
  model::RandomStream r(11);
  std::vector<double> x(1 << 17);
  double b = 0;
  for (double& v : x) {
    b += k * std::sqrt(kTau0) * r.normal();
    v = b + sigma * r.normal();
  }
  const auto points = allan_deviation(x, kTau0);
  const NoiseTerms t = fit_noise_terms(points);
  EXPECT_NEAR(t.white / (sigma * std::sqrt(kTau0)), 1.0, 0.03);
  EXPECT_NEAR(t.random_walk / k, 1.0, 0.35);
  const NoiseTerms lines = read_slope_lines(points);
  EXPECT_NEAR(lines.white / (sigma * std::sqrt(kTau0)), 1.0, 0.05);
}

TEST(AllanDeviation, BadInputIsRefused) {
  EXPECT_THROW(allan_deviation(std::vector<double>{1.0, 2.0}, kTau0), std::invalid_argument);
  EXPECT_THROW(allan_deviation(std::vector<double>{1.0, NAN, 2.0, 3.0}, kTau0),
               std::invalid_argument);
  EXPECT_THROW(allan_deviation(std::vector<double>{1.0, 2.0, 3.0}, 0.0), std::invalid_argument);
  EXPECT_THROW(fit_noise_terms(std::vector<AllanPoint>(2)), std::invalid_argument);
}

}  // namespace
}  // namespace lauv::fit
