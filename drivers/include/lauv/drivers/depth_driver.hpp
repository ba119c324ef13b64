// The pressure sensor (a Keller-class piezoresistive transducer on the LAUV),
// at the CB (its offset is not modelled). The device measures absolute
// pressure, p = p_atm + ρ g max(depth, 0) (ρ and g of the vehicle file), with
// its noise; like the real driver, this one derives the depth from the noisy
// pressure, depth = (p − p₀) / (ρ_driver g_driver), so pressure noise, bias
// and quantisation show in the depth exactly as they would on the vehicle.
// p₀ is p_atm until the driver zeroes itself: with zero_at_surface_m > 0 it
// takes its first reading with the sensor that close to the surface as the
// zero, once (LSTS DUNE's Sensors.Keller does so at the first GPS fix or out
// of the water, which also cancels the sensor's offset).
#pragma once

#include "lauv/drivers/noise_model.hpp"
#include "lauv/drivers/sampled_sensor.hpp"
#include "lauv/msg/sensors.h"

namespace lauv::drivers {

struct DepthProfile {
  TimingProfile timing;
  NoiseProfile pressure;                      // Pa
  double atmospheric_pressure_pa = 101325.0;  // p_atm, also the driver's assumed value
  /// Water density the driver assumes to convert pressure to depth; 0: the
  /// vehicle file's ρ (a fresh-water driver in salt water would set 1000 here).
  double driver_water_density = 0.0;
  /// Gravity the driver assumes, m/s²; 0: the vehicle file's g.
  double driver_gravity = 0.0;
  /// The driver zeroes at its first reading with the sensor within this depth
  /// of the surface, m; 0: never (it subtracts atmospheric_pressure_pa).
  double zero_at_surface_m = 0.0;
};

template <class A>
void serialize(A& a, DepthProfile& p) {
  a.section("timing", p.timing, {.required = true});
  a.section("pressure", p.pressure, {.doc = "Pa"});
  a.field(
      "atmospheric_pressure_pa", p.atmospheric_pressure_pa,
      {.unit = "Pa", .range = model::above(0), .doc = "p_atm, also the driver's assumed value"});
  a.field("driver_water_density", p.driver_water_density,
          {.unit = "kg/m³",
           .range = model::at_least(0),
           .doc = "what the driver assumes to convert pressure to depth; 0: the vehicle's ρ"});
  a.field("driver_gravity", p.driver_gravity,
          {.unit = "m/s²",
           .range = model::at_least(0),
           .doc = "what the driver assumes for g; 0: the vehicle's g"});
  a.field("zero_at_surface_m", p.zero_at_surface_m,
          {.unit = "m",
           .range = model::at_least(0),
           .doc = "zero at the first reading this close to the surface (once); 0: never"});
}

class DepthDriver final : public SensorOf<lauv_msg_DepthSensor> {
 public:
  DepthDriver(const DepthProfile& profile, const SensorSetup& setup);

 private:
  std::int64_t measure(const SensorContext& ctx, lauv_msg_DepthSensor& m) noexcept override;

  DepthProfile profile_;
  NoiseChannel pressure_;
  bool zeroed_ = false;
  double zero_pa_;  // p₀: what the driver subtracts
};

}  // namespace lauv::drivers
