// Vertical-plane equilibrium of the vehicle (paper §III, shared/spec/lauv-model.md §4).
//
// With v = p = r = q = 0 and φ = 0, the surge, heave and pitch rows of the full
// model's net force (HydrodynamicModel::forces(...).net(): components X, Z, M)
// are set to zero and solved for (u, w, θ) at a given propeller thrust X_prop
// and a common elevator angle δs on the horizontal fins 1 and 3 (spec §2.5).
// The CB is held deep enough that buoyancy is full; there is no current. With
// q = 0 these three rows are exactly the three equations of spec §4 (the Munk
// moment −(Z_ẇ − X_u̇) u w comes from C_A).
//
// Method: damped Newton on the residual r(u, w, θ) with a central-difference
// Jacobian (step 1e-6·max(1, |x_i|)), step halving until ‖r‖ decreases and the
// iterate stays physical (u > 0, |θ| < 90°). Converged when ‖r‖∞ ≤
// tolerance·max(1, |X_prop|), or, if no step reduces ‖r‖ any more, when it is
// within 1000 times that (the rounding floor of the force sum). Starting points, in order: θ0 = 0,
// ±15°, ±30°, ±45°, ±60°, ±75°, ±85°, each with w0 = 0 and u0 from the surge balance at θ0; the
// first that converges is returned. If none does, there is no equilibrium with u > 0 and |θ| < 90°,
// and the result says so instead of giving a number. The induced roll moment K_prop·X_prop is out
// of the vertical plane and is ignored, as in the paper.
#pragma once

#include <string>

#include "lauv/model/hydrodynamics.hpp"

namespace lauv::model::analysis {

struct VerticalTrimOptions {
  double depth = 50.0;            // CB depth of the evaluation, m; must be fully submerged
  double tolerance = 1e-12;       // on ‖r‖∞, relative to max(1, |X_prop|), N and N·m
  int max_iterations = 100;       // Newton iterations per starting point
  bool respect_fin_limit = true;  // |δs| beyond the servo saturation has no equilibrium
};

struct VerticalTrim {
  bool found = false;
  std::string reason;                  // why there is no equilibrium (empty when found)
  double thrust = 0.0;                 // X_prop, N
  double elevator = 0.0;               // δs, rad
  double depth = 0.0;                  // depth used for the evaluation, m
  double u = 0.0;                      // m/s
  double w = 0.0;                      // m/s
  double theta = 0.0;                  // rad, + nose up
  double depth_rate = 0.0;             // ż = −u sin θ + w cos θ, m/s (+ diving)
  Vector3 residual = Vector3::Zero();  // (X, Z, M) at the solution
  int iterations = 0;                  // Newton iterations of the successful start
};

/// The actuation of the vertical-plane study: thrust X_prop and δ1 = δ3 = δs.
ActuationInput elevator_input(double thrust, double elevator);

/// The vehicle at (u, w, q, θ) in the vertical plane (v = p = r = 0, φ = ψ = 0) at `depth`.
VehicleState vertical_state(double u, double w, double q, double theta, double depth);

/// The surge, heave and pitch net force (X, Z, M) of the full model, no current.
Vector3 vertical_net_force(const HydrodynamicModel& model, double thrust, double elevator, double u,
                           double w, double q, double theta, double depth);

/// Solves the equilibrium. Throws std::invalid_argument for non-finite thrust or
/// δs, or a depth at which the hull is not fully submerged.
VerticalTrim solve_vertical_trim(const HydrodynamicModel& model, double thrust, double elevator,
                                 const VerticalTrimOptions& options = {});

}  // namespace lauv::model::analysis
