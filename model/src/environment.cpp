#include "lauv/model/environment.hpp"

#include <cmath>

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

}  // namespace lauv::model
