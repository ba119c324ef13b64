#include "lauv/drivers/vehicle_sensors.hpp"

#include <utility>

namespace lauv::drivers {

VehicleSensors::VehicleSensors(const DeviceProfile& profile, int vehicle_index,
                               std::string vehicle_name, const GeodeticOrigin& origin,
                               std::uint64_t master_seed, platform::Duration tick_period)
    : vehicle_index_(vehicle_index), vehicle_name_(std::move(vehicle_name)) {
  for_each_type(Devices{}, [&]<class D>(std::type_identity<D>) {
    const auto& p = profile.sensor<D>();
    if (!p)
      return;
    drivers_.push_back(std::make_unique<typename D::Driver>(
        *p, sensor_setup<D>(vehicle_name_, master_seed, tick_period.count(), origin)));
  });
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
