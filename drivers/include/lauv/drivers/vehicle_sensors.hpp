// The simulated sensors of one vehicle, built from its device profile in the
// catalogue's order (device_catalogue.hpp; absent ones skipped), so that the
// samples of a tick are always queued in the same order. The
// daemon builds one per vehicle at start-up and calls sample() after every
// tick's step on the loop thread.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "lauv/drivers/device_profile.hpp"
#include "lauv/drivers/geodetic.hpp"
#include "lauv/drivers/sampled_sensor.hpp"
#include "lauv/platform/clock.hpp"

namespace lauv::drivers {

class VehicleSensors {
 public:
  /// Throws std::invalid_argument if a rate is not a whole number of
  /// `tick_period`s (a validated device file's rates are).
  VehicleSensors(const DeviceProfile& profile, int vehicle_index, std::string vehicle_name,
                 const GeodeticOrigin& origin, std::uint64_t master_seed,
                 platform::Duration tick_period);

  /// Lets every sensor sample (those due queue a sample). Returns the
  /// samples the sink refused. No allocation, lock or exception.
  int sample(const SensorContext& ctx, SampleSink& sink) noexcept;

  /// The sensors, in sampling order (for listing topics and rates).
  const std::vector<std::unique_ptr<SampledSensor>>& drivers() const noexcept { return drivers_; }
  /// The sensor publishing `stream`, or nullptr if this vehicle has none.
  const SampledSensor* find(StreamId stream) const noexcept;

  int vehicle_index() const noexcept { return vehicle_index_; }
  const std::string& vehicle_name() const noexcept { return vehicle_name_; }

 private:
  int vehicle_index_;
  std::string vehicle_name_;
  std::vector<std::unique_ptr<SampledSensor>> drivers_;
};

}  // namespace lauv::drivers
