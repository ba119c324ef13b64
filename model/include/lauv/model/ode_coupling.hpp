// How a vehicle of the model becomes an ODE rigid body (spec §7), and back.
//
// ODE knows one scalar mass and a 3×3 inertia about the body's origin, which
// must be the centre of gravity. The LAUV's added mass is anisotropic (19 kg in
// surge, 34 kg in sway and heave) and cannot be folded into it, and feeding
// ODE −M_A ν̇ from the previous step oscillates when M_A is comparable to m.
// So the full model is solved for ν̇ first (HydrodynamicModel::acceleration),
// and ODE is handed the wrench that makes its rigid body (mass m, inertia
// about the CG) accelerate exactly so:
//
//   a_CG = v̇ + ω × v + ω̇ × r_g + ω × (ω × r_g)   (CG acceleration, body frame)
//   F    = R · m · a_CG                           (world frame, at the CG)
//   T    = R · I_CG · ω̇                           (world frame)
//
// with the body's gyroscopic term switched off in ODE (dBodySetGyroscopicMode
// 0): ω × Iω is already inside the model's Coriolis matrix, and ODE adding it
// again would count it twice. ODE then integrates (semi-implicit Euler in
// dWorldStep, first order) and resolves contacts with the seabed and other
// vehicles, which is what it is good at.
#pragma once

#include "lauv/model/types.hpp"
#include "lauv/model/vehicle_params.hpp"

namespace lauv::model {

/// The rigid body ODE integrates: the vehicle's mass and its inertia about the
/// CG (parallel-axis theorem from the spec's inertia about the CB).
struct RigidBodyAtCg {
  double mass = 0.0;
  Matrix3 inertia_cg = Matrix3::Identity();
  Vector3 r_g = Vector3::Zero();  // CG relative to the CB, body frame
};

RigidBodyAtCg rigid_body_at_cg(const VehicleParams& params);

/// A body state as ODE holds it: at the CG, velocities in the world frame.
struct CgState {
  Vector3 position = Vector3::Zero();
  Quaternion attitude = Quaternion::Identity();
  Vector3 velocity_world = Vector3::Zero();
  Vector3 omega_world = Vector3::Zero();
};

CgState cg_state_of(const RigidBodyAtCg& body, const VehicleState& cb_state);
VehicleState cb_state_of(const RigidBodyAtCg& body, const CgState& cg_state);

struct Wrench {
  Vector3 force_world = Vector3::Zero();  // at the CG
  Vector3 torque_world = Vector3::Zero();
};

/// The wrench that gives ODE's body (gyroscopic mode off) the acceleration ν̇
/// (body frame, at the CB) in the state `cb_state`.
Wrench wrench_for_acceleration(const RigidBodyAtCg& body, const VehicleState& cb_state,
                               const Vector6& nu_dot);

}  // namespace lauv::model
