#include "lauv/fit/allan_deviation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace lauv::fit {

namespace {
const double kBiasFactor = 2.0 * std::numbers::ln2 / std::numbers::pi;

// The model's three basis functions of τ: coefficients N², B², K².
std::array<double, 3> basis(double tau) {
  return {1.0 / tau, kBiasFactor, tau / 3.0};
}
}  // namespace

std::vector<AllanPoint> allan_deviation(std::span<const double> samples, double tau0_s) {
  const std::size_t n = samples.size();
  if (n < 3)
    throw std::invalid_argument("Allan deviation: " + std::to_string(n) +
                                " samples, at least 3 are needed");
  if (!(tau0_s > 0.0) || !std::isfinite(tau0_s))
    throw std::invalid_argument("Allan deviation: the sample interval must be > 0");
  double mean = 0.0;
  for (double x : samples) {
    if (!std::isfinite(x))
      throw std::invalid_argument("Allan deviation: a sample is not finite");
    mean += x;
  }
  mean /= static_cast<double>(n);
  std::vector<double> theta(n + 1, 0.0);  // θ_k = τ0 Σ_{i<k} (x_i − mean)
  for (std::size_t i = 0; i < n; ++i)
    theta[i + 1] = theta[i] + (samples[i] - mean) * tau0_s;
  std::vector<AllanPoint> out;
  for (std::size_t m = 1; 2 * m <= n - 1; m *= 2) {
    const std::size_t terms = n + 1 - 2 * m;  // k = 0 .. n − 2m
    double sum = 0.0;
    for (std::size_t k = 0; k < terms; ++k) {
      const double d = theta[k + 2 * m] - 2.0 * theta[k + m] + theta[k];
      sum += d * d;
    }
    AllanPoint p;
    p.cluster = static_cast<std::int64_t>(m);
    p.tau_s = static_cast<double>(m) * tau0_s;
    p.avar = sum / (2.0 * p.tau_s * p.tau_s * static_cast<double>(terms));
    p.adev = std::sqrt(p.avar);
    p.dof = std::max(1.0, static_cast<double>(n) / static_cast<double>(m) - 1.0);
    out.push_back(p);
  }
  return out;
}

double model_avar(const NoiseTerms& t, double tau_s) {
  const auto b = basis(tau_s);
  return t.white * t.white * b[0] + t.bias_instability * t.bias_instability * b[1] +
         t.random_walk * t.random_walk * b[2];
}

NoiseTerms fit_noise_terms(std::span<const AllanPoint> points) {
  if (points.size() < 3)
    throw std::invalid_argument("noise fit: " + std::to_string(points.size()) +
                                " Allan points, at least 3 are needed");
  std::vector<double> scale(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    scale[i] = points[i].avar > 0 ? points[i].avar : 1e-300;
  std::array<double, 3> best{};
  for (int iteration = 0; iteration < 8; ++iteration) {
    // Columns scaled so the normal equations stay well conditioned.
    std::array<double, 3> norm{};
    for (std::size_t i = 0; i < points.size(); ++i) {
      const auto b = basis(points[i].tau_s);
      const double w = std::sqrt(points[i].dof) / scale[i];
      for (int j = 0; j < 3; ++j)
        norm[j] = std::max(norm[j], std::abs(b[j] * w));
    }
    double best_cost = INFINITY;
    // Non-negative least squares of three unknowns: every subset of them
    // free and the rest zero, the cheapest feasible one.
    for (int subset = 1; subset < 8; ++subset) {
      std::array<std::array<double, 4>, 3> a{};  // normal equations [A | b]
      for (std::size_t i = 0; i < points.size(); ++i) {
        const auto b = basis(points[i].tau_s);
        const double w = std::sqrt(points[i].dof) / scale[i];
        std::array<double, 3> row{};
        for (int j = 0; j < 3; ++j)
          row[j] = (subset >> j & 1) ? b[j] * w / norm[j] : 0.0;
        const double y = points[i].avar * w;
        for (int r = 0; r < 3; ++r) {
          for (int c = 0; c < 3; ++c)
            a[r][c] += row[r] * row[c];
          a[r][3] += row[r] * y;
        }
      }
      for (int j = 0; j < 3; ++j)
        if (!(subset >> j & 1))
          a[j][j] = 1.0;  // that unknown stays 0
      // Gaussian elimination with partial pivoting.
      bool singular = false;
      for (int c = 0; c < 3 && !singular; ++c) {
        int pivot = c;
        for (int r = c + 1; r < 3; ++r)
          if (std::abs(a[r][c]) > std::abs(a[pivot][c]))
            pivot = r;
        std::swap(a[c], a[pivot]);
        if (std::abs(a[c][c]) < 1e-300) {
          singular = true;
          break;
        }
        for (int r = 0; r < 3; ++r) {
          if (r == c)
            continue;
          const double f = a[r][c] / a[c][c];
          for (int k = c; k < 4; ++k)
            a[r][k] -= f * a[c][k];
        }
      }
      if (singular)
        continue;
      std::array<double, 3> x{};
      bool feasible = true;
      for (int j = 0; j < 3; ++j) {
        x[j] = a[j][3] / a[j][j] / norm[j];
        if (x[j] < 0)
          feasible = false;
      }
      if (!feasible)
        continue;
      double cost = 0.0;
      for (std::size_t i = 0; i < points.size(); ++i) {
        const auto b = basis(points[i].tau_s);
        const double w = std::sqrt(points[i].dof) / scale[i];
        const double r = (points[i].avar - (x[0] * b[0] + x[1] * b[1] + x[2] * b[2])) * w;
        cost += r * r;
      }
      if (cost < best_cost) {
        best_cost = cost;
        best = x;
      }
    }
    const NoiseTerms t{std::sqrt(best[0]), std::sqrt(best[1]), std::sqrt(best[2])};
    for (std::size_t i = 0; i < points.size(); ++i) {
      const double m = model_avar(t, points[i].tau_s);
      scale[i] = m > 0 ? m : scale[i];
    }
  }
  return {std::sqrt(best[0]), std::sqrt(best[1]), std::sqrt(best[2])};
}

NoiseTerms read_slope_lines(std::span<const AllanPoint> points) {
  NoiseTerms t;
  if (points.empty())
    return t;
  // log ADEV = log N − ½ log τ: the mean of log ADEV + ½ log τ over τ ≤ 1 s.
  double sum = 0.0;
  int count = 0;
  std::size_t minimum = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (points[i].adev < points[minimum].adev)
      minimum = i;
    if (points[i].tau_s <= 1.0 && points[i].adev > 0) {
      sum += std::log(points[i].adev) + 0.5 * std::log(points[i].tau_s);
      ++count;
    }
  }
  if (count > 0)
    t.white = std::exp(sum / count);  // ADEV of the line at τ = 1 s
  t.bias_instability = points[minimum].adev / 0.664;
  sum = 0.0;
  count = 0;
  for (std::size_t i = minimum + 1; i < points.size(); ++i) {
    if (points[i].adev > 0) {
      sum += std::log(points[i].adev) - 0.5 * std::log(points[i].tau_s);
      ++count;
    }
  }
  if (count > 0)  // the line's ADEV at τ = 3 s is K·√(3/3) = K
    t.random_walk = std::exp(sum / count) * std::sqrt(3.0);
  return t;
}

}  // namespace lauv::fit
