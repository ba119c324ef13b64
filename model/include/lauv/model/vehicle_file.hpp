// The vehicle file: a YAML document holding every VehicleParams field
// (config/vehicles/lauv.yaml is the LAUV). Its keys are declared once, below,
// with their units, ranges and physical rules (config_field.hpp); the file's
// structure is that declaration. Loading is all-or-nothing: an unknown key, a
// missing key, a wrong type, a non-finite or physically impossible value is
// a VehicleFileError naming the file, the line and the key.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

#include "lauv/model/config_field.hpp"
#include "lauv/model/vehicle_params.hpp"
#include "lauv/model/yaml_reader.hpp"

namespace lauv::model {

/// A bad vehicle file: a ConfigFileError ("file:line: key: problem") of its own
/// type, so callers can tell a vehicle file from the file that named it.
class VehicleFileError : public ConfigFileError {
 public:
  VehicleFileError(std::string file, int line, std::string key, std::string what);
};

/// Reads and validates a vehicle file. Throws VehicleFileError.
VehicleParams load_vehicle_file(const std::filesystem::path& path);

/// Parses and validates vehicle YAML held in memory; `source_name` is used as
/// the file name in errors. Throws VehicleFileError.
VehicleParams parse_vehicle_yaml(std::string_view yaml, const std::string& source_name);

/// Checks a parameter set already in memory (the loader calls this; so can
/// code that edits parameters, e.g. an analysis overriding z_G). Throws
/// VehicleFileError with line 0 and the offending key (the file's dotted key).
/// The checks are the declaration's below: every number finite; the ranges;
/// W = m·g; M = M_RB + M_A and the rigid body's inertia about the CG positive
/// definite; M_uuδs = −x_fin·Z_uuδs and N_uuδr = x_fin·Y_uuδr; and the
/// ranges of a vehicle of the LAUV's kind that the model and ODE can
/// integrate (vehicle_rules below). `context` holds the step the linear
/// damping is checked against.
void validate_vehicle_params(const VehicleParams& params, const std::string& source_name,
                             const ValidationContext& context = {});

/// As a nested file of another configuration (the daemon's vehicles).
VehicleParams read_vehicle_file(const std::filesystem::path& path, ConfigOrigin& origin);
void validate_vehicle_file(const VehicleParams& params, const ConfigOrigin& origin,
                           const ValidationContext& context);
inline constexpr NestedFile<VehicleParams> kVehicleFile{read_vehicle_file, validate_vehicle_file};

/// The physical rules of the declaration: "" when the rule holds, else why not.
namespace vehicle_rules {
std::string weight(const VehicleParams& p);
std::string mass_diagonal(const VehicleParams& p, int i);  // M(i,i) of M_RB + M_A > 0
std::string mass_matrix(const VehicleParams& p);           // M positive definite
std::string inertia_at_cg(const VehicleParams& p);         // what ODE integrates
std::string fin_moment(double moment, double expected, const char* formula);
// What a vehicle of the LAUV's kind can be, and what the fixed step can follow.
std::string within(double v, double lo, double hi, const char* unit, const char* why);
std::string buoyancy_ratio(const VehicleParams& p);           // B/W in [0.5, 2]
std::string inertia(const VehicleParams& p, double value);    // in [1e-6, 1]·m·L²
std::string cg_offset(const VehicleParams& p);                // |r_g| <= L/2
std::string added_mass_scale(const VehicleParams& p, int i);  // |added| <= 10 × rigid
std::string linear_damping_step(const VehicleParams& p, int i,
                                const ValidationContext& c);  // |d|·h < M(i,i)
}  // namespace vehicle_rules

// ---------------------------------------------------------------------------
// The declaration. Coefficients are force coefficients in SNAME notation
// (shared/spec/lauv-model.md §2): every key is required, nothing defaults.

inline constexpr const char* kInjectsEnergy =
    "diagonal damping must dissipate: a positive coefficient would inject energy (force = "
    "coefficient × velocity, SNAME sign convention)";

template <class A>
void serialize(A& a, MassProperties& m) {
  a.field("mass", m.mass, {.unit = "kg", .range = above(0), .required = true, .doc = "m"});
  a.field("weight", m.weight, {.unit = "N", .range = above(0), .required = true, .doc = "W = m g"});
  a.field("buoyancy", m.buoyancy,
          {.unit = "N", .range = above(0), .required = true, .doc = "B, fully submerged"});
  a.field("r_g", m.r_g,
          {.unit = "m", .required = true, .doc = "CG relative to the CB, body frame: (0, 0, z_G)"});
  a.field("I_x", m.I_x,
          {.unit = "kg·m²", .range = above(0), .required = true, .doc = "rotational entry of M"});
  a.field("I_y", m.I_y, {.unit = "kg·m²", .range = above(0), .required = true});
  a.field("I_z", m.I_z, {.unit = "kg·m²", .range = above(0), .required = true});
}

template <class A>
void serialize(A& a, AddedMass& m) {
  a.field("X_udot", m.X_udot,
          {.unit = "kg", .required = true, .doc = "negative in SNAME notation"});
  a.field("Y_vdot", m.Y_vdot, {.unit = "kg", .required = true});
  a.field("Z_wdot", m.Z_wdot, {.unit = "kg", .required = true});
  a.field("K_pdot", m.K_pdot, {.unit = "kg·m²", .required = true});
  a.field("M_qdot", m.M_qdot, {.unit = "kg·m²", .required = true});
  a.field("N_rdot", m.N_rdot, {.unit = "kg·m²", .required = true});
}

template <class A>
void serialize(A& a, LinearDamping& d) {
  const Field diagonal{.range = at_most(0), .required = true, .why = kInjectsEnergy};
  auto diag = [&](const char* key, double& v, const char* unit) {
    Field f = diagonal;
    f.unit = unit;
    a.field(key, v, f);
  };
  diag("X_u", d.X_u, "kg/s");
  diag("Y_v", d.Y_v, "kg/s");
  diag("Z_w", d.Z_w, "kg/s");
  diag("K_p", d.K_p, "kg·m²/s");
  diag("M_q", d.M_q, "kg·m²/s");
  diag("N_r", d.N_r, "kg·m²/s");
  a.field("Y_r", d.Y_r, {.unit = "kg·m/s", .required = true, .doc = "cross terms: either sign"});
  a.field("Z_q", d.Z_q, {.unit = "kg·m/s", .required = true});
  a.field("M_w", d.M_w, {.unit = "kg·m/s", .required = true});
  a.field("N_v", d.N_v, {.unit = "kg·m/s", .required = true});
}

template <class A>
void serialize(A& a, QuadraticDamping& d) {
  const Field diagonal{.range = at_most(0), .required = true, .why = kInjectsEnergy};
  auto diag = [&](const char* key, double& v, const char* unit) {
    Field f = diagonal;
    f.unit = unit;
    a.field(key, v, f);
  };
  diag("X_uu", d.X_uu, "kg/m");
  diag("Y_vv", d.Y_vv, "kg/m");
  diag("Z_ww", d.Z_ww, "kg/m");
  diag("K_pp", d.K_pp, "kg·m²");
  diag("M_qq", d.M_qq, "kg·m²");
  diag("N_rr", d.N_rr, "kg·m²");
  a.field("Y_rr", d.Y_rr, {.unit = "kg·m", .required = true, .doc = "cross terms: either sign"});
  a.field("Z_qq", d.Z_qq, {.unit = "kg·m", .required = true});
  a.field("M_ww", d.M_ww, {.unit = "kg", .required = true});
  a.field("N_vv", d.N_vv, {.unit = "kg", .required = true});
}

template <class A>
void serialize(A& a, LiftCoefficients& l) {
  a.field("Y_uv", l.Y_uv, {.unit = "kg/m", .required = true, .doc = "body + fin lift"});
  a.field("Z_uw", l.Z_uw, {.unit = "kg/m", .required = true});
  a.field("Y_ur", l.Y_ur, {.unit = "kg", .required = true, .doc = "fin lift due to rotation"});
  a.field("Z_uq", l.Z_uq, {.unit = "kg", .required = true});
  a.field("M_uw", l.M_uw, {.unit = "kg", .required = true, .doc = "lift moment"});
  a.field("N_uv", l.N_uv, {.unit = "kg", .required = true});
  a.field("M_uq", l.M_uq, {.unit = "kg·m", .required = true, .doc = "lift moment due to rotation"});
  a.field("N_ur", l.N_ur, {.unit = "kg·m", .required = true});
}

template <class A>
void serialize(A& a, FinParams& f) {
  a.field("Y_uudr", f.Y_uudr,
          {.unit = "kg/(m·rad)", .required = true, .doc = "Y_uuδr, fin pair actuation force"});
  a.field("Z_uuds", f.Z_uuds, {.unit = "kg/(m·rad)", .required = true, .doc = "Z_uuδs"});
  a.field("N_uudr", f.N_uudr,
          {.unit = "kg/rad", .required = true, .doc = "N_uuδr, must equal x_fin·Y_uudr"});
  a.field("M_uuds", f.M_uuds,
          {.unit = "kg/rad", .required = true, .doc = "must equal −x_fin·Z_uuds"});
  a.field("x_fin", f.x_fin,
          {.unit = "m", .required = true, .doc = "fin centre of pressure along x from the CB"});
  a.field(
      "r_fin", f.r_fin,
      {.unit = "m", .range = at_least(0), .required = true, .doc = "radial distance of each fin"});
  a.field("max_angle_deg", f.max_angle,
          {.unit = "deg",
           .range = {0, 90, true, true},
           .scale = kDegree,
           .required = true,
           .doc = "servo saturation, ±"});
  a.field("max_rate_deg_s", f.max_rate,
          {.unit = "deg/s",
           .range = above(0),
           .scale = kDegree,
           .required = true,
           .doc = "servo rate limit"});
  a.rule("M_uuds", [&](const auto&) {
    return vehicle_rules::fin_moment(f.M_uuds, -f.x_fin * f.Z_uuds, "−x_fin × Z_uuds");
  });
  a.rule("N_uudr", [&](const auto&) {
    return vehicle_rules::fin_moment(f.N_uudr, f.x_fin * f.Y_uudr, "x_fin × Y_uudr");
  });
}

template <class A>
void serialize(A& a, ThrusterParams& t) {
  a.field("max_rpm", t.max_rpm,
          {.unit = "rpm", .range = above(0), .required = true, .doc = "n_max, at command 1"});
  a.field("time_constant", t.time_constant,
          {.unit = "s", .range = above(0), .required = true, .doc = "first-order rpm lag"});
  a.field("max_thrust", t.max_thrust,
          {.unit = "N", .range = above(0), .required = true, .doc = "T_max, at n_max"});
  a.field("K_prop", t.K_prop,
          {.unit = "m", .required = true, .doc = "induced roll moment per newton of thrust"});
}

template <class A>
void serialize(A& a, HullGeometry& h) {
  a.field("length", h.length, {.unit = "m", .range = above(0), .required = true, .doc = "L"});
  a.field("diameter", h.diameter, {.unit = "m", .range = above(0), .required = true, .doc = "d"});
}

template <class A>
void serialize(A& a, VehicleParams& p) {
  a.field("name", p.name, {.required = true, .doc = "e.g. LAUV"});
  a.rule("name", [&](const auto&) { return p.name.empty() ? "must not be empty" : ""; });
  a.field("water_density", p.water_density,
          {.unit = "kg/m³", .range = above(0), .required = true, .doc = "ρ"});
  a.field("gravity", p.gravity, {.unit = "m/s²", .range = above(0), .required = true, .doc = "g"});
  a.rule("water_density", [&](const auto&) {
    return vehicle_rules::within(p.water_density, 900, 1100, "kg/m³",
                                 "fresh water is 1000, sea water 1020 to 1030");
  });
  a.rule("gravity", [&](const auto&) {
    return vehicle_rules::within(p.gravity, 9.7, 9.9, "m/s²",
                                 "at the Earth's surface it is 9.78 (equator) to 9.83 (poles)");
  });
  a.section("mass", p.mass, {.required = true});
  a.rule("mass.mass", [&](const auto&) {
    return vehicle_rules::within(p.mass.mass, 0.1, 1e4, "kg",
                                 "from a hand-sized glider to a large work-class AUV");
  });
  a.rule("mass.weight", [&](const auto&) { return vehicle_rules::weight(p); });
  a.rule("mass.buoyancy", [&](const auto&) { return vehicle_rules::buoyancy_ratio(p); });
  a.section("added_mass", p.added_mass, {.required = true});
  const char* diagonal[] = {"added_mass.X_udot", "added_mass.Y_vdot", "added_mass.Z_wdot",
                            "added_mass.K_pdot", "added_mass.M_qdot", "added_mass.N_rdot"};
  for (int i = 0; i < 6; ++i) {
    a.rule(diagonal[i], [&p, i](const auto&) { return vehicle_rules::added_mass_scale(p, i); });
    a.rule(diagonal[i], [&p, i](const auto&) { return vehicle_rules::mass_diagonal(p, i); });
  }
  a.rule("mass.r_g", [&](const auto&) { return vehicle_rules::mass_matrix(p); });
  a.rule("mass.r_g", [&](const auto&) { return vehicle_rules::inertia_at_cg(p); });
  a.group("damping",
          [&](auto& d) {
            d.section("linear", p.linear_damping, {.required = true});
            d.section("quadratic", p.quadratic_damping, {.required = true});
          },
          {.required = true});
  const char* linear[] = {"damping.linear.X_u", "damping.linear.Y_v", "damping.linear.Z_w",
                          "damping.linear.K_p", "damping.linear.M_q", "damping.linear.N_r"};
  for (int i = 0; i < 6; ++i) {
    a.rule(linear[i],
           [&p, i](const auto& c) { return vehicle_rules::linear_damping_step(p, i, c); });
  }
  a.section("lift", p.lift, {.required = true});
  a.section("fins", p.fins, {.required = true});
  a.rule("fins.max_rate_deg_s", [&](const auto&) {
    return vehicle_rules::within(p.fins.max_rate / kDegree, 0, 1e4, "deg/s", "a servo's rate");
  });
  a.section("thruster", p.thruster, {.required = true});
  a.rule("thruster.max_rpm", [&](const auto&) {
    return vehicle_rules::within(p.thruster.max_rpm, 0, 1e5, "rpm", "a propeller's speed");
  });
  a.rule("thruster.max_thrust", [&](const auto&) {
    return vehicle_rules::within(p.thruster.max_thrust, 0, 10 * p.mass.weight, "N",
                                 "at most ten times the vehicle's weight");
  });
  a.rule("thruster.time_constant", [&](const auto&) {
    return vehicle_rules::within(p.thruster.time_constant, 0, 100, "s", "a motor's rpm lag");
  });
  a.section("hull", p.hull, {.required = true});
  // The rules that scale with the hull, once its own numbers are known good.
  a.rule("hull.length", [&](const auto&) {
    return vehicle_rules::within(p.hull.length, 0.1, 30, "m", "a torpedo-shaped AUV");
  });
  a.rule("hull.diameter", [&](const auto&) {
    return vehicle_rules::within(p.hull.diameter, 0.01, p.hull.length, "m",
                                 "at least 1 cm and no wider than the hull is long");
  });
  a.rule("mass.I_x", [&](const auto&) { return vehicle_rules::inertia(p, p.mass.I_x); });
  a.rule("mass.I_y", [&](const auto&) { return vehicle_rules::inertia(p, p.mass.I_y); });
  a.rule("mass.I_z", [&](const auto&) { return vehicle_rules::inertia(p, p.mass.I_z); });
  a.rule("mass.r_g", [&](const auto&) { return vehicle_rules::cg_offset(p); });
  a.rule("fins.x_fin", [&](const auto&) {
    return vehicle_rules::within(p.fins.x_fin, -p.hull.length, p.hull.length, "m",
                                 "the fins are on the hull, within ±L of the CB");
  });
  a.rule("fins.r_fin", [&](const auto&) {
    return vehicle_rules::within(p.fins.r_fin, 0, p.hull.length, "m", "within L of the axis");
  });
  a.rule("thruster.K_prop", [&](const auto&) {
    return vehicle_rules::within(p.thruster.K_prop, -p.hull.diameter, p.hull.diameter, "m",
                                 "the propeller's torque per newton of thrust, Q/T = D·K_Q/K_T, "
                                 "is a fraction of its diameter, no larger than the hull's");
  });
}

}  // namespace lauv::model
