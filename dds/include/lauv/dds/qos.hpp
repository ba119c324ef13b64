// The QoS of each kind of stream (docs/topics.md), in one place so that the
// daemon, the controller and the tools always match:
//   sensor   best-effort, keep-last 8, volatile: a late sample is worth less
//            than the next one (reliable and transient-local, keep-last 256,
//            in lock-step runs, where every sample must arrive for the run to
//            be reproducible, even at a reader that matched a moment late);
//   command  reliable, keep-last 1, volatile, with a deadline: only the latest
//            command matters (a burst is collapsed to its last), and the
//            deadline states the rate a controller promises (the failsafe
//            itself is the actuator drivers' sim-time timeout); a writer
//            must offer a deadline at least this tight to match;
//   latched  reliable, keep-last 1, transient-local: clock, status and
//            configuration-like topics a late joiner must see at once;
//   protocol reliable, keep-last 64, volatile: lock-step acknowledgements,
//            none may be lost;
//   event    reliable, keep-last 64, transient-local: things that happen
//            now and then (a fault starts or ends), none lost, and the
//            recent ones seen by a reader that joins later.
#pragma once

#include <dds/dds.h>

#include <cstdint>
#include <memory>

#include "lauv/platform/clock.hpp"

namespace lauv::dds {

enum class StreamKind { kSensor, kCommand, kLatched, kProtocol, kEvent };

struct QosOptions {
  bool reliable_sensors = false;                                  // lock-step runs
  platform::Duration command_deadline = std::chrono::seconds(1);  // 0: none
  /// A reader only: keep-last this many instead of its kind's depth (0: the
  /// kind's). History is the reader's own choice, not matched with the
  /// writer's: a latched topic's reader that must not lose a sample when a
  /// second writer writes the same (unkeyed) instance keeps more than one.
  std::int32_t reader_depth = 0;
};

struct QosDeleter {
  void operator()(dds_qos_t* q) const noexcept { dds_delete_qos(q); }
};
using Qos = std::unique_ptr<dds_qos_t, QosDeleter>;

Qos make_qos(StreamKind kind, const QosOptions& options = {});

/// An observer's reader (the recorder, lauvsim-foxglove): best-effort,
/// volatile, keep-last `depth` (0: keep-all). It matches a writer of every
/// kind (best-effort asks nothing of a reliable writer, volatile nothing of a
/// transient-local one, no deadline) and never holds a writer back: it sends
/// no acknowledgements, so a stalled observer costs the daemon nothing. The
/// price: a latched value written before the observer started is not seen.
Qos make_observer_qos(std::int32_t depth);

}  // namespace lauv::dds
