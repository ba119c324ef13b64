// A simulated sensor: on its own integer-tick schedule it samples the truth
// with its noise, draws its latency and dropouts from its own seeded stream,
// and queues what the real device would publish (design.md, steps 4–5). Runs
// on the loop thread: sample() does not allocate, lock or block.
#pragma once

#include <string_view>

#include "lauv/drivers/outgoing_sample.hpp"
#include "lauv/drivers/sensor_context.hpp"

namespace lauv::drivers {

class SensorDriver {
 public:
  virtual ~SensorDriver() = default;
  /// The catalogue name it publishes under ("imu", "depth", ...: device_catalogue.hpp).
  virtual std::string_view topic() const noexcept = 0;
  virtual StreamId stream() const noexcept = 0;
  /// Nominal output rate, Hz (the configured rate rounded to whole ticks).
  virtual double rate_hz() const noexcept = 0;
  /// Called after every tick's step; samples when due. Returns the samples
  /// that did not fit in the sink (counted by the caller).
  virtual int sample(const SensorContext& ctx, SampleSink& sink) noexcept = 0;
};

}  // namespace lauv::drivers
