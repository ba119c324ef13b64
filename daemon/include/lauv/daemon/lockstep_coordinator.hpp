// The daemon's side of the lock-step protocol over DDS (docs/topics.md): after
// each tick the daemon publishes the sim clock; every configured controller
// answers with an acknowledgement of that tick naming the sequence numbers of
// the last commands it wrote for it. The next tick is granted only when every
// controller has acknowledged and those commands have arrived (commands and
// acknowledgements travel on different topics, so either may come first).
// Pure logic, no DDS, no threads: the command receiver drives it.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "lauv/msg/simulation.h"
#include "lauv/platform/clock.hpp"

namespace lauv::daemon {

enum class AckResult {
  kAccepted,
  kRegistered,         // tick −1: the controller is ready
  kLeft,               // tick −2: the controller is done; no longer waited for
  kDuplicate,          // a tick already granted: ignored
  kUnknownController,  // not in lockstep.controllers
  kFromTheFuture,      // a tick not published yet: a protocol error
};

class LockstepCoordinator {
 public:
  LockstepCoordinator(std::vector<std::string> controllers, platform::Duration tick_timeout,
                      platform::Duration start_timeout,
                      platform::Duration settle = std::chrono::milliseconds(200));

  /// Starts the clock of tick 0 (published when the loop starts).
  void start(platform::MonotonicTime now);
  /// The tick whose acknowledgements are awaited.
  std::int64_t awaited() const noexcept { return awaited_; }

  /// `now`: when it arrived (registrations start the settle time).
  AckResult on_ack(const lauv_msg_LockstepAck& ack,
                   platform::MonotonicTime now = platform::MonotonicTime{});
  /// A command (accepted or rejected: it arrived) with its writer's sequence number.
  void on_command(std::string_view vehicle, bool thruster, std::uint64_t seq);

  /// True if the awaited tick is complete: then the next one is awaited, its
  /// timer starting at `now`, and the caller grants one tick.
  bool try_advance(platform::MonotonicTime now);
  /// The controllers still missing for the awaited tick once its timeout has
  /// passed (empty before that); a controller whose acknowledgement came but
  /// whose commands did not is listed as "NAME (commands not arrived)".
  std::vector<std::string> overdue(platform::MonotonicTime now) const;
  /// True once every controller has left (tick −2): the run is over.
  bool all_left() const noexcept;
  /// Everyone still missing for the awaited tick, timeout or not.
  std::vector<std::string> missing() const;
  platform::Duration timeout() const noexcept;

 private:
  struct Controller {
    std::string name;
    std::string vehicle;
    bool registered = false;
    bool left = false;
    std::int64_t acked = -1;
    std::uint64_t thruster_seq = 0, fin_seq = 0;
  };
  struct Received {
    std::string vehicle;
    std::uint64_t thruster_seq = 0, fin_seq = 0;
  };
  bool commands_arrived(const Controller& c) const;

  std::vector<Controller> controllers_;
  std::vector<Received> received_;
  platform::Duration tick_timeout_, start_timeout_, settle_;
  platform::MonotonicTime last_registration_{};
  std::int64_t awaited_ = 0;
  platform::MonotonicTime since_{};
};

}  // namespace lauv::daemon
