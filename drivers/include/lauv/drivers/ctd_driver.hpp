// The CTD (an RBR XR-620 on the LAUV; LSTS DUNE's driver is
// Sensors.XR620CTD, on a 19200 baud serial line), at the CB (its offset is
// not modelled). It measures the water it is in, from the environment's
// water column (model/environment.hpp) at its depth:
//   conductivity  C(S, T, p) by PSS-78 (model/seawater.hpp) + noise, S/m
//   temperature   T + noise, °C
//   pressure      p_atm + ρ g max(depth, 0) + noise, Pa (ρ, g of the vehicle file)
// and, like DUNE's driver, derives from the *measured* three the practical
// salinity (PSS-78) and the speed of sound (Mackenzie 1981), so conductivity
// and temperature errors show in the salinity as they would on the vehicle.
// Above the water (depth ≤ 0) it reads no conductivity.
#pragma once

#include "lauv/drivers/noise_model.hpp"
#include "lauv/drivers/sampled_sensor.hpp"
#include "lauv/msg/sensors.h"

namespace lauv::drivers {

struct CtdProfile {
  TimingProfile timing;
  NoiseProfile conductivity;  // S/m
  NoiseProfile temperature;   // °C
  NoiseProfile pressure;      // Pa
  double atmospheric_pressure_pa = 101325.0;
};

template <class A>
void serialize(A& a, CtdProfile& p) {
  a.section("timing", p.timing, {.required = true});
  a.section("conductivity", p.conductivity, {.doc = "S/m"});
  a.section("temperature", p.temperature, {.doc = "°C"});
  a.section("pressure", p.pressure, {.doc = "Pa"});
  a.field(
      "atmospheric_pressure_pa", p.atmospheric_pressure_pa,
      {.unit = "Pa", .range = model::above(0), .doc = "p_atm, also the driver's assumed value"});
}

class CtdDriver final : public SensorOf<lauv_msg_Ctd> {
 public:
  CtdDriver(const CtdProfile& profile, const SensorSetup& setup);

 private:
  std::int64_t measure(const SensorContext& ctx, lauv_msg_Ctd& m) noexcept override;

  CtdProfile profile_;
  NoiseChannel conductivity_, temperature_, pressure_;
};

}  // namespace lauv::drivers
