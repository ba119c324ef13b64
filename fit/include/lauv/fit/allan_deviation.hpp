// The Allan deviation of a rate signal (a gyro's rad/s, an accelerometer's
// m/s²) sampled at a fixed interval, and the noise terms fitted to it.
//
// Allan variance (IEEE Std 952-1997, annex C; what allan_variance_ros and
// Kalibr's IMU noise model work from): the overlapping estimator over
// cluster sizes m = 1, 2, 4, ... (octave-spaced τ = m τ0) up to (n − 1)/2,
//   AVAR(τ) = Σ_k (θ_{k+2m} − 2 θ_{k+m} + θ_k)² / (2 τ² (n − 2m + 1)),
// θ the integral of the signal (cumulative sum × τ0, its mean removed first
// so the sums stay small).
//
// Fit: AVAR(τ) = N²/τ + (2 ln 2/π) B² + K² τ/3 (white noise N, bias
// instability B, rate random walk K; IEEE 952's terms without quantisation
// and drift), by weighted non-negative least squares over every τ. The
// weights are those of each point's own uncertainty: an AVAR estimate is
// about χ² with ν = n/m − 1 degrees of freedom, variance 2 AVAR²/ν, so the
// weight is ν / model(τ)², iterated with the model's value (not the noisy
// measured one, which would pull the fit down). Chosen over reading lines of
// slope −½ at τ = 1 s and +½ at τ = 3 s (Kalibr's recipe) because it uses
// every τ with its weight, needs no hand-picked region where one term
// dominates (the white noise still dominates at 3 s in a short static run),
// and gives each term from the whole curve; the line readings are printed
// beside it as a check.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace lauv::fit {

struct AllanPoint {
  double tau_s = 0.0;
  std::int64_t cluster = 0;  // m
  double avar = 0.0;
  double adev = 0.0;
  double dof = 0.0;  // ν, for the weight
};

/// Throws std::invalid_argument for fewer than 3 samples, a τ0 ≤ 0 or a
/// non-finite value (the caller removes NaN first).
std::vector<AllanPoint> allan_deviation(std::span<const double> samples, double tau0_s);

struct NoiseTerms {
  double white = 0.0;             // N, unit·√s (= unit/√Hz): the density
  double bias_instability = 0.0;  // B, unit
  double random_walk = 0.0;       // K, unit/√s
};

/// The weighted non-negative least squares above. Throws
/// std::invalid_argument with fewer than 3 points.
NoiseTerms fit_noise_terms(std::span<const AllanPoint> points);

/// The model's AVAR at τ.
double model_avar(const NoiseTerms& terms, double tau_s);

/// Kalibr's readings, for comparison: the slope −½ line through the points
/// with τ ≤ 1 s (fitted in log-log with the slope fixed) read at τ = 1 s, and
/// the slope +½ line through the points past the curve's minimum read at
/// τ = 3 s (0 if there are none); B = min ADEV / 0.664.
NoiseTerms read_slope_lines(std::span<const AllanPoint> points);

}  // namespace lauv::fit
