#include "lauv/model/analysis/vertical_trim.hpp"

#include <Eigen/LU>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace lauv::model::analysis {

ActuationInput elevator_input(double thrust, double elevator) {
  ActuationInput input;
  input.propeller_thrust = thrust;
  input.fin_angle = {0.0, 0.0, 0.0, 0.0};
  input.fin_angle[kFinStarboard] = elevator;
  input.fin_angle[kFinPort] = elevator;
  return input;
}

VehicleState vertical_state(double u, double w, double q, double theta, double depth) {
  VehicleState state;
  state.position = Vector3(0.0, 0.0, depth);
  state.attitude = quaternion_from_euler(0.0, theta, 0.0);
  state.nu << u, 0.0, w, 0.0, q, 0.0;
  return state;
}

Vector3 vertical_net_force(const HydrodynamicModel& model, double thrust, double elevator, double u,
                           double w, double q, double theta, double depth) {
  const Vector6 net = model
                          .forces(vertical_state(u, w, q, theta, depth),
                                  elevator_input(thrust, elevator), Vector3::Zero())
                          .net();
  return {net(0), net(2), net(4)};
}

namespace {

constexpr double kHalfPi = std::numbers::pi / 2.0;
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kJacobianStep = 1e-6;
constexpr double kStagnationFactor = 1e3;

struct Problem {
  const HydrodynamicModel& model;
  double thrust;
  double elevator;
  double depth;

  // x = (u, w, θ)
  Vector3 residual(const Vector3& x) const {
    return vertical_net_force(model, thrust, elevator, x(0), x(1), 0.0, x(2), depth);
  }

  Matrix3 jacobian(const Vector3& x) const {
    Matrix3 j;
    for (int i = 0; i < 3; ++i) {
      const double h = kJacobianStep * std::max(1.0, std::abs(x(i)));
      Vector3 xp = x, xm = x;
      xp(i) += h;
      xm(i) -= h;
      j.col(i) = (residual(xp) - residual(xm)) / (2.0 * h);
    }
    return j;
  }
};

bool physical(const Vector3& x) {
  return x(0) > 0.0 && std::abs(x(2)) < kHalfPi;
}

// Positive root of X_u|u| u² + X_u u + c = 0 (the surge balance at a fixed θ),
// or a small positive speed when there is none (the start is only a guess).
double surge_speed_guess(const VehicleParams& p, double thrust, double theta) {
  const double a = p.quadratic_damping.X_uu;
  const double b = p.linear_damping.X_u;
  const double c = thrust - (p.mass.weight - p.mass.buoyancy) * std::sin(theta);
  constexpr double kFallback = 0.05;
  if (a < 0.0) {
    const double disc = b * b - 4.0 * a * c;
    if (disc >= 0.0) {
      const double root = (-b - std::sqrt(disc)) / (2.0 * a);
      if (root > 0.0) {
        return root;
      }
    }
  } else if (a == 0.0 && b < 0.0 && c > 0.0) {
    return -c / b;
  }
  return kFallback;
}

struct NewtonResult {
  bool converged = false;
  Vector3 x = Vector3::Zero();
  Vector3 r = Vector3::Zero();
  int iterations = 0;
};

NewtonResult newton(const Problem& problem, Vector3 x, double tolerance, int max_iterations) {
  NewtonResult out;
  Vector3 r = problem.residual(x);
  for (int it = 0; it < max_iterations; ++it) {
    if (!r.allFinite()) {
      break;
    }
    if (r.lpNorm<Eigen::Infinity>() <= tolerance) {
      out.converged = true;
      break;
    }
    const Eigen::FullPivLU<Matrix3> lu(problem.jacobian(x));
    if (!lu.isInvertible()) {
      break;
    }
    const Vector3 dx = -lu.solve(r);
    if (!dx.allFinite()) {
      break;
    }
    // Halve the step until the residual decreases and the point stays physical.
    const double norm = r.norm();
    bool accepted = false;
    double alpha = 1.0;
    for (int halving = 0; halving < 50; ++halving, alpha *= 0.5) {
      const Vector3 trial = x + alpha * dx;
      if (!physical(trial)) {
        continue;
      }
      const Vector3 rt = problem.residual(trial);
      if (rt.allFinite() && rt.norm() < (1.0 - 1e-4 * alpha) * norm) {
        x = trial;
        r = rt;
        accepted = true;
        break;
      }
    }
    out.iterations = it + 1;
    if (!accepted) {
      break;  // stagnated (at the rounding floor, or far from any solution)
    }
  }
  // No step reduces the residual any more: accept it if it is at the rounding
  // floor of the force evaluation.
  if (!out.converged && r.allFinite() &&
      r.lpNorm<Eigen::Infinity>() <= kStagnationFactor * tolerance) {
    out.converged = true;
  }
  out.x = x;
  out.r = r;
  return out;
}

}  // namespace

VerticalTrim solve_vertical_trim(const HydrodynamicModel& model, double thrust, double elevator,
                                 const VerticalTrimOptions& options) {
  if (!std::isfinite(thrust) || !std::isfinite(elevator)) {
    throw std::invalid_argument("solve_vertical_trim: thrust and elevator angle must be finite");
  }
  if (!std::isfinite(options.depth) || model.submerged_fraction(options.depth) != 1.0) {
    throw std::invalid_argument("solve_vertical_trim: the hull is not fully submerged at depth " +
                                std::to_string(options.depth) + " m");
  }
  if (!(options.tolerance > 0.0) || options.max_iterations < 1) {
    throw std::invalid_argument("solve_vertical_trim: tolerance and iterations must be positive");
  }

  VerticalTrim out;
  out.thrust = thrust;
  out.elevator = elevator;
  out.depth = options.depth;

  const double limit = model.params().fins.max_angle;
  if (options.respect_fin_limit && std::abs(elevator) > limit) {
    std::ostringstream why;
    why << "|ds| = " << std::abs(elevator) << " rad exceeds the fin saturation of " << limit
        << " rad";
    out.reason = why.str();
    return out;
  }

  const Problem problem{model, thrust, elevator, options.depth};
  const double tolerance = options.tolerance * std::max(1.0, std::abs(thrust));
  constexpr std::array<double, 13> kStartPitchDeg = {0,   -15, 15,  -30, 30,  -45, 45,
                                                     -60, 60,  -75, 75,  -85, 85};
  NewtonResult closest;
  double closest_norm = std::numeric_limits<double>::infinity();
  for (double theta0_deg : kStartPitchDeg) {
    const double theta0 = theta0_deg * kDeg;
    const Vector3 x0(surge_speed_guess(model.params(), thrust, theta0), 0.0, theta0);
    const NewtonResult result = newton(problem, x0, tolerance, options.max_iterations);
    if (result.converged && physical(result.x)) {
      out.found = true;
      out.u = result.x(0);
      out.w = result.x(1);
      out.theta = result.x(2);
      out.depth_rate = -out.u * std::sin(out.theta) + out.w * std::cos(out.theta);
      out.residual = result.r;
      out.iterations = result.iterations;
      return out;
    }
    const double norm = result.r.allFinite() ? result.r.lpNorm<Eigen::Infinity>()
                                             : std::numeric_limits<double>::infinity();
    if (norm < closest_norm) {
      closest_norm = norm;
      closest = result;
    }
  }
  std::ostringstream why;
  why << "no equilibrium with u > 0 and |theta| < 90 deg: Newton did not converge from any of "
      << kStartPitchDeg.size() << " starting points (smallest residual " << closest_norm
      << " at u = " << closest.x(0) << " m/s, w = " << closest.x(1)
      << " m/s, theta = " << closest.x(2) / kDeg << " deg)";
  out.reason = why.str();
  return out;
}

}  // namespace lauv::model::analysis
