// Fixed-size types shared by the whole model: vectors, the vehicle state and
// the actuation that drives it. Frames and conventions: shared/spec/lauv-model.md §1.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

namespace lauv::model {

using Vector3 = Eigen::Vector3d;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix3 = Eigen::Matrix3d;
using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Quaternion = Eigen::Quaterniond;

/// Fins in "+" configuration, numbered clockwise looking forward (spec §2.5).
enum Fin : int { kFinTop = 0, kFinStarboard = 1, kFinBottom = 2, kFinPort = 3 };
inline constexpr int kFinCount = 4;
using FinAngles = std::array<double, kFinCount>;  // rad, + as in spec §2.5

/// Rigid-body state of one vehicle. The body origin is the centre of buoyancy (CB).
struct VehicleState {
  Vector3 position = Vector3::Zero();            // NED position of the CB, m
  Quaternion attitude = Quaternion::Identity();  // body -> NED rotation
  Vector6 nu = Vector6::Zero();                  // [u v w p q r] at the CB, body frame
};

/// What the actuators deliver to the hull at this instant (after their dynamics).
struct ActuationInput {
  double propeller_thrust = 0.0;  // X_prop, N, along +x body
  FinAngles fin_angle{};          // actual fin deflections, rad
};

/// The skew-symmetric matrix S(a) with S(a) b = a × b (Fossen's S).
Matrix3 skew(const Vector3& a);

/// ZYX Euler angles [phi theta psi] (rad) of an attitude quaternion.
Vector3 euler_from_quaternion(const Quaternion& q);
/// Attitude quaternion of ZYX Euler angles (rad).
Quaternion quaternion_from_euler(double phi, double theta, double psi);
/// η = [x y z phi theta psi] of a state.
Vector6 eta_of(const VehicleState& s);
/// A state from η and ν.
VehicleState state_from_eta(const Vector6& eta, const Vector6& nu);
/// η̇ = J(η) ν (Fossen eq. 2.40). Singular at theta = ±90°; only for reporting.
Vector6 eta_dot(const Vector6& eta, const Vector6& nu);

}  // namespace lauv::model
