// The vertical-plane model linearised about an equilibrium (vertical_trim.hpp).
//
// State x = (u, w, q, θ), input δs (fins 1 and 3, spec §2.5), with
//   ẋ = (ν̇_u, ν̇_w, ν̇_q, q)
// where ν̇ comes from HydrodynamicModel::acceleration (the full M⁻¹ including the
// u–q coupling m z_G of M_RB; the vertical rows of M do not couple to v, p, r).
// A = ∂ẋ/∂x and B = ∂ẋ/∂δs by central differences D(h) with step
// h_i = step·max(1, |x_i|), step = 1e-5 by default, combined as 2·D(h/2) − D(h):
// the quadratic damping terms c·q|q| have a kink in their second derivative at
// q = 0, which is where every equilibrium sits, and there D(h) is off by
// exactly c·h; the combination removes that while smooth terms stay O(h²)
// (≈ 1e-10 here, as is the rounding). Poles are the eigenvalues of A.
//
// The paper's heave–pitch subsystem (w, q, θ) "with u held at its equilibrium
// value" is the 3×3 lower-right block of A (u frozen: its row and column are
// dropped) and the matching rows of B.
#pragma once

#include "lauv/model/analysis/poles.hpp"
#include "lauv/model/analysis/vertical_trim.hpp"

namespace lauv::model::analysis {

using Matrix4 = Eigen::Matrix4d;
using Vector4 = Eigen::Vector4d;

struct VerticalLinearModel {
  VerticalTrim trim;            // the equilibrium it is linearised about
  Matrix4 a = Matrix4::Zero();  // x = (u, w, q, θ)
  Vector4 b = Vector4::Zero();  // ∂ẋ/∂δs

  /// (w, q, θ) subsystem with u held at its equilibrium.
  Matrix3 a3() const { return a.bottomRightCorner<3, 3>(); }
  Vector3 b3() const { return b.tail<3>(); }
  Poles poles3() const { return poles_of(a3()); }
  Poles poles4() const { return poles_of(a); }
};

/// ẋ of the vertical-plane model at x = (u, w, q, θ).
Vector4 vertical_state_derivative(const HydrodynamicModel& model, double thrust, double elevator,
                                  const Vector4& x, double depth);

/// Linearises about `trim` (which must have found = true; std::invalid_argument
/// otherwise, or for step ≤ 0).
VerticalLinearModel linearise_vertical(const HydrodynamicModel& model, const VerticalTrim& trim,
                                       double step = 1e-5);

}  // namespace lauv::model::analysis
