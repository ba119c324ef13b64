// The vehicle file: its declaration is in vehicle_file.hpp; here are the
// physical rules that need the model (mass matrix, inertia about the CG) and
// the loading entry points.
#include "lauv/model/vehicle_file.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <sstream>
#include <utility>

#include "lauv/model/config_reader.hpp"
#include "lauv/model/config_validator.hpp"
#include "lauv/model/hydrodynamics.hpp"
#include "lauv/model/ode_coupling.hpp"

namespace lauv::model {
namespace vehicle_rules {

std::string weight(const VehicleParams& p) {
  const double mg = p.mass.mass * p.gravity;
  if (std::abs(p.mass.weight - mg) <= 1e-6 * mg)
    return "";
  return "is " + config_number(p.mass.weight) +
         " N but must equal mass × gravity = " + config_number(mg) + " N (within 1e-6 relative)";
}

// The i-th diagonal entries of M_RB and of the added mass, in ν's order.
double rigid_entry(const VehicleParams& p, int i) {
  const MassProperties& mp = p.mass;
  const double rigid[6] = {mp.mass, mp.mass, mp.mass, mp.I_x, mp.I_y, mp.I_z};
  return rigid[i];
}

double added_entry(const VehicleParams& p, int i) {
  const AddedMass& am = p.added_mass;
  const double added[6] = {am.X_udot, am.Y_vdot, am.Z_wdot, am.K_pdot, am.M_qdot, am.N_rdot};
  return added[i];
}

std::string mass_diagonal(const VehicleParams& p, int i) {
  const char* name[6] = {"m − X_udot",   "m − Y_vdot",   "m − Z_wdot",
                         "I_x − K_pdot", "I_y − M_qdot", "I_z − N_rdot"};
  const double m_ii = rigid_entry(p, i) - added_entry(p, i);
  if (m_ii > 0.0)
    return "";
  return "makes the mass matrix M = M_RB + M_A not positive definite: M(" + std::to_string(i + 1) +
         "," + std::to_string(i + 1) + ") = " + name[i] + " = " + config_number(m_ii) +
         " <= 0 (added-mass coefficients are negative in SNAME notation)";
}

std::string mass_matrix(const VehicleParams& p) {
  if (Eigen::LLT<Matrix6>(model::mass_matrix(p)).info() == Eigen::Success)
    return "";
  return "makes the mass matrix M = M_RB + M_A not positive definite: the coupling m·S(r_g) is "
         "too large for the rotational entries (I_x, I_y, I_z)";
}

std::string inertia_at_cg(const VehicleParams& p) {
  // ODE integrates the rigid body alone (spec §7): its inertia about the CG,
  // I_CB + m·S(r_g)², must be positive definite too. The added mass makes M
  // more forgiving than that, so M passing is not enough.
  if (Eigen::LLT<Matrix3>(rigid_body_at_cg(p).inertia_cg).info() == Eigen::Success)
    return "";
  return "makes the rigid body's inertia about the CG (I_CB + m·S(r_g)², what ODE integrates) "
         "not positive definite: the CG is too far from the CB for I_x, I_y, I_z";
}

std::string fin_moment(double moment, double expected, const char* formula) {
  const double tol = 1e-6 * std::max(std::abs(moment), std::abs(expected));
  if (std::abs(moment - expected) <= tol)
    return "";
  return "is " + config_number(moment) + " but must equal " + formula + " = " +
         config_number(expected) +
         " (within 1e-6 relative): the model applies each fin's force at its centre of "
         "pressure and takes the moment as r_i × F_i (spec §2.5), so this coefficient is fixed "
         "by the force coefficient and x_fin";
}

std::string within(double v, double lo, double hi, const char* unit, const char* why) {
  if (v >= lo && v <= hi)
    return "";
  return "is " + config_number(v) + " " + unit + " but must be in [" + config_number(lo) + ", " +
         config_number(hi) + "] " + unit + " for a vehicle of the LAUV's kind: " + why;
}

std::string buoyancy_ratio(const VehicleParams& p) {
  const double ratio = p.mass.buoyancy / p.mass.weight;
  if (ratio >= 0.5 && ratio <= 2.0)
    return "";
  return "is " + config_number(ratio) +
         " times the weight but must be within [0.5, 2] of it: an AUV is trimmed near neutral "
         "buoyancy, and its restoring moments assume it";
}

std::string inertia(const VehicleParams& p, double value) {
  // No body of mass m within a length L has a moment of inertia above m·L²
  // about an axis through it; far below it the rotation is too stiff for the
  // fixed step, and the Cholesky factorisations (Eigen's and ODE's) see
  // entries of wildly different scales.
  const double scale = p.mass.mass * p.hull.length * p.hull.length;
  if (value <= scale && value >= 1e-6 * scale)
    return "";
  return "is " + config_number(value) + " kg·m² but must be in [1e-6, 1] × m·L² = [" +
         config_number(1e-6 * scale) + ", " + config_number(scale) +
         "] kg·m²: no body of this mass and length has more, and one with far less cannot be "
         "integrated at a fixed step";
}

std::string cg_offset(const VehicleParams& p) {
  const double half = p.hull.length / 2;
  if (p.mass.r_g.norm() <= half)
    return "";
  return "puts the CG " + config_number(p.mass.r_g.norm()) +
         " m from the CB, outside the hull (more than L/2 = " + config_number(half) + " m)";
}

std::string added_mass_scale(const VehicleParams& p, int i) {
  const double added = added_entry(p, i), rigid = rigid_entry(p, i);
  if (std::abs(added) <= 10 * rigid)
    return "";
  return "is " + config_number(added) + ", more than 10 times the rigid-body entry (" +
         config_number(rigid) +
         "): a slender hull's added mass is a fraction of its displaced water's mass";
}

std::string linear_damping_step(const VehicleParams& p, int i, const ValidationContext& c) {
  // ODE's step is explicit in the hydrodynamic forces: a linear damping d on
  // an inertia M_ii decays the velocity by a factor 1 − h·|d|/M_ii per step,
  // which must stay in (0, 1] for the velocity not to reverse and grow.
  const double m_ii = model::mass_matrix(p)(i, i);
  const LinearDamping& d = p.linear_damping;
  const double diag[6] = {d.X_u, d.Y_v, d.Z_w, d.K_p, d.M_q, d.N_r};
  const double h = static_cast<double>(c.tick_period_ns) * 1e-9;
  if (std::abs(diag[i]) * h < m_ii)
    return "";
  return "is " + config_number(diag[i]) +
         " but must damp slower than the step can follow: |d|·h = " +
         config_number(std::abs(diag[i]) * h) + " must be below M(" + std::to_string(i + 1) + "," +
         std::to_string(i + 1) + ") = " + config_number(m_ii) + " (h = " + config_number(h) +
         " s, the explicit step would reverse the velocity and diverge)";
}

}  // namespace vehicle_rules

namespace {

VehicleFileError as_vehicle_error(const ConfigFileError& e) {
  return VehicleFileError(e.file(), e.line(), e.key(), e.problem());
}

}  // namespace

VehicleFileError::VehicleFileError(std::string file, int line, std::string key, std::string what)
    : ConfigFileError(std::move(file), line, std::move(key), std::move(what)) {}

VehicleParams read_vehicle_file(const std::filesystem::path& path, ConfigOrigin& origin) {
  try {
    VehicleParams p;
    ConfigReader::read_file(path, "vehicle file", p, origin);
    return p;
  } catch (const VehicleFileError&) {
    throw;
  } catch (const ConfigFileError& e) {
    throw as_vehicle_error(e);
  }
}

void validate_vehicle_file(const VehicleParams& params, const ConfigOrigin& origin,
                           const ValidationContext& context) {
  try {
    ConfigValidator::validate(params, origin, context);
  } catch (const VehicleFileError&) {
    throw;
  } catch (const ConfigFileError& e) {
    throw as_vehicle_error(e);
  }
}

void validate_vehicle_params(const VehicleParams& params, const std::string& source_name,
                             const ValidationContext& context) {
  ConfigOrigin origin;
  origin.file = source_name;
  validate_vehicle_file(params, origin, context);
}

VehicleParams parse_vehicle_yaml(std::string_view yaml, const std::string& source_name) {
  ConfigOrigin origin;
  origin.file = source_name;
  VehicleParams p;
  try {
    ConfigReader::read(yaml, p, origin);
  } catch (const ConfigFileError& e) {
    throw as_vehicle_error(e);
  }
  validate_vehicle_file(p, origin, {});
  return p;
}

VehicleParams load_vehicle_file(const std::filesystem::path& path) {
  ConfigOrigin origin;
  const VehicleParams p = read_vehicle_file(path, origin);
  validate_vehicle_file(p, origin, {});
  return p;
}

}  // namespace lauv::model
