#include "lauv/model/ode_coupling.hpp"

namespace lauv::model {

RigidBodyAtCg rigid_body_at_cg(const VehicleParams& params) {
  RigidBodyAtCg b;
  b.mass = params.mass.mass;
  b.r_g = params.mass.r_g;
  const Matrix3 inertia_cb =
      Vector3(params.mass.I_x, params.mass.I_y, params.mass.I_z).asDiagonal();
  // Parallel axis: I_CB = I_CG − m S(r_g)²  (Fossen eq. 3.37).
  const Matrix3 s = skew(b.r_g);
  b.inertia_cg = inertia_cb + b.mass * s * s;
  return b;
}

CgState cg_state_of(const RigidBodyAtCg& body, const VehicleState& s) {
  const Matrix3 R = s.attitude.toRotationMatrix();
  const Vector3 v = s.nu.head<3>();
  const Vector3 w = s.nu.tail<3>();
  CgState cg;
  cg.position = s.position + R * body.r_g;
  cg.attitude = s.attitude;
  cg.velocity_world = R * (v + w.cross(body.r_g));
  cg.omega_world = R * w;
  return cg;
}

VehicleState cb_state_of(const RigidBodyAtCg& body, const CgState& cg) {
  const Quaternion q = cg.attitude.normalized();
  const Matrix3 R = q.toRotationMatrix();
  const Vector3 w = R.transpose() * cg.omega_world;
  const Vector3 v_cg = R.transpose() * cg.velocity_world;
  VehicleState s;
  s.position = cg.position - R * body.r_g;
  s.attitude = q;
  s.nu.head<3>() = v_cg - w.cross(body.r_g);
  s.nu.tail<3>() = w;
  return s;
}

Wrench wrench_for_acceleration(const RigidBodyAtCg& body, const VehicleState& s,
                               const Vector6& nu_dot) {
  const Matrix3 R = s.attitude.toRotationMatrix();
  const Vector3 v = s.nu.head<3>();
  const Vector3 w = s.nu.tail<3>();
  const Vector3 v_dot = nu_dot.head<3>();
  const Vector3 w_dot = nu_dot.tail<3>();
  const Vector3 a_cg = v_dot + w.cross(v) + w_dot.cross(body.r_g) + w.cross(w.cross(body.r_g));
  Wrench out;
  out.force_world = R * (body.mass * a_cg);
  out.torque_world = R * (body.inertia_cg * w_dot);
  return out;
}

}  // namespace lauv::model
