#include "lauv/model/rk4_integrator.hpp"

namespace lauv::model {
namespace {

Eigen::Vector4d quaternion_coeffs(const Quaternion& q) {
  return {q.w(), q.x(), q.y(), q.z()};
}

Quaternion quaternion_from_coeffs(const Eigen::Vector4d& c) {
  return Quaternion(c(0), c(1), c(2), c(3));
}

// State plus h·derivative, with the quaternion added as a plain 4-vector (the
// RK4 stages need not be unit quaternions; only the final result is normalised).
VehicleState advance(const VehicleState& s, const StateDerivative& d, double h) {
  VehicleState out;
  out.position = s.position + h * d.position_dot;
  out.attitude = quaternion_from_coeffs(quaternion_coeffs(s.attitude) + h * d.attitude_dot);
  out.nu = s.nu + h * d.nu_dot;
  return out;
}

}  // namespace

StateDerivative state_derivative(const HydrodynamicModel& model, const VehicleState& state,
                                 const ActuationInput& input, const Vector3& current_ned) {
  // The model expects a unit attitude; the RK4 stages may drift from unit norm.
  VehicleState unit = state;
  unit.attitude.normalize();
  StateDerivative d;
  d.position_dot = unit.attitude * state.nu.head<3>();
  const Vector3 w = state.nu.tail<3>();
  const Quaternion& q = state.attitude;
  // q̇ = ½ q ⊗ (0, ω_body)
  d.attitude_dot = 0.5 * Eigen::Vector4d(-q.x() * w.x() - q.y() * w.y() - q.z() * w.z(),
                                         q.w() * w.x() + q.y() * w.z() - q.z() * w.y(),
                                         q.w() * w.y() - q.x() * w.z() + q.z() * w.x(),
                                         q.w() * w.z() + q.x() * w.y() - q.y() * w.x());
  d.nu_dot = model.acceleration(unit, input, current_ned);
  return d;
}

VehicleState rk4_step(const HydrodynamicModel& model, const VehicleState& s,
                      const ActuationInput& input, const Vector3& current_ned, double dt) {
  const StateDerivative k1 = state_derivative(model, s, input, current_ned);
  const StateDerivative k2 = state_derivative(model, advance(s, k1, dt / 2), input, current_ned);
  const StateDerivative k3 = state_derivative(model, advance(s, k2, dt / 2), input, current_ned);
  const StateDerivative k4 = state_derivative(model, advance(s, k3, dt), input, current_ned);
  StateDerivative sum;
  sum.position_dot = k1.position_dot + 2 * k2.position_dot + 2 * k3.position_dot + k4.position_dot;
  sum.attitude_dot = k1.attitude_dot + 2 * k2.attitude_dot + 2 * k3.attitude_dot + k4.attitude_dot;
  sum.nu_dot = k1.nu_dot + 2 * k2.nu_dot + 2 * k3.nu_dot + k4.nu_dot;
  VehicleState out = advance(s, sum, dt / 6);
  out.attitude.normalize();
  return out;
}

}  // namespace lauv::model
