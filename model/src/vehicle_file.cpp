// The vehicle file loader: YAML (yaml-cpp) to VehicleParams, strictly. The file's
// structure mirrors VehicleParams; the schema is written out below in
// parse_vehicle_yaml, one line per key. Every value's line is remembered so that a
// physical check that fails after parsing still points at the line to fix.
#include "lauv/model/vehicle_file.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>
#include <utility>

#include "lauv/model/hydrodynamics.hpp"
#include "lauv/model/ode_coupling.hpp"
#include "lauv/model/yaml_reader.hpp"

namespace lauv::model {
namespace {

std::string num(double x) {
  std::ostringstream s;
  s.precision(10);
  s << x;
  return s.str();
}

constexpr double kDegToRad = std::numbers::pi / 180.0;

// ---------------------------------------------------------------------------
// Physical checks. They return the first problem found (key in the file's dotted
// notation, and why), so that the loader can attach the line of that key.

struct Problem {
  std::string key;
  std::string what;
};

std::optional<Problem> positive(const char* key, double value, const char* unit) {
  if (value > 0.0) {
    return std::nullopt;
  }
  return Problem{key, "must be > 0, got " + num(value) + " " + unit};
}

std::optional<Problem> dissipative(const char* key, double value) {
  if (value <= 0.0) {
    return std::nullopt;
  }
  return Problem{key, "diagonal damping must be <= 0, got " + num(value) +
                          ": a positive coefficient would inject energy (force = coefficient "
                          "× velocity, SNAME sign convention)"};
}

std::optional<Problem> fin_moment(const char* key, double moment, double expected,
                                  const std::string& formula) {
  const double tol = 1e-6 * std::max(std::abs(moment), std::abs(expected));
  if (std::abs(moment - expected) <= tol) {
    return std::nullopt;
  }
  return Problem{key, "is " + num(moment) + " but must equal " + formula + " = " + num(expected) +
                          " (within 1e-6 relative): the model applies each fin's force at its "
                          "centre of pressure and takes the moment as r_i × F_i (spec §2.5), so "
                          "this coefficient is fixed by the force coefficient and x_fin"};
}

std::optional<Problem> mass_matrix_problem(const VehicleParams& p) {
  const MassProperties& mp = p.mass;
  const AddedMass& am = p.added_mass;
  struct Diagonal {
    const char* key;
    double rigid;
    double added;
    const char* name;
  };
  const Diagonal diag[6] = {
      {"added_mass.X_udot", mp.mass, am.X_udot, "m − X_udot"},
      {"added_mass.Y_vdot", mp.mass, am.Y_vdot, "m − Y_vdot"},
      {"added_mass.Z_wdot", mp.mass, am.Z_wdot, "m − Z_wdot"},
      {"added_mass.K_pdot", mp.I_x, am.K_pdot, "I_x − K_pdot"},
      {"added_mass.M_qdot", mp.I_y, am.M_qdot, "I_y − M_qdot"},
      {"added_mass.N_rdot", mp.I_z, am.N_rdot, "I_z − N_rdot"},
  };
  for (int i = 0; i < 6; ++i) {
    const double m_ii = diag[i].rigid - diag[i].added;
    if (!(m_ii > 0.0)) {
      return Problem{diag[i].key,
                     "makes the mass matrix M = M_RB + M_A not positive definite: M(" +
                         std::to_string(i + 1) + "," + std::to_string(i + 1) +
                         ") = " + diag[i].name + " = " + num(m_ii) +
                         " <= 0 (added-mass coefficients are negative in SNAME notation)"};
    }
  }
  const Matrix6 m = mass_matrix(p);
  if (Eigen::LLT<Matrix6>(m).info() != Eigen::Success) {
    return Problem{"mass.r_g",
                   "makes the mass matrix M = M_RB + M_A not positive definite: the coupling "
                   "m·S(r_g) is too large for the rotational entries (I_x, I_y, I_z)"};
  }
  // ODE integrates the rigid body alone (spec §7): its inertia about the CG,
  // I_CB + m·S(r_g)², must be positive definite too. The added mass makes M
  // more forgiving than that, so M passing is not enough.
  if (Eigen::LLT<Matrix3>(rigid_body_at_cg(p).inertia_cg).info() != Eigen::Success) {
    return Problem{"mass.r_g",
                   "makes the rigid body's inertia about the CG (I_CB + m·S(r_g)², what ODE "
                   "integrates) not positive definite: the CG is too far from the CB for I_x, "
                   "I_y, I_z"};
  }
  return std::nullopt;
}

std::optional<Problem> find_problem(const VehicleParams& p) {
  if (p.name.empty()) {
    return Problem{"name", "must not be empty"};
  }
  // Every number must be finite before anything is compared with it.
  const std::pair<const char*, double> values[] = {
      {"water_density", p.water_density},
      {"gravity", p.gravity},
      {"mass.mass", p.mass.mass},
      {"mass.weight", p.mass.weight},
      {"mass.buoyancy", p.mass.buoyancy},
      {"mass.r_g", p.mass.r_g.x()},
      {"mass.r_g", p.mass.r_g.y()},
      {"mass.r_g", p.mass.r_g.z()},
      {"mass.I_x", p.mass.I_x},
      {"mass.I_y", p.mass.I_y},
      {"mass.I_z", p.mass.I_z},
      {"added_mass.X_udot", p.added_mass.X_udot},
      {"added_mass.Y_vdot", p.added_mass.Y_vdot},
      {"added_mass.Z_wdot", p.added_mass.Z_wdot},
      {"added_mass.K_pdot", p.added_mass.K_pdot},
      {"added_mass.M_qdot", p.added_mass.M_qdot},
      {"added_mass.N_rdot", p.added_mass.N_rdot},
      {"damping.linear.X_u", p.linear_damping.X_u},
      {"damping.linear.Y_v", p.linear_damping.Y_v},
      {"damping.linear.Z_w", p.linear_damping.Z_w},
      {"damping.linear.K_p", p.linear_damping.K_p},
      {"damping.linear.M_q", p.linear_damping.M_q},
      {"damping.linear.N_r", p.linear_damping.N_r},
      {"damping.linear.Y_r", p.linear_damping.Y_r},
      {"damping.linear.Z_q", p.linear_damping.Z_q},
      {"damping.linear.M_w", p.linear_damping.M_w},
      {"damping.linear.N_v", p.linear_damping.N_v},
      {"damping.quadratic.X_uu", p.quadratic_damping.X_uu},
      {"damping.quadratic.Y_vv", p.quadratic_damping.Y_vv},
      {"damping.quadratic.Z_ww", p.quadratic_damping.Z_ww},
      {"damping.quadratic.K_pp", p.quadratic_damping.K_pp},
      {"damping.quadratic.M_qq", p.quadratic_damping.M_qq},
      {"damping.quadratic.N_rr", p.quadratic_damping.N_rr},
      {"damping.quadratic.Y_rr", p.quadratic_damping.Y_rr},
      {"damping.quadratic.Z_qq", p.quadratic_damping.Z_qq},
      {"damping.quadratic.M_ww", p.quadratic_damping.M_ww},
      {"damping.quadratic.N_vv", p.quadratic_damping.N_vv},
      {"lift.Y_uv", p.lift.Y_uv},
      {"lift.Z_uw", p.lift.Z_uw},
      {"lift.Y_ur", p.lift.Y_ur},
      {"lift.Z_uq", p.lift.Z_uq},
      {"lift.M_uw", p.lift.M_uw},
      {"lift.N_uv", p.lift.N_uv},
      {"lift.M_uq", p.lift.M_uq},
      {"lift.N_ur", p.lift.N_ur},
      {"fins.Y_uudr", p.fins.Y_uudr},
      {"fins.Z_uuds", p.fins.Z_uuds},
      {"fins.N_uudr", p.fins.N_uudr},
      {"fins.M_uuds", p.fins.M_uuds},
      {"fins.x_fin", p.fins.x_fin},
      {"fins.r_fin", p.fins.r_fin},
      {"fins.max_angle_deg", p.fins.max_angle},
      {"fins.max_rate_deg_s", p.fins.max_rate},
      {"thruster.max_rpm", p.thruster.max_rpm},
      {"thruster.time_constant", p.thruster.time_constant},
      {"thruster.max_thrust", p.thruster.max_thrust},
      {"thruster.K_prop", p.thruster.K_prop},
      {"hull.length", p.hull.length},
      {"hull.diameter", p.hull.diameter},
  };
  for (const auto& [key, value] : values) {
    if (!std::isfinite(value)) {
      return Problem{key, "must be a finite number, got " + num(value)};
    }
  }

  std::optional<Problem> problem;
  auto first = [&problem](std::optional<Problem> candidate) {
    if (!problem && candidate) {
      problem = std::move(candidate);
    }
  };
  first(positive("water_density", p.water_density, "kg/m^3"));
  first(positive("gravity", p.gravity, "m/s^2"));
  first(positive("mass.mass", p.mass.mass, "kg"));
  first(positive("mass.weight", p.mass.weight, "N"));
  first(positive("mass.buoyancy", p.mass.buoyancy, "N"));
  first(positive("mass.I_x", p.mass.I_x, "kg*m^2"));
  first(positive("mass.I_y", p.mass.I_y, "kg*m^2"));
  first(positive("mass.I_z", p.mass.I_z, "kg*m^2"));
  if (problem) {
    return problem;
  }
  const double mg = p.mass.mass * p.gravity;
  if (std::abs(p.mass.weight - mg) > 1e-6 * mg) {
    return Problem{"mass.weight", "is " + num(p.mass.weight) +
                                      " N but must equal mass × gravity = " + num(mg) +
                                      " N (within 1e-6 relative)"};
  }
  if (auto m = mass_matrix_problem(p)) {
    return m;
  }

  const LinearDamping& dl = p.linear_damping;
  const QuadraticDamping& dq = p.quadratic_damping;
  first(dissipative("damping.linear.X_u", dl.X_u));
  first(dissipative("damping.linear.Y_v", dl.Y_v));
  first(dissipative("damping.linear.Z_w", dl.Z_w));
  first(dissipative("damping.linear.K_p", dl.K_p));
  first(dissipative("damping.linear.M_q", dl.M_q));
  first(dissipative("damping.linear.N_r", dl.N_r));
  first(dissipative("damping.quadratic.X_uu", dq.X_uu));
  first(dissipative("damping.quadratic.Y_vv", dq.Y_vv));
  first(dissipative("damping.quadratic.Z_ww", dq.Z_ww));
  first(dissipative("damping.quadratic.K_pp", dq.K_pp));
  first(dissipative("damping.quadratic.M_qq", dq.M_qq));
  first(dissipative("damping.quadratic.N_rr", dq.N_rr));

  const FinParams& f = p.fins;
  first(fin_moment("fins.M_uuds", f.M_uuds, -f.x_fin * f.Z_uuds, "−x_fin × Z_uuds"));
  first(fin_moment("fins.N_uudr", f.N_uudr, f.x_fin * f.Y_uudr, "x_fin × Y_uudr"));
  if (!problem && f.r_fin < 0.0) {
    problem = Problem{"fins.r_fin", "must be >= 0, got " + num(f.r_fin) + " m"};
  }
  if (!problem && !(f.max_angle > 0.0 && f.max_angle < 0.5 * std::numbers::pi)) {
    problem = Problem{"fins.max_angle_deg",
                      "must be > 0 and < 90 degrees, got " + num(f.max_angle / kDegToRad)};
  }
  if (!problem && !(f.max_rate > 0.0)) {
    problem = Problem{"fins.max_rate_deg_s",
                      "must be > 0, got " + num(f.max_rate / kDegToRad) + " degrees/s"};
  }
  first(positive("thruster.max_rpm", p.thruster.max_rpm, "rpm"));
  first(positive("thruster.time_constant", p.thruster.time_constant, "s"));
  first(positive("thruster.max_thrust", p.thruster.max_thrust, "N"));
  first(positive("hull.length", p.hull.length, "m"));
  first(positive("hull.diameter", p.hull.diameter, "m"));
  return problem;
}

// ---------------------------------------------------------------------------
// Parsing: the schema, one line per key (the strict reading is model::YamlSection).

constexpr YamlSection::Keys kTopKeys = {"name",       "water_density", "gravity", "mass",
                                        "added_mass", "damping",       "lift",    "fins",
                                        "thruster",   "hull"};

VehicleParams parse_document(const YamlSection& top) {
  VehicleParams p;
  p.name = top.text("name");
  p.water_density = top.number("water_density");
  p.gravity = top.number("gravity");

  const YamlSection mass =
      top.section("mass", {"mass", "weight", "buoyancy", "r_g", "I_x", "I_y", "I_z"});
  p.mass.mass = mass.number("mass");
  p.mass.weight = mass.number("weight");
  p.mass.buoyancy = mass.number("buoyancy");
  p.mass.r_g = mass.vector3("r_g");
  p.mass.I_x = mass.number("I_x");
  p.mass.I_y = mass.number("I_y");
  p.mass.I_z = mass.number("I_z");

  const YamlSection added =
      top.section("added_mass", {"X_udot", "Y_vdot", "Z_wdot", "K_pdot", "M_qdot", "N_rdot"});
  p.added_mass.X_udot = added.number("X_udot");
  p.added_mass.Y_vdot = added.number("Y_vdot");
  p.added_mass.Z_wdot = added.number("Z_wdot");
  p.added_mass.K_pdot = added.number("K_pdot");
  p.added_mass.M_qdot = added.number("M_qdot");
  p.added_mass.N_rdot = added.number("N_rdot");

  const YamlSection damping = top.section("damping", {"linear", "quadratic"});
  const YamlSection lin = damping.section(
      "linear", {"X_u", "Y_v", "Z_w", "K_p", "M_q", "N_r", "Y_r", "Z_q", "M_w", "N_v"});
  LinearDamping& dl = p.linear_damping;
  dl.X_u = lin.number("X_u");
  dl.Y_v = lin.number("Y_v");
  dl.Z_w = lin.number("Z_w");
  dl.K_p = lin.number("K_p");
  dl.M_q = lin.number("M_q");
  dl.N_r = lin.number("N_r");
  dl.Y_r = lin.number("Y_r");
  dl.Z_q = lin.number("Z_q");
  dl.M_w = lin.number("M_w");
  dl.N_v = lin.number("N_v");
  const YamlSection quad = damping.section("quadratic", {"X_uu", "Y_vv", "Z_ww", "K_pp", "M_qq",
                                                         "N_rr", "Y_rr", "Z_qq", "M_ww", "N_vv"});
  QuadraticDamping& dq = p.quadratic_damping;
  dq.X_uu = quad.number("X_uu");
  dq.Y_vv = quad.number("Y_vv");
  dq.Z_ww = quad.number("Z_ww");
  dq.K_pp = quad.number("K_pp");
  dq.M_qq = quad.number("M_qq");
  dq.N_rr = quad.number("N_rr");
  dq.Y_rr = quad.number("Y_rr");
  dq.Z_qq = quad.number("Z_qq");
  dq.M_ww = quad.number("M_ww");
  dq.N_vv = quad.number("N_vv");

  const YamlSection lift =
      top.section("lift", {"Y_uv", "Z_uw", "Y_ur", "Z_uq", "M_uw", "N_uv", "M_uq", "N_ur"});
  p.lift.Y_uv = lift.number("Y_uv");
  p.lift.Z_uw = lift.number("Z_uw");
  p.lift.Y_ur = lift.number("Y_ur");
  p.lift.Z_uq = lift.number("Z_uq");
  p.lift.M_uw = lift.number("M_uw");
  p.lift.N_uv = lift.number("N_uv");
  p.lift.M_uq = lift.number("M_uq");
  p.lift.N_ur = lift.number("N_ur");

  const YamlSection fins = top.section("fins", {"Y_uudr", "Z_uuds", "N_uudr", "M_uuds", "x_fin",
                                                "r_fin", "max_angle_deg", "max_rate_deg_s"});
  p.fins.Y_uudr = fins.number("Y_uudr");
  p.fins.Z_uuds = fins.number("Z_uuds");
  p.fins.N_uudr = fins.number("N_uudr");
  p.fins.M_uuds = fins.number("M_uuds");
  p.fins.x_fin = fins.number("x_fin");
  p.fins.r_fin = fins.number("r_fin");
  p.fins.max_angle = fins.number("max_angle_deg") * kDegToRad;
  p.fins.max_rate = fins.number("max_rate_deg_s") * kDegToRad;

  const YamlSection thruster =
      top.section("thruster", {"max_rpm", "time_constant", "max_thrust", "K_prop"});
  p.thruster.max_rpm = thruster.number("max_rpm");
  p.thruster.time_constant = thruster.number("time_constant");
  p.thruster.max_thrust = thruster.number("max_thrust");
  p.thruster.K_prop = thruster.number("K_prop");

  const YamlSection hull = top.section("hull", {"length", "diameter"});
  p.hull.length = hull.number("length");
  p.hull.diameter = hull.number("diameter");
  return p;
}

}  // namespace

VehicleFileError::VehicleFileError(std::string file, int line, std::string key, std::string what)
    : ConfigFileError(std::move(file), line, std::move(key), std::move(what)) {}

void validate_vehicle_params(const VehicleParams& params, const std::string& source_name) {
  if (auto problem = find_problem(params)) {
    throw VehicleFileError(source_name, 0, problem->key, problem->what);
  }
}

VehicleParams parse_vehicle_yaml(std::string_view yaml, const std::string& source_name) {
  try {
    const YamlSection top = YamlSection::parse(yaml, source_name, kTopKeys);
    const VehicleParams params = parse_document(top);
    if (auto problem = find_problem(params)) {
      throw VehicleFileError(source_name, top.line_of_path(problem->key), problem->key,
                             problem->what);
    }
    return params;
  } catch (const VehicleFileError&) {
    throw;
  } catch (const ConfigFileError& e) {
    throw VehicleFileError(e.file(), e.line(), e.key(), e.problem());
  }
}

VehicleParams load_vehicle_file(const std::filesystem::path& path) {
  try {
    return parse_vehicle_yaml(read_config_file(path, "vehicle file"), path.string());
  } catch (const VehicleFileError&) {
    throw;
  } catch (const ConfigFileError& e) {
    throw VehicleFileError(e.file(), e.line(), e.key(), e.problem());
  }
}

}  // namespace lauv::model
