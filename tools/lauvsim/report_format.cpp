#include "report_format.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>

namespace lauv::tools {

double degrees(double radians) {
  return radians * 180.0 / std::numbers::pi;
}

std::string number_text(double value, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, value == 0.0 ? 0.0 : value);  // no "-0"
  return buffer;
}

nlohmann::json poles_json(const model::analysis::Poles& poles) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& p : poles) {
    out.push_back({p.real(), p.imag()});
  }
  return out;
}

std::string poles_text(const model::analysis::Poles& poles) {
  std::string out;
  for (std::size_t i = 0; i < poles.size(); ++i) {
    if (!out.empty()) {
      out += ", ";
    }
    const auto& p = poles[i];
    if (p.imag() != 0.0 && i + 1 < poles.size() && poles[i + 1] == std::conj(p)) {
      out += number_text(p.real()) + "±" + number_text(std::abs(p.imag())) + "j";
      ++i;
    } else if (p.imag() != 0.0) {
      out += number_text(p.real()) + (p.imag() < 0 ? "-" : "+") + number_text(std::abs(p.imag())) +
             "j";
    } else {
      out += number_text(p.real());
    }
  }
  return out;
}

std::string polynomial_text(const model::analysis::Polynomial& p) {
  std::ostringstream out;
  const int n = static_cast<int>(p.size()) - 1;
  for (int i = 0; i <= n; ++i) {
    const double c = p[static_cast<std::size_t>(i)];
    const int power = n - i;
    if (i == 0) {
      out << (c < 0 ? "-" : "");
    } else {
      out << (c < 0 ? " - " : " + ");
    }
    const bool unit = std::abs(c) == 1.0 && power > 0;
    if (!unit) {
      out << number_text(std::abs(c), 6);
    }
    if (power > 0) {
      out << (unit ? "" : " ") << "s";
      if (power > 1) {
        out << "^" << power;
      }
    }
  }
  return out.str();
}

nlohmann::json equilibrium_json(const model::analysis::VerticalTrim& trim) {
  return {{"u", trim.u},
          {"w", trim.w},
          {"theta_deg", degrees(trim.theta)},
          {"zdot", trim.depth_rate},
          {"residual", trim.residual.lpNorm<Eigen::Infinity>()}};
}

std::string equilibrium_text(const model::analysis::VerticalTrim& trim) {
  return "u = " + number_text(trim.u, 6) + " m/s, w = " + number_text(trim.w, 6) +
         " m/s, theta = " + number_text(degrees(trim.theta), 6) +
         " deg, zdot = " + number_text(trim.depth_rate, 6) + " m/s";
}

}  // namespace lauv::tools
