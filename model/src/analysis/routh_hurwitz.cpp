#include "lauv/model/analysis/routh_hurwitz.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace lauv::model::analysis {

std::string_view to_string(RouthVerdict verdict) {
  switch (verdict) {
    case RouthVerdict::kStable:
      return "stable";
    case RouthVerdict::kUnstable:
      return "unstable";
    case RouthVerdict::kMarginal:
      return "marginal";
  }
  return "unknown";
}

namespace {

// Rounding of the subtraction a − b: anything smaller is indistinguishable from 0.
constexpr double kZeroUlps = 64.0 * std::numeric_limits<double>::epsilon();
constexpr double kEpsilonScale = 1e-10;

bool all_zero(const std::vector<double>& row) {
  return std::all_of(row.begin(), row.end(), [](double x) { return x == 0.0; });
}

double largest_magnitude(const std::vector<std::vector<double>>& rows) {
  double m = 0.0;
  for (const auto& row : rows) {
    for (double x : row) {
      m = std::max(m, std::abs(x));
    }
  }
  return m;
}

}  // namespace

RouthArray routh_hurwitz(const Polynomial& p) {
  if (p.empty()) {
    throw std::invalid_argument("routh_hurwitz: empty polynomial");
  }
  for (double x : p) {
    if (!std::isfinite(x)) {
      throw std::invalid_argument("routh_hurwitz: non-finite coefficient");
    }
  }
  if (p.front() == 0.0) {
    throw std::invalid_argument("routh_hurwitz: leading coefficient is zero");
  }

  RouthArray out;
  out.polynomial = p;
  const int n = static_cast<int>(p.size()) - 1;  // degree
  const std::size_t width = static_cast<std::size_t>(n / 2 + 1);
  auto& rows = out.rows;
  rows.assign(static_cast<std::size_t>(n) + 1, std::vector<double>(width, 0.0));
  for (int i = 0; i <= n; ++i) {
    rows[static_cast<std::size_t>(i % 2)][static_cast<std::size_t>(i / 2)] =
        p[static_cast<std::size_t>(i)];
  }

  for (int k = 1; k <= n; ++k) {
    auto& row = rows[static_cast<std::size_t>(k)];
    if (k >= 2) {
      const auto& above2 = rows[static_cast<std::size_t>(k) - 2];
      const auto& above = rows[static_cast<std::size_t>(k) - 1];
      for (std::size_t i = 0; i + 1 < width; ++i) {
        const double t1 = above2[i + 1];
        const double t2 = above2[0] * above[i + 1] / above[0];
        const double value = t1 - t2;
        row[i] = std::abs(value) <= kZeroUlps * (std::abs(t1) + std::abs(t2)) ? 0.0 : value;
      }
      row[width - 1] = 0.0;
    }
    if (all_zero(row)) {
      // Roots symmetric about the origin: replace by the derivative of the
      // auxiliary polynomial A(s) = Σ_j above[j] s^(m−2j), m the power of the row above.
      const auto& above = rows[static_cast<std::size_t>(k) - 1];
      const int m = n - (k - 1);
      for (std::size_t j = 0; j < width; ++j) {
        const int power = m - 2 * static_cast<int>(j);
        row[j] = power > 0 ? above[j] * static_cast<double>(power) : 0.0;
      }
      out.auxiliary_rows.push_back(k);
    }
    if (row[0] == 0.0) {
      // The ε method: a small positive stand-in for the zero, then carry on.
      row[0] = kEpsilonScale * largest_magnitude(rows);
      out.epsilon_rows.push_back(k);
    }
  }

  out.first_column.reserve(rows.size());
  for (const auto& row : rows) {
    out.first_column.push_back(row[0]);
  }
  for (std::size_t k = 1; k < out.first_column.size(); ++k) {
    if ((out.first_column[k] > 0.0) != (out.first_column[k - 1] > 0.0)) {
      ++out.sign_changes;
    }
  }
  if (out.sign_changes > 0) {
    out.verdict = RouthVerdict::kUnstable;
  } else if (!out.epsilon_rows.empty() || !out.auxiliary_rows.empty()) {
    out.verdict = RouthVerdict::kMarginal;
  } else {
    out.verdict = RouthVerdict::kStable;
  }
  return out;
}

}  // namespace lauv::model::analysis
