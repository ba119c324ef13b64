#include "lauv/model/environment.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace lauv::model {

OceanCurrent::OceanCurrent(const CurrentParams& params, std::uint64_t seed)
    : params_(params), random_(seed) {}

void OceanCurrent::step(double dt) {
  if (params_.sigma <= 0.0)
    return;
  const double phi = std::exp(-dt / params_.time_constant);
  const double drive = params_.sigma * std::sqrt(-std::expm1(-2.0 * dt / params_.time_constant));
  for (int i = 0; i < 3; ++i)
    variation_(i) = phi * variation_(i) + drive * random_.normal();
}

Environment::Environment(const EnvironmentParams& params, std::uint64_t seed)
    : params_(params), current_(params.current, seed) {}

WaterPoint Environment::water_at(double depth) const noexcept {
  const std::vector<WaterPoint>& p = params_.water_column.points;
  if (p.empty())
    return {depth, 0.0, 0.0};
  if (!(depth > p.front().depth))  // NaN too: the surface value
    return {depth, p.front().temperature, p.front().salinity};
  for (std::size_t i = 1; i < p.size(); ++i) {
    if (depth <= p[i].depth) {
      const double f = (depth - p[i - 1].depth) / (p[i].depth - p[i - 1].depth);
      return {depth, p[i - 1].temperature + f * (p[i].temperature - p[i - 1].temperature),
              p[i - 1].salinity + f * (p[i].salinity - p[i - 1].salinity)};
    }
  }
  return {depth, p.back().temperature, p.back().salinity};
}

double Environment::echo_range(const Vector3& o, const Vector3& d) const noexcept {
  double best = std::numeric_limits<double>::infinity();
  if (has_seabed()) {
    // f(p) = seabed depth under p − p.z: positive in the water, 0 on the seabed.
    const double f0 = altitude(o);
    const double closing =
        d.z() - params_.seabed_slope[0] * d.x() - params_.seabed_slope[1] * d.y();
    if (!(f0 > 0.0))
      return 0.0;
    if (closing > 0.0)
      best = f0 / closing;
  }
  for (const Obstacle& ob : params_.obstacles) {
    // |o + t d − c|² = r²: t² + 2 b t + q = 0 with b = d·(o − c), q = |o − c|² − r².
    const Vector3 oc = o - ob.center_ned;
    const double b = d.dot(oc);
    const double q = oc.squaredNorm() - ob.radius * ob.radius;
    if (q <= 0.0)
      return 0.0;
    const double disc = b * b - q;
    if (b < 0.0 && disc >= 0.0)
      best = std::min(best, -b - std::sqrt(disc));
  }
  return best;
}

double Environment::echo_range_in_cone(const Vector3& o, const Vector3& axis,
                                       double half_angle) const noexcept {
  constexpr double kQuarterTurn = std::numbers::pi / 2.0;
  // The ray of the cone nearest in angle to direction `u` (unit) is at
  // max(0, angle(axis, u) − half_angle) from it.
  auto nearest_angle = [&](const Vector3& u) {
    return std::max(0.0, std::acos(std::clamp(axis.dot(u), -1.0, 1.0)) - half_angle);
  };
  double best = std::numeric_limits<double>::infinity();
  if (has_seabed()) {
    const double f0 = altitude(o);
    if (!(f0 > 0.0))
      return 0.0;
    // f = seabed depth − z has the gradient g = (s_n, s_e, −1): a ray at β
    // from −g/|g| closes on the seabed at |g| cos β per metre.
    const Vector3 g(params_.seabed_slope[0], params_.seabed_slope[1], -1.0);
    const double beta = nearest_angle(-g / g.norm());
    if (beta < kQuarterTurn)
      best = f0 / (g.norm() * std::cos(beta));
  }
  for (const Obstacle& ob : params_.obstacles) {
    const Vector3 oc = ob.center_ned - o;
    const double d = oc.norm();
    if (!(d > ob.radius))
      return 0.0;
    const double psi = nearest_angle(oc / d);
    const double miss = d * std::sin(psi);  // how far that ray passes from the centre
    if (psi < kQuarterTurn && miss <= ob.radius)
      best = std::min(best, d * std::cos(psi) - std::sqrt(ob.radius * ob.radius - miss * miss));
  }
  return best;
}

std::string water_column_problem(const WaterColumnParams& w, std::size_t i) {
  if (i == 0 || i >= w.points.size() || w.points[i].depth > w.points[i - 1].depth)
    return "";
  return "the points must be in increasing depth: " + std::to_string(w.points[i].depth) +
         " m follows " + std::to_string(w.points[i - 1].depth) + " m";
}

}  // namespace lauv::model
