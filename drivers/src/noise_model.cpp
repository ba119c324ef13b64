#include "lauv/drivers/noise_model.hpp"

#include <cmath>

namespace lauv::drivers {

NoiseChannel::NoiseChannel(const NoiseProfile& profile, double sample_interval_s,
                           model::RandomStream& init)
    : profile_(profile),
      walk_step_(profile.bias_walk_sigma * std::sqrt(sample_interval_s)),
      bias_(profile.bias + profile.bias_sigma * init.normal()) {}

double NoiseChannel::apply(double x, model::RandomStream& random) noexcept {
  bias_ += walk_step_ * random.normal();
  const double white = profile_.white_sigma * random.normal();
  return quantise((1.0 + profile_.scale_factor) * x + bias_ + white, profile_.quantisation);
}

double quantise(double x, double step) noexcept {
  return step > 0.0 ? step * std::round(x / step) : x;
}

}  // namespace lauv::drivers
