#include "lauv/model/seawater.hpp"

#include <cmath>

namespace lauv::model::seawater {
namespace {

// PSS-78 (UNESCO Tech. Pap. Mar. Sci. 44, 1983, eqs. 1–3).
constexpr double a[6] = {0.0080, -0.1692, 25.3851, 14.0941, -7.0261, 2.7081};
constexpr double b[6] = {0.0005, -0.0056, -0.0066, -0.0375, 0.0636, -0.0144};
constexpr double c[5] = {0.6766097, 2.00564e-2, 1.104259e-4, -6.9698e-7, 1.0031e-9};
constexpr double d[4] = {3.426e-2, 4.464e-4, 4.215e-1, -3.107e-3};
constexpr double e[3] = {2.070e-5, -6.370e-10, 3.989e-15};
constexpr double k = 0.0162;

double t68_of(double t90) {
  return 1.00024 * t90;
}

// rt: conductivity ratio of standard sea water at t to that at 15 °C.
double rt_of(double t68) {
  return c[0] + t68 * (c[1] + t68 * (c[2] + t68 * (c[3] + t68 * c[4])));
}

// Rp: the pressure correction, for the in-situ ratio R.
double rp_of(double r, double t68, double p) {
  return 1.0 + p * (e[0] + p * (e[1] + p * e[2])) /
                   (1.0 + t68 * (d[0] + t68 * d[1]) + (d[2] + d[3] * t68) * r);
}

// S of the ratio Rt at t68, and dS/dRt.
double salinity_of_rt(double rt, double t68, double* slope) {
  const double x = std::sqrt(rt);
  const double dt = t68 - 15.0;
  const double f = dt / (1.0 + k * dt);
  double s = 0.0, ds = 0.0, xn = 1.0;
  for (int i = 0; i < 6; ++i) {
    s += (a[i] + f * b[i]) * xn;
    if (i > 0)
      ds += i * (a[i] + f * b[i]) * xn / x;  // d/dx of x^i = i x^(i-1); here xn = x^i
    xn *= x;
  }
  if (slope != nullptr)
    *slope = ds / (2.0 * x);  // dS/dRt = dS/dx · dx/dRt
  return s;
}

}  // namespace

double salinity(double cond, double t90, double p_dbar) noexcept {
  const double t68 = t68_of(t90);
  const double r = cond / kStandardConductivity;
  const double rt = r / (rp_of(r, t68, p_dbar) * rt_of(t68));
  return salinity_of_rt(rt > 0.0 ? rt : 0.0, t68, nullptr);
}

double conductivity(double s, double t90, double p_dbar) noexcept {
  const double t68 = t68_of(t90);
  // Newton on Rt from the salinity at 15 °C's guess Rt = S/35.
  double rt = s > 0.0 ? s / 35.0 : 1e-6;
  for (int i = 0; i < 12; ++i) {
    double slope = 0.0;
    const double f = salinity_of_rt(rt, t68, &slope) - s;
    if (!(slope > 0.0))
      break;
    rt -= f / slope;
    if (rt < 1e-9)
      rt = 1e-9;
  }
  // R = Rt · rt(t) · Rp(R): Rp depends on R only weakly, a fixed point.
  const double r0 = rt * rt_of(t68);
  double r = r0;
  for (int i = 0; i < 8; ++i)
    r = r0 * rp_of(r, t68, p_dbar);
  return r * kStandardConductivity;
}

double sound_speed(double t, double s, double z) noexcept {
  return 1448.96 + 4.591 * t - 5.304e-2 * t * t + 2.374e-4 * t * t * t + 1.340 * (s - 35.0) +
         1.630e-2 * z + 1.675e-7 * z * z - 1.025e-2 * t * (s - 35.0) - 7.139e-13 * t * z * z * z;
}

}  // namespace lauv::model::seawater
