#include "lauv/model/analysis/vertical_linearisation.hpp"

#include <cmath>
#include <stdexcept>

namespace lauv::model::analysis {

Vector4 vertical_state_derivative(const HydrodynamicModel& model, double thrust, double elevator,
                                  const Vector4& x, double depth) {
  const Vector6 nudot = model.acceleration(vertical_state(x(0), x(1), x(2), x(3), depth),
                                           elevator_input(thrust, elevator));
  // θ̇ = q cos φ − r sin φ = q in the vertical plane.
  return {nudot(0), nudot(2), nudot(4), x(2)};
}

VerticalLinearModel linearise_vertical(const HydrodynamicModel& model, const VerticalTrim& trim,
                                       double step) {
  if (!trim.found) {
    throw std::invalid_argument("linearise_vertical: no equilibrium to linearise about");
  }
  if (!(step > 0.0) || !std::isfinite(step)) {
    throw std::invalid_argument("linearise_vertical: step must be positive");
  }
  VerticalLinearModel out;
  out.trim = trim;
  const Vector4 x0(trim.u, trim.w, 0.0, trim.theta);
  auto f = [&](const Vector4& x, double elevator) {
    return vertical_state_derivative(model, trim.thrust, elevator, x, trim.depth);
  };
  // Central difference D(h), then 2·D(h/2) − D(h): the x|x| damping terms have a
  // kink in their second derivative at q = 0 (the equilibrium), which makes D(h)
  // off by exactly c·h; the combination cancels that and keeps smooth terms O(h²).
  auto derivative = [](const auto& g, double h) {
    const auto central = [&](double k) { return ((g(k) - g(-k)) / (2.0 * k)).eval(); };
    return (2.0 * central(0.5 * h) - central(h)).eval();
  };
  for (int i = 0; i < 4; ++i) {
    const double h = step * std::max(1.0, std::abs(x0(i)));
    out.a.col(i) = derivative(
        [&](double dx) {
          Vector4 x = x0;
          x(i) += dx;
          return f(x, trim.elevator);
        },
        h);
  }
  const double h = step * std::max(1.0, std::abs(trim.elevator));
  out.b = derivative([&](double d) { return f(x0, trim.elevator + d); }, h);
  return out;
}

}  // namespace lauv::model::analysis
