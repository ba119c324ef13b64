// One sample on its way out of a simulated device: which stream, which
// vehicle, the sim time at which the device hands it over (sampling time plus
// its modelled latency), and the message itself, already the DDS type. The
// loop thread fills it (step 5) and hands it through an SPSC queue to the
// publisher thread, which writes it to DDS when its time has come. Plain data.
//
// Which streams there are is the catalogue's business (device_catalogue.hpp):
// a StreamId is an index in its list, and the payload holds the message of
// that stream. This header names no stream, so that the drivers can use it
// and the catalogue can list the drivers.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <new>

#include "lauv/msg/header.h"

namespace lauv::drivers {

/// Index of a stream in the catalogue's Streams (stream_id<Message>).
using StreamId = std::uint8_t;

/// Room for the largest message of the catalogue (checked there at compile time).
inline constexpr std::size_t kMaxMessageBytes = 256;

struct OutgoingSample {
  StreamId stream = 0;
  int vehicle = 0;
  std::int64_t release_ns = 0;  // sim time at which it leaves the device
  /// The message of `stream`. Every message is a C struct (implicit-lifetime,
  /// trivially copyable) that starts with its lauv_msg_Header.
  alignas(std::max_align_t) unsigned char payload[kMaxMessageBytes]{};

  template <class M>
  M& as() noexcept {
    static_assert(sizeof(M) <= kMaxMessageBytes && alignof(M) <= alignof(std::max_align_t));
    return *std::launder(reinterpret_cast<M*>(payload));
  }
  template <class M>
  const M& as() const noexcept {
    static_assert(sizeof(M) <= kMaxMessageBytes && alignof(M) <= alignof(std::max_align_t));
    return *std::launder(reinterpret_cast<const M*>(payload));
  }
  /// Every message's header, whatever the stream.
  lauv_msg_Header& header() noexcept { return as<lauv_msg_Header>(); }
  const lauv_msg_Header& header() const noexcept { return as<lauv_msg_Header>(); }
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
