// What every simulated sensor shares: its schedule and latency (TimingModel),
// its two seeded random streams, and the path of a sample from the truth to
// the sink. A concrete sensor only says what it measures (measure(), into
// its own message type: SensorOf<Message>).
//
// Seeding: the measurement noise of sensor <topic> of vehicle <vehicle> draws
// from RandomStream(derive_seed(master, hash_name("<vehicle>/<topic>"))), its
// latency and dropouts from derive_seed(master, hash_name("<vehicle>/<topic>/timing")).
// So adding or removing a sensor changes no other sensor's numbers, and
// changing a latency profile changes no measurement.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "lauv/drivers/geodetic.hpp"
#include "lauv/drivers/sensor_driver.hpp"
#include "lauv/drivers/timing_model.hpp"
#include "lauv/model/random_stream.hpp"

namespace lauv::drivers {

/// What every sensor is built from besides its own profile. The catalogue
/// (device_catalogue.hpp) fills in the topic and the stream of the device.
struct SensorSetup {
  std::string vehicle_name;
  std::uint64_t master_seed = 0;
  std::int64_t tick_period_ns = 10'000'000;
  GeodeticOrigin origin;   // the vehicle's NED origin on the Earth (the GPS needs it)
  const char* topic = "";  // the catalogue name: topic suffix and seed name
  StreamId stream = 0;     // the catalogue's stream id of the device
};

/// "" if a sensor's [min, max] window is not empty (max > min), else why.
std::string range_window_problem(double min, double max, const char* min_key);

/// The seed of the stream named "<vehicle>/<name>".
std::uint64_t sensor_stream_seed(std::uint64_t master_seed, const std::string& vehicle,
                                 std::string_view name);

class SampledSensor : public SensorDriver {
 public:
  std::string_view topic() const noexcept override { return topic_; }
  StreamId stream() const noexcept override { return stream_; }
  double rate_hz() const noexcept override { return timing_.rate_hz(); }
  /// observe(), then, when due: draw the release, measure each message of
  /// the sample, push those kept.
  int sample(const SensorContext& ctx, SampleSink& sink) noexcept final;

  /// What measure_sample returns for a message the device does not send
  /// (an echo sounder at the surface, a transponder that did not reply).
  static constexpr std::int64_t kNoMessage = INT64_MIN;

  const TimingModel& timing() const noexcept { return timing_; }
  /// Samples lost by the dropout model so far.
  std::int64_t dropped() const noexcept { return dropped_; }

 protected:
  /// Throws std::invalid_argument if the rate is not a whole number of ticks
  /// (the device file's validation refuses such a rate with its file and line).
  SampledSensor(const TimingProfile& timing, const SensorSetup& setup);

  /// Called every tick before the schedule is checked (e.g. the GPS counts
  /// the time since the antenna surfaced).
  virtual void observe(const SensorContext& /*ctx*/) noexcept {}
  /// Messages one sample makes: 1, or one per transponder for the LBL's
  /// report. They leave the device together, as one line on its link (one
  /// latency draw, one dropout decision), so they must share their ready time.
  virtual std::size_t messages_per_sample() const noexcept { return 1; }
  /// Fills out's message `index` (header included) for the sample due at
  /// ctx's tick and returns the sim time at which the device has it, or
  /// kNoMessage. The payload is zeroed.
  virtual std::int64_t measure_sample(const SensorContext& ctx, std::size_t index,
                                      OutgoingSample& out) noexcept = 0;

  /// Time between two samples, s (the bias walk's integration step).
  double interval_s() const noexcept { return static_cast<double>(timing_.period_ns()) * 1e-9; }

  model::RandomStream noise_;  // measurement noise (and measurement-side events)

 private:
  const char* topic_;
  StreamId stream_;
  model::RandomStream timing_random_;
  TimingModel timing_;
  std::int64_t dropped_ = 0;
};

/// A sensor that publishes messages of type M.
template <class M>
class SensorOf : public SampledSensor {
 protected:
  using SampledSensor::SampledSensor;
  /// Fills `m` (zeroed; header included) for the sample due at ctx's tick and
  /// returns the sim time at which the device has it (normally ctx.sim_time_ns;
  /// later for an acoustic report), or kNoMessage. A device that makes several
  /// messages per sample overrides measure_message instead.
  virtual std::int64_t measure(const SensorContext& /*ctx*/, M& /*m*/) noexcept {
    return kNoMessage;
  }
  virtual std::int64_t measure_message(const SensorContext& ctx, std::size_t /*index*/,
                                       M& m) noexcept {
    return measure(ctx, m);
  }

 private:
  std::int64_t measure_sample(const SensorContext& ctx, std::size_t index,
                              OutgoingSample& out) noexcept final {
    return measure_message(ctx, index, out.as<M>());
  }
};

}  // namespace lauv::drivers
