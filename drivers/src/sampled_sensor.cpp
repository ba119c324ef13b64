#include "lauv/drivers/sampled_sensor.hpp"

#include <sstream>

namespace lauv::drivers {

std::uint64_t sensor_stream_seed(std::uint64_t master_seed, const std::string& vehicle,
                                 std::string_view name) {
  const std::string full = vehicle + "/" + std::string(name);
  return model::RandomStream::derive_seed(master_seed,
                                          model::RandomStream::hash_name(full.c_str()));
}

std::string range_window_problem(double min, double max, const char* min_key) {
  if (max > min)
    return "";
  std::ostringstream s;
  s << "must be > " << min_key << " (" << min << ")";
  return s.str();
}

SampledSensor::SampledSensor(const TimingProfile& timing, const SensorSetup& setup)
    : noise_(sensor_stream_seed(setup.master_seed, setup.vehicle_name, setup.topic)),
      topic_(setup.topic),
      stream_(setup.stream),
      timing_random_(sensor_stream_seed(setup.master_seed, setup.vehicle_name,
                                        std::string(setup.topic) + "/timing")),
      timing_(timing, setup.tick_period_ns) {}

int SampledSensor::sample(const SensorContext& ctx, SampleSink& sink) noexcept {
  observe(ctx);
  if (!timing_.due(ctx.tick))
    return 0;
  // The timing draw comes first and always, so that the timing stream does
  // not depend on how many messages the vehicle's path makes.
  const TimingModel::Draw d = timing_.draw(timing_random_);
  int refused = 0;
  bool placed = false;
  std::int64_t release_ns = 0;
  for (std::size_t i = 0, n = messages_per_sample(); i < n; ++i) {
    OutgoingSample out;  // payload zeroed
    out.stream = stream_;
    out.vehicle = ctx.vehicle;
    const std::int64_t ready_ns = measure_sample(ctx, i, out);
    if (ready_ns == kNoMessage || d.dropped)
      continue;
    if (!placed) {
      release_ns = timing_.place(ready_ns, d.latency_s);
      placed = true;
    }
    out.release_ns = release_ns;
    refused += sink.push(out) ? 0 : 1;
  }
  dropped_ += d.dropped ? 1 : 0;
  return refused;
}

}  // namespace lauv::drivers
