// The LAUV's 6-DOF hydrodynamic model, term by term as in shared/spec/lauv-model.md §2.
// Everything here is fixed-size Eigen on the stack: no allocation per evaluation.
#include "lauv/model/hydrodynamics.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace lauv::model {
namespace {

/// S(a), with S(a) b = a × b.

/// x|x|: the quadratic-drag form that keeps the sign of x.
double signed_square(double x) {
  return x * std::abs(x);
}

Matrix3 rotation_body_to_ned(const Quaternion& attitude) {
  return attitude.normalized().toRotationMatrix();
}

}  // namespace

Matrix6 mass_matrix(const VehicleParams& params) {
  const MassProperties& mp = params.mass;
  const AddedMass& am = params.added_mass;
  const Matrix3 s_rg = skew(mp.r_g);
  // M_RB about the CB (spec §2.1) plus M_A = −diag(X_u̇, Y_v̇, Z_ẇ, K_ṗ, M_q̇, N_ṙ).
  Matrix6 m = Matrix6::Zero();
  m.topLeftCorner<3, 3>() = mp.mass * Matrix3::Identity();
  m.topRightCorner<3, 3>() = -mp.mass * s_rg;
  m.bottomLeftCorner<3, 3>() = mp.mass * s_rg;
  m.bottomRightCorner<3, 3>() = Vector3(mp.I_x, mp.I_y, mp.I_z).asDiagonal();
  Vector6 added;
  added << am.X_udot, am.Y_vdot, am.Z_wdot, am.K_pdot, am.M_qdot, am.N_rdot;
  m.diagonal() -= added;
  return m;
}

HydrodynamicModel::HydrodynamicModel(const VehicleParams& params)
    : params_(params), mass_(lauv::model::mass_matrix(params)) {
  // LDLT would also factor an indefinite M; refuse it here so that acceleration()
  // can never divide by a zero or negative pivot (validate_vehicle_params says why).
  const Eigen::LLT<Matrix6> llt(mass_);
  if (llt.info() != Eigen::Success || !mass_.allFinite()) {
    throw std::invalid_argument(
        "HydrodynamicModel: the mass matrix M = M_RB + M_A is not symmetric positive definite");
  }
  mass_ldlt_.compute(mass_);
}

Matrix6 HydrodynamicModel::coriolis_rigid_body(const Vector6& nu) const {
  // Spec §2.2 (Fossen 2011 eq. 3.57 with a general r_g); skew-symmetric, so νᵀC_RBν = 0.
  const MassProperties& mp = params_.mass;
  const double m = mp.mass;
  const Vector3 nu1 = nu.head<3>();
  const Vector3 nu2 = nu.tail<3>();
  const Matrix3 s_nu1 = skew(nu1);
  const Matrix3 s_nu2 = skew(nu2);
  const Matrix3 s_rg = skew(mp.r_g);
  const Vector3 i0_nu2(mp.I_x * nu2.x(), mp.I_y * nu2.y(), mp.I_z * nu2.z());

  Matrix6 c = Matrix6::Zero();
  c.topRightCorner<3, 3>() = -m * s_nu1 - m * s_nu2 * s_rg;
  c.bottomLeftCorner<3, 3>() = -m * s_nu1 + m * s_rg * s_nu2;
  c.bottomRightCorner<3, 3>() = -skew(i0_nu2);
  return c;
}

Matrix6 HydrodynamicModel::coriolis_added_mass(const Vector6& nu_r) const {
  // Spec §2.2 (Fossen 2011 eq. 6.43 for a diagonal M_A). Its lower-left block carries
  // the Munk moment −(Z_ẇ − X_u̇) u w in pitch (and (Y_v̇ − X_u̇) u v in yaw).
  const AddedMass& am = params_.added_mass;
  const Vector3 a1(am.X_udot * nu_r(0), am.Y_vdot * nu_r(1), am.Z_wdot * nu_r(2));
  const Vector3 a2(am.K_pdot * nu_r(3), am.M_qdot * nu_r(4), am.N_rdot * nu_r(5));
  const Matrix3 s_a1 = skew(a1);

  Matrix6 c = Matrix6::Zero();
  c.topRightCorner<3, 3>() = s_a1;
  c.bottomLeftCorner<3, 3>() = s_a1;
  c.bottomRightCorner<3, 3>() = skew(a2);
  return c;
}

Vector6 HydrodynamicModel::coriolis_forces(const Vector6& nu, const Vector6& nu_r) const {
  return coriolis_rigid_body(nu) * nu + coriolis_added_mass(nu_r) * nu_r;
}

Vector6 HydrodynamicModel::damping_forces(const Vector6& nu_r) const {
  // Spec §2.3, literally: linear, quadratic and lift terms, all in ν_r.
  const LinearDamping& dl = params_.linear_damping;
  const QuadraticDamping& dq = params_.quadratic_damping;
  const LiftCoefficients& lift = params_.lift;
  const double u = nu_r(0), v = nu_r(1), w = nu_r(2);
  const double p = nu_r(3), q = nu_r(4), r = nu_r(5);

  Vector6 f;
  f(0) = dl.X_u * u + dq.X_uu * signed_square(u);
  f(1) = dl.Y_v * v + dl.Y_r * r + dq.Y_vv * signed_square(v) + dq.Y_rr * signed_square(r) +
         u * (lift.Y_uv * v + lift.Y_ur * r);
  f(2) = dl.Z_w * w + dl.Z_q * q + dq.Z_ww * signed_square(w) + dq.Z_qq * signed_square(q) +
         u * (lift.Z_uw * w + lift.Z_uq * q);
  f(3) = dl.K_p * p + dq.K_pp * signed_square(p);
  f(4) = dl.M_w * w + dl.M_q * q + dq.M_ww * signed_square(w) + dq.M_qq * signed_square(q) +
         u * (lift.M_uw * w + lift.M_uq * q);
  f(5) = dl.N_v * v + dl.N_r * r + dq.N_vv * signed_square(v) + dq.N_rr * signed_square(r) +
         u * (lift.N_uv * v + lift.N_ur * r);
  return f;
}

double HydrodynamicModel::submerged_fraction(double depth) const {
  // The hull's cross-section is a circle of radius a = d/2 centred on the axis at
  // `depth` (+ down); the water is depth > 0. The wet part is a circular segment of
  // height h = depth + a, whose area is a²(acos t − t√(1−t²)) with t = (a − h)/a =
  // −depth/a; divided by πa² that is the fraction. It rises monotonically from 0 (the
  // bottom of the hull at the surface) through ½ (axis at the surface) to 1 (the top
  // of the hull at the surface). The attitude is ignored: the hull is treated as
  // level, which is what matters for a vehicle floating up and settling at the surface.
  const double a = 0.5 * params_.hull.diameter;
  if (!(a > 0.0)) {
    return depth >= 0.0 ? 1.0 : 0.0;
  }
  if (depth - a >= 0.0) {
    return 1.0;
  }
  if (depth + a <= 0.0) {
    return 0.0;
  }
  const double t = -depth / a;
  return (std::acos(t) - t * std::sqrt(1.0 - t * t)) / std::numbers::pi;
}

void HydrodynamicModel::set_buoyancy_loss(double newtons) {
  if (std::isfinite(newtons))
    buoyancy_loss_ = std::clamp(newtons, 0.0, params_.mass.buoyancy);
}

Vector6 HydrodynamicModel::restoring_forces(const Quaternion& attitude, double depth) const {
  // Spec §2.4 from the rotation: Rᵀ e_z = (−sinθ, cosθ sinφ, cosθ cosφ) is "down" in
  // body axes. Weight W acts at the CG (moment r_g × f_g), buoyancy at the CB, which
  // is the body origin, so it gives no moment. g(η) is the negative of that wrench.
  const MassProperties& mp = params_.mass;
  const Vector3 down_body = rotation_body_to_ned(attitude).transpose() * Vector3::UnitZ();
  const double buoyancy = (mp.buoyancy - buoyancy_loss_) * submerged_fraction(depth);
  const Vector3 f_g = mp.weight * down_body;
  const Vector3 f_b = -buoyancy * down_body;

  Vector6 g;
  g.head<3>() = -(f_g + f_b);
  g.tail<3>() = -mp.r_g.cross(f_g);
  return g;
}

Vector6 HydrodynamicModel::actuation_forces(double u_r, const ActuationInput& input) const {
  // Spec §2.5. Each fin carries half its pair's coefficient, at its own centre of
  // pressure; summing r_i × F_i gives M_uuδs = −x_fin Z_uuδs and N_uuδr = x_fin Y_uuδr
  // for equal deflections of a pair, and roll for differential deflections.
  const FinParams& fp = params_.fins;
  const double x_prop = input.propeller_thrust;
  const double uu = signed_square(u_r);
  const double half_z = 0.5 * fp.Z_uuds * uu;  // heave force per rad, horizontal fins
  const double half_y = 0.5 * fp.Y_uudr * uu;  // sway force per rad, vertical fins

  const Vector3 r_fin[kFinCount] = {
      Vector3(fp.x_fin, 0.0, -fp.r_fin),  // 0 top
      Vector3(fp.x_fin, fp.r_fin, 0.0),   // 1 starboard
      Vector3(fp.x_fin, 0.0, fp.r_fin),   // 2 bottom
      Vector3(fp.x_fin, -fp.r_fin, 0.0),  // 3 port
  };
  const Vector3 f_fin[kFinCount] = {
      Vector3(0.0, half_y * input.fin_angle[kFinTop], 0.0),
      Vector3(0.0, 0.0, half_z * input.fin_angle[kFinStarboard]),
      Vector3(0.0, half_y * input.fin_angle[kFinBottom], 0.0),
      Vector3(0.0, 0.0, half_z * input.fin_angle[kFinPort]),
  };

  Vector6 tau;
  tau << x_prop, 0.0, 0.0, params_.thruster.K_prop * x_prop, 0.0, 0.0;
  for (int i = 0; i < kFinCount; ++i) {
    tau.head<3>() += f_fin[i];
    tau.tail<3>() += r_fin[i].cross(f_fin[i]);
  }
  return tau;
}

Vector6 HydrodynamicModel::relative_velocity(const VehicleState& state,
                                             const Vector3& current_ned) {
  Vector6 nu_r = state.nu;
  nu_r.head<3>() -= rotation_body_to_ned(state.attitude).transpose() * current_ned;
  return nu_r;
}

ForceBreakdown HydrodynamicModel::forces(const VehicleState& state, const ActuationInput& input,
                                         const Vector3& current_ned) const {
  const Vector6 nu_r = relative_velocity(state, current_ned);
  ForceBreakdown out;
  out.coriolis = coriolis_forces(state.nu, nu_r);
  out.damping = damping_forces(nu_r);
  out.restoring = restoring_forces(state.attitude, state.position.z());
  out.actuation = actuation_forces(nu_r(0), input);
  return out;
}

Vector6 HydrodynamicModel::acceleration(const VehicleState& state, const ActuationInput& input,
                                        const Vector3& current_ned) const {
  return mass_ldlt_.solve(forces(state, input, current_ned).net());
}

}  // namespace lauv::model
