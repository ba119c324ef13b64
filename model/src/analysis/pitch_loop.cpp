#include "lauv/model/analysis/pitch_loop.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace lauv::model::analysis {

Eigen::MatrixXd closed_pitch_loop_matrix(const VerticalLinearModel& model,
                                         const PitchGains& gains) {
  if (!std::isfinite(gains.kp) || !std::isfinite(gains.ki) || !std::isfinite(gains.kd)) {
    throw std::invalid_argument("closed_pitch_loop_matrix: gains must be finite");
  }
  constexpr int kQ = 1, kTheta = 2, kXi = 3;  // columns of z = (w, q, θ, ξ)
  const Matrix3 a3 = model.a3();
  const Vector3 b3 = model.b3();
  const int n = gains.ki != 0.0 ? 4 : 3;
  Eigen::MatrixXd a_cl = Eigen::MatrixXd::Zero(n, n);
  a_cl.topLeftCorner<3, 3>() = a3;
  // Δδs = −k_p θ − k_d q + k_i ξ
  a_cl.block<3, 1>(0, kQ) -= gains.kd * b3;
  a_cl.block<3, 1>(0, kTheta) -= gains.kp * b3;
  if (n == 4) {
    a_cl.block<3, 1>(0, kXi) = gains.ki * b3;
    a_cl(kXi, kTheta) = -1.0;  // ξ̇ = θ_ref − θ
  }
  return a_cl;
}

PitchLoop analyse_pitch_loop(const VerticalLinearModel& model, const PitchGains& gains) {
  PitchLoop out;
  out.gains = gains;
  out.a_cl = closed_pitch_loop_matrix(model, gains);
  out.polynomial = characteristic_polynomial(out.a_cl);
  out.routh = routh_hurwitz(out.polynomial);
  out.poles = poles_of(out.a_cl);
  return out;
}

double GainGrid::value(int i) const {
  if (i == points - 1) {
    return kmax;  // exactly, whatever the rounding of the step
  }
  return kmin + (kmax - kmin) * static_cast<double>(i) / static_cast<double>(points - 1);
}

namespace {
GainSample sample(const VerticalLinearModel& model, const PitchGains& gains) {
  const PitchLoop loop = analyse_pitch_loop(model, gains);
  return {gains, loop.stable(), max_real_part(loop.poles)};
}

int count_stable(const std::vector<GainSample>& samples) {
  return static_cast<int>(
      std::count_if(samples.begin(), samples.end(), [](const GainSample& s) { return s.stable; }));
}

const GainSample& best_of(const std::vector<GainSample>& samples) {
  if (samples.empty()) {
    throw std::logic_error("GainSearch: no samples");
  }
  return *std::min_element(
      samples.begin(), samples.end(),
      [](const GainSample& x, const GainSample& y) { return x.max_real_part < y.max_real_part; });
}
}  // namespace

int GainSearch::stable_count_p() const {
  return count_stable(p);
}
int GainSearch::stable_count_pi() const {
  return count_stable(pi);
}
const GainSample& GainSearch::best_p() const {
  return best_of(p);
}
const GainSample& GainSearch::best_pi() const {
  return best_of(pi);
}

GainSearch search_pitch_gains(const VerticalLinearModel& model, const GainGrid& grid) {
  if (!std::isfinite(grid.kmin) || !std::isfinite(grid.kmax) || !(grid.kmin < grid.kmax) ||
      grid.points < 2) {
    throw std::invalid_argument("search_pitch_gains: need finite kmin < kmax and points >= 2");
  }
  GainSearch out;
  out.grid = grid;
  out.p.reserve(static_cast<std::size_t>(grid.points));
  out.pi.reserve(static_cast<std::size_t>(grid.points) * static_cast<std::size_t>(grid.points));
  for (int i = 0; i < grid.points; ++i) {
    out.p.push_back(sample(model, {grid.value(i), 0.0, 0.0}));
  }
  for (int i = 0; i < grid.points; ++i) {
    for (int j = 0; j < grid.points; ++j) {
      out.pi.push_back(sample(model, {grid.value(i), grid.value(j), 0.0}));
    }
  }
  return out;
}

VehicleParams without_linear_damping(VehicleParams params) {
  params.linear_damping = LinearDamping{};
  return params;
}

}  // namespace lauv::model::analysis
