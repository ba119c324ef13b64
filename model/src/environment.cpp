#include "lauv/model/environment.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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

std::string water_column_problem(const WaterColumnParams& w, std::size_t i) {
  if (i == 0 || i >= w.points.size() || w.points[i].depth > w.points[i - 1].depth)
    return "";
  return "the points must be in increasing depth: " + std::to_string(w.points[i].depth) +
         " m follows " + std::to_string(w.points[i - 1].depth) + " m";
}

}  // namespace lauv::model
