// The reference integrator: classical fourth-order Runge–Kutta on the same
// right-hand side the ODE world uses (HydrodynamicModel::acceleration plus the
// rigid-body kinematics), with the actuation and the current held over the
// step. It exists to check the ODE coupling (spec §6) and as the `rk4`
// integrator of `lauvsim simulate`.
#pragma once

#include <Eigen/Core>

#include "lauv/model/hydrodynamics.hpp"
#include "lauv/model/types.hpp"

namespace lauv::model {

/// d/dt of a VehicleState: ṗ = R v, q̇ = ½ q ⊗ (0, ω) (as w, x, y, z), ν̇.
struct StateDerivative {
  Vector3 position_dot;
  Eigen::Vector4d attitude_dot;
  Vector6 nu_dot;
};

StateDerivative state_derivative(const HydrodynamicModel& model, const VehicleState& state,
                                 const ActuationInput& input, const Vector3& current_ned);

/// One RK4 step of dt; the attitude quaternion is renormalised at the end.
VehicleState rk4_step(const HydrodynamicModel& model, const VehicleState& state,
                      const ActuationInput& input, const Vector3& current_ned, double dt);

}  // namespace lauv::model
