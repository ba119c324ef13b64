#include "lauv/drivers/vehicle_sensors.hpp"

#include <utility>

namespace lauv::drivers {

VehicleSensors::VehicleSensors(const DeviceProfile& profile, int vehicle_index,
                               std::string vehicle_name, const GeodeticOrigin& origin,
                               std::uint64_t master_seed, platform::Duration tick_period)
    : vehicle_index_(vehicle_index), vehicle_name_(std::move(vehicle_name)) {
  const SensorSetup setup{vehicle_name_, master_seed, tick_period.count()};
  if (profile.imu)
    drivers_.push_back(std::make_unique<ImuDriver>(*profile.imu, setup));
  if (profile.depth)
    drivers_.push_back(std::make_unique<DepthDriver>(*profile.depth, setup));
  if (profile.gps)
    drivers_.push_back(std::make_unique<GpsDriver>(*profile.gps, origin, setup));
  if (profile.lbl)
    drivers_.push_back(std::make_unique<LblDriver>(*profile.lbl, setup));
  if (profile.dvl)
    drivers_.push_back(std::make_unique<DvlDriver>(*profile.dvl, setup));
  if (profile.altimeter)
    drivers_.push_back(std::make_unique<AltimeterDriver>(*profile.altimeter, setup));
}

int VehicleSensors::sample(const SensorContext& ctx, SampleSink& sink) noexcept {
  int refused = 0;
  for (const auto& d : drivers_)
    refused += d->sample(ctx, sink);
  return refused;
}

const SampledSensor* VehicleSensors::find(StreamId stream) const noexcept {
  for (const auto& d : drivers_) {
    if (d->stream() == stream)
      return d.get();
  }
  return nullptr;
}

}  // namespace lauv::drivers
