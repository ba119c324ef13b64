// One sample on its way out of a simulated device: which stream, which
// vehicle, the sim time at which the device hands it over (sampling time plus
// its modelled latency), and the message itself, already the DDS type. The
// loop thread fills it (step 5) and hands it through an SPSC queue to the
// publisher thread, which writes it to DDS when its time has come. Plain data.
#pragma once

#include <cstdint>

#include "lauv/msg/actuators.h"
#include "lauv/msg/sensors.h"
#include "lauv/msg/simulation.h"

namespace lauv::drivers {

enum class StreamId : std::uint8_t {
  kImu,
  kDepth,
  kGps,
  kLbl,
  kDvl,
  kAltimeter,
  kThrusterState,
  kFinState,
  kGroundTruth,
  kClock,  // end of a tick: everything due by then has been queued before it
};
inline constexpr int kStreamCount = 10;

struct OutgoingSample {
  StreamId stream = StreamId::kClock;
  int vehicle = 0;
  std::int64_t release_ns = 0;  // sim time at which it leaves the device
  union Message {
    lauv_msg_Imu imu;
    lauv_msg_DepthSensor depth;
    lauv_msg_Gps gps;
    lauv_msg_LblRange lbl;
    lauv_msg_Dvl dvl;
    lauv_msg_Altimeter altimeter;
    lauv_msg_ThrusterState thruster;
    lauv_msg_FinState fins;
    lauv_msg_GroundTruth truth;
    lauv_msg_SimClock clock;
  } msg{};
};

/// Where drivers put their samples (the daemon: an SPSC queue; tests: a vector).
class SampleSink {
 public:
  virtual ~SampleSink() = default;
  /// False if the sample could not be queued (full): the caller counts it.
  virtual bool push(const OutgoingSample& s) noexcept = 0;
};

/// Fills header.vehicle and header.sim_time_ns (seq and wall time are the
/// writer's, at publication).
void fill_header(lauv_msg_Header& h, const char* vehicle, std::int64_t sim_time_ns) noexcept;

}  // namespace lauv::drivers
