// The LAUV's nonlinear 6-DOF hydrodynamic model (shared/spec/lauv-model.md §2):
//
//   M ν̇ + C(ν) ν + D(ν) ν + L(ν) ν + g(η) = τ
//
// Each term is available on its own (for tests and analysis) and summed in
// acceleration(). Evaluations use fixed-size Eigen types only: no heap
// allocation, safe to call from the real-time loop.
#pragma once

#include <Eigen/Cholesky>

#include "lauv/model/types.hpp"
#include "lauv/model/vehicle_params.hpp"

namespace lauv::model {

/// The generalised forces acting on the vehicle at one instant, body frame at the CB.
struct ForceBreakdown {
  Vector6 coriolis;   // C_RB(ν)ν + C_A(ν_r)ν_r (a force to subtract)
  Vector6 damping;    // −(D(ν_r) + L(ν_r)) ν_r (an applied force)
  Vector6 restoring;  // g(η) (a force to subtract)
  Vector6 actuation;  // τ: propeller and the four fins
  /// τ − C(ν)ν − (D+L)ν − g(η): what M ν̇ equals.
  Vector6 net() const { return actuation + damping - coriolis - restoring; }
};

/// M = M_RB + M_A of a parameter set (spec §2.1), not checked.
Matrix6 mass_matrix(const VehicleParams& params);

class HydrodynamicModel {
 public:
  /// Takes a copy of the parameters; they must be valid (vehicle_file.hpp validates).
  /// Throws std::invalid_argument if M = M_RB + M_A is not positive definite.
  explicit HydrodynamicModel(const VehicleParams& params);

  const VehicleParams& params() const { return params_; }

  /// Buoyancy lost to water taken in (a leak: drivers/vehicle_faults.hpp), N,
  /// at the CB, from now on; 0 by default. Clamped to [0, B].
  void set_buoyancy_loss(double newtons);
  double buoyancy_loss() const { return buoyancy_loss_; }

  /// M = M_RB + M_A (spec §2.1), constant.
  const Matrix6& mass_matrix() const { return mass_; }

  /// C_RB(ν) ν + C_A(ν_r) ν_r (spec §2.2). With nu_r = nu this is C(ν)ν.
  Vector6 coriolis_forces(const Vector6& nu, const Vector6& nu_r) const;
  /// The full matrices, for tests (νᵀCν = 0) and linearisation.
  Matrix6 coriolis_rigid_body(const Vector6& nu) const;
  Matrix6 coriolis_added_mass(const Vector6& nu_r) const;

  /// −(D(ν_r) + L(ν_r)) ν_r as forces (spec §2.3).
  Vector6 damping_forces(const Vector6& nu_r) const;

  /// g(η) (spec §2.4) for the attitude and CB depth (m, + down), with the
  /// buoyancy (less any buoyancy_loss()) scaled by the submerged fraction of
  /// the hull near the surface.
  Vector6 restoring_forces(const Quaternion& attitude, double depth) const;

  /// Fraction (0..1) of the hull's buoyancy acting when its axis is at `depth`: the
  /// wet area of the circular cross-section (diameter d), a circular segment. 0 when
  /// the bottom of the hull is out (depth <= -d/2), 1/2 at depth 0, 1 when the top
  /// is under (depth >= d/2), monotone in between. The hull is taken as level.
  double submerged_fraction(double depth) const;

  /// τ (spec §2.5): propeller thrust and roll moment, and each fin's force at
  /// its own centre of pressure, with u_r the surge speed through the water.
  Vector6 actuation_forces(double u_r, const ActuationInput& input) const;

  /// ν_r = ν − [Rᵀ v_c; 0] for a current v_c given in NED (spec §2.6).
  static Vector6 relative_velocity(const VehicleState& state, const Vector3& current_ned);

  /// Every term at this instant.
  ForceBreakdown forces(const VehicleState& state, const ActuationInput& input,
                        const Vector3& current_ned) const;

  /// ν̇ = M⁻¹ (τ − C(ν)ν − (D+L)ν − g(η)).
  Vector6 acceleration(const VehicleState& state, const ActuationInput& input,
                       const Vector3& current_ned = Vector3::Zero()) const;

 private:
  VehicleParams params_;
  double buoyancy_loss_ = 0.0;
  Matrix6 mass_;
  Eigen::LDLT<Matrix6> mass_ldlt_;  // M is symmetric positive definite
};

}  // namespace lauv::model
