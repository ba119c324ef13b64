#include "lauv/model/types.hpp"

#include <algorithm>
#include <cmath>

namespace lauv::model {

Matrix3 skew(const Vector3& a) {
  Matrix3 s;
  s << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return s;
}

Vector3 euler_from_quaternion(const Quaternion& q_in) {
  const Quaternion q = q_in.normalized();
  const Matrix3 R = q.toRotationMatrix();
  // R = Rz(psi) Ry(theta) Rx(phi) (Fossen eq. 2.18).
  const double phi = std::atan2(R(2, 1), R(2, 2));
  const double theta = -std::asin(std::clamp(R(2, 0), -1.0, 1.0));
  const double psi = std::atan2(R(1, 0), R(0, 0));
  return {phi, theta, psi};
}

Quaternion quaternion_from_euler(double phi, double theta, double psi) {
  return Quaternion(Eigen::AngleAxisd(psi, Vector3::UnitZ()) *
                    Eigen::AngleAxisd(theta, Vector3::UnitY()) *
                    Eigen::AngleAxisd(phi, Vector3::UnitX()));
}

Vector6 eta_of(const VehicleState& s) {
  Vector6 eta;
  eta.head<3>() = s.position;
  eta.tail<3>() = euler_from_quaternion(s.attitude);
  return eta;
}

VehicleState state_from_eta(const Vector6& eta, const Vector6& nu) {
  VehicleState s;
  s.position = eta.head<3>();
  s.attitude = quaternion_from_euler(eta(3), eta(4), eta(5));
  s.nu = nu;
  return s;
}

Vector6 eta_dot(const Vector6& eta, const Vector6& nu) {
  const double phi = eta(3), theta = eta(4);
  const Matrix3 R = quaternion_from_euler(phi, theta, eta(5)).toRotationMatrix();
  const double cphi = std::cos(phi), sphi = std::sin(phi);
  const double cth = std::cos(theta), tth = std::tan(theta);
  Matrix3 T;  // Fossen eq. 2.41
  T << 1.0, sphi * tth, cphi * tth, 0.0, cphi, -sphi, 0.0, sphi / cth, cphi / cth;
  Vector6 out;
  out.head<3>() = R * nu.head<3>();
  out.tail<3>() = T * nu.tail<3>();
  return out;
}

}  // namespace lauv::model
