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
  OutgoingSample out;  // payload zeroed
  out.stream = stream_;
  out.vehicle = ctx.vehicle;
  const std::int64_t ready_ns = measure_sample(ctx, out);
  const TimingModel::Release r = timing_.draw_release(ready_ns, timing_random_);
  if (r.dropped) {
    ++dropped_;
    return 0;
  }
  out.release_ns = r.release_ns;
  return sink.push(out) ? 0 : 1;
}

}  // namespace lauv::drivers
