// The paper's closed pitch loop (eq. 7) about a vertical-plane equilibrium:
//
//   δs = δs0 + k_p (θ_ref − θ) − k_d q + k_i ∫(θ_ref − θ) dt,  θ_ref = θ0,
//
// on the (w, q, θ) model with u held (vertical_linearisation.hpp). In
// deviations from the equilibrium, with ξ = ∫(θ_ref − θ) dt (ξ̇ = −θ), the input
// is Δδs = −k_p θ − k_d q + k_i ξ and the closed loop is ż = A_cl z with
// z = (w, q, θ, ξ). When k_i = 0 the integrator does not act on the vehicle and
// is left out (z = (w, q, θ)); keeping it would only add a pole at s = 0.
// Stability is read from the Routh array of det(sI − A_cl), as in the paper,
// and the closed-loop poles are reported next to it.
//
// The paper also studies the loop without the linear damping terms;
// without_linear_damping() gives that vehicle (re-trim and re-linearise it).
#pragma once

#include "lauv/model/analysis/routh_hurwitz.hpp"
#include "lauv/model/analysis/vertical_linearisation.hpp"

namespace lauv::model::analysis {

struct PitchGains {
  double kp = 0.0;  // rad of δs per rad of pitch error
  double ki = 0.0;  // per rad·s
  double kd = 0.0;  // per rad/s of q
};

struct PitchLoop {
  PitchGains gains;
  Eigen::MatrixXd a_cl;   // 4×4 (w, q, θ, ξ), or 3×3 (w, q, θ) when k_i = 0
  Polynomial polynomial;  // det(sI − A_cl), monic, highest power first
  RouthArray routh;
  Poles poles;  // eigenvalues of A_cl, sorted
  bool stable() const { return routh.verdict == RouthVerdict::kStable; }
};

/// A_cl for these gains (all finite; std::invalid_argument otherwise).
Eigen::MatrixXd closed_pitch_loop_matrix(const VerticalLinearModel& model, const PitchGains& gains);

/// A_cl, its characteristic polynomial, its Routh array and its poles.
PitchLoop analyse_pitch_loop(const VerticalLinearModel& model, const PitchGains& gains);

/// Gains scanned by search_pitch_gains: `points` values evenly spaced from kmin
/// to kmax, both included (kmin < kmax, finite, points ≥ 2).
struct GainGrid {
  double kmin = 0.0;
  double kmax = 0.0;
  int points = 41;
  double value(int i) const;
};

struct GainSample {
  PitchGains gains;
  bool stable = false;         // Routh–Hurwitz verdict
  double max_real_part = 0.0;  // of the closed-loop poles
};

struct GainSearch {
  GainGrid grid;
  std::vector<GainSample> p;   // k_p over the grid, k_i = k_d = 0
  std::vector<GainSample> pi;  // k_p × k_i over the grid (k_p outer), k_d = 0
  int stable_count_p() const;
  int stable_count_pi() const;
  /// The sample with the smallest max real part (the nearest to stable if none is).
  const GainSample& best_p() const;
  const GainSample& best_pi() const;
};

/// Scans the P and PI gains on the grid (std::invalid_argument for a bad grid).
GainSearch search_pitch_gains(const VerticalLinearModel& model, const GainGrid& grid);

/// The same vehicle with every LinearDamping coefficient (X_u … N_v) set to 0.
VehicleParams without_linear_damping(VehicleParams params);

}  // namespace lauv::model::analysis
