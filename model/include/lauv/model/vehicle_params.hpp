// Every parameter of one vehicle (shared/spec/lauv-model.md §2, §3), in SI
// units. Hydrodynamic coefficients are force coefficients in Fossen's SNAME
// notation: the force they produce is coefficient × state (X_u = -2.4 means a
// surge force of -2.4·u). The vehicle file (vehicle_file.hpp) fills this in.
#pragma once

#include <string>

#include "lauv/model/types.hpp"

namespace lauv::model {

struct MassProperties {
  double mass = 0.0;              // m, kg
  double weight = 0.0;            // W, N
  double buoyancy = 0.0;          // B, N (fully submerged)
  Vector3 r_g = Vector3::Zero();  // CG relative to the CB, body frame, m (spec: (0, 0, z_G))
  double I_x = 0.0, I_y = 0.0, I_z = 0.0;  // rotational entries of M, kg·m²
};

struct AddedMass {  // kg, kg·m² (signs as in SNAME: negative)
  double X_udot = 0.0, Y_vdot = 0.0, Z_wdot = 0.0;
  double K_pdot = 0.0, M_qdot = 0.0, N_rdot = 0.0;
};

struct LinearDamping {                                // spec §2 table, "linear damping" rows
  double X_u = 0.0, Y_v = 0.0, Z_w = 0.0;             // kg/s
  double K_p = 0.0, M_q = 0.0, N_r = 0.0;             // kg·m²/s
  double Y_r = 0.0, Z_q = 0.0, M_w = 0.0, N_v = 0.0;  // kg·m/s
};

struct QuadraticDamping {  // spec §2 table, "quadratic damping" rows; X_uu is X_u|u|
  double X_uu = 0.0, Y_vv = 0.0, Z_ww = 0.0;              // kg/m
  double K_pp = 0.0, M_qq = 0.0, N_rr = 0.0;              // kg·m²
  double Y_rr = 0.0, Z_qq = 0.0, M_ww = 0.0, N_vv = 0.0;  // kg·m, kg
};

struct LiftCoefficients {         // body + fin lift (spec §2 table)
  double Y_uv = 0.0, Z_uw = 0.0;  // kg/m
  double Y_ur = 0.0, Z_uq = 0.0;  // kg
  double M_uw = 0.0, N_uv = 0.0;  // kg
  double M_uq = 0.0, N_ur = 0.0;  // kg·m
};

struct FinParams {
  double Y_uudr = 0.0;     // Y_uuδr, fin pair actuation force, kg/(m·rad)
  double Z_uuds = 0.0;     // Z_uuδs
  double N_uudr = 0.0;     // N_uuδr, fin pair actuation moment, kg/rad (= x_fin · Y_uuδr)
  double M_uuds = 0.0;     // M_uuδs (= −x_fin · Z_uuδs)
  double x_fin = 0.0;      // fin centre of pressure along x from the CB, m
  double r_fin = 0.0;      // radial distance of each fin's centre of pressure, m
  double max_angle = 0.0;  // servo saturation, rad (±)
  double max_rate = 0.0;   // servo rate limit, rad/s
};

struct ThrusterParams {
  double max_rpm = 0.0;        // n_max, rpm at command 1
  double time_constant = 0.0;  // first-order rpm lag, s
  double max_thrust = 0.0;     // T_max, N at n_max
  double K_prop = 0.0;         // induced roll moment per newton of thrust, m
};

struct HullGeometry {
  double length = 0.0;    // L, m
  double diameter = 0.0;  // d, m
};

struct VehicleParams {
  std::string name;            // e.g. "LAUV"
  double water_density = 0.0;  // ρ, kg/m³
  double gravity = 0.0;        // g, m/s² (W = m·g)
  MassProperties mass;
  AddedMass added_mass;
  LinearDamping linear_damping;
  QuadraticDamping quadratic_damping;
  LiftCoefficients lift;
  FinParams fins;
  ThrusterParams thruster;
  HullGeometry hull;
};

}  // namespace lauv::model
