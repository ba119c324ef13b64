// Properties of sea water that the driver of a conductivity, temperature and
// pressure sensor computes, as the LAUV's own does (LSTS DUNE's driver of the
// RBR XR-620: salinity by UNESCO 1983 from the three measurements):
//   - Practical Salinity (PSS-78; Fofonoff & Millard, "Algorithms for
//     computation of fundamental properties of seawater", UNESCO Technical
//     Papers in Marine Science 44, 1983), valid for 2 ≤ S ≤ 42, −2..35 °C,
//     0..10000 dbar; temperatures are ITS-90 (converted to IPTS-68 inside:
//     T68 = 1.00024 T90);
//   - its inverse, the conductivity of water of a given salinity, which the
//     simulated device measures (Newton's method with a fixed number of
//     steps: a fixed time on the loop thread);
//   - the speed of sound (Mackenzie 1981, J. Acoust. Soc. Am. 70(3) 807–812,
//     nine terms, 0..30 °C, 30..40, 0..8000 m).
// Pure functions: no allocation, no state.
#pragma once

namespace lauv::model::seawater {

/// Conductivity of standard sea water, S = 35 at 15 °C (IPTS-68) and 0 dbar.
inline constexpr double kStandardConductivity = 4.2914;  // S/m

/// Practical salinity of water of conductivity `c` (S/m) at `t90` (°C) and
/// `p_dbar` (sea pressure, dbar: 0 at the surface).
double salinity(double c, double t90, double p_dbar) noexcept;
/// The conductivity (S/m) of water of practical salinity `s` at `t90` and
/// `p_dbar`: salinity(conductivity(s, t, p), t, p) = s to 1e-10.
double conductivity(double s, double t90, double p_dbar) noexcept;
/// Speed of sound, m/s, at `t90` (°C), salinity `s` and depth `depth_m` (m).
double sound_speed(double t90, double s, double depth_m) noexcept;

}  // namespace lauv::model::seawater
