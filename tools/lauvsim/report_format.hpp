// How the subcommands print numbers, poles, equilibria and polynomials, in
// JSON (nlohmann) and as human-readable text, so every command reads the same.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "lauv/model/analysis/characteristic_polynomial.hpp"
#include "lauv/model/analysis/poles.hpp"
#include "lauv/model/analysis/vertical_trim.hpp"

namespace lauv::tools {

/// [[re, im], ...] in the given (sorted) order.
nlohmann::json poles_json(const model::analysis::Poles& poles);

/// "-2.1, -0.45±0.31j, 0.12": conjugate pairs merged, 4 significant digits.
std::string poles_text(const model::analysis::Poles& poles);

/// A number with `digits` significant digits (%g style).
std::string number_text(double value, int digits = 4);

/// "s^4 + 10 s^3 - 3.5 s^2 + ..." (coefficients with 6 significant digits).
std::string polynomial_text(const model::analysis::Polynomial& p);

/// The equilibrium's u, w, theta_deg, zdot (JSON) and its one-line text form.
nlohmann::json equilibrium_json(const model::analysis::VerticalTrim& trim);
std::string equilibrium_text(const model::analysis::VerticalTrim& trim);

double degrees(double radians);

}  // namespace lauv::tools
