// The faults of one vehicle at run time (docs/faults.md). A sensor fault
// wraps the output of a device's driver; an actuator fault lowers what the
// thruster, a fin or the hull can still do (model::ActuatorHealth, the
// buoyancy lost to a leak). The ground truth is never faulted.
//
// The daemon's step calls, at the sample time t of each tick (and at t = 0
// before the first step):
//   advance(t, ...)  starts and ends the faults due at t, queuing one
//                    FaultState for each (active at t iff start <= t < end),
//                    and works out health() and buoyancy_loss() for the step
//                    that starts at t;
//   apply(sample)    on each of the vehicle's sensor samples measured at t.
// Noise and spikes draw from a stream of each fault's own, seeded from
// "<vehicle>/fault<id>", and only while it is active: a fault changes no other
// random number, and the same faults give the same bits in every run mode.
// Loop thread: no allocation after construction, no lock, no exception.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "lauv/drivers/fault.hpp"
#include "lauv/drivers/outgoing_sample.hpp"
#include "lauv/model/actuator_dynamics.hpp"
#include "lauv/model/random_stream.hpp"

namespace lauv::drivers {

/// A fault that started or ended at the last advance().
struct FaultChange {
  std::uint32_t id = 0;
  FaultKind kind = lauv_msg_FAULT_STUCK;
  bool active = false;  // true: started
};

class VehicleFaults {
 public:
  /// Room for this many faults commanded at run time (add()), per vehicle.
  static constexpr std::size_t kCommandedCapacity = 64;

  /// `faults` are this vehicle's, each checked with fault_problem(); the
  /// name fills the FaultStates' headers and must outlive this.
  VehicleFaults(std::vector<FaultSpec> faults, int vehicle, const char* vehicle_name,
                std::uint64_t master_seed);

  /// A fault commanded at run time (checked with fault_problem()), from its
  /// start_ns on. False if kCommandedCapacity are taken: it is refused.
  bool add(const FaultSpec& f) noexcept;
  /// Ends fault `id` at `t_ns` (a tick boundary after the last advance()):
  /// false if there is no such fault or it has ended already.
  bool end(std::uint32_t id, std::int64_t t_ns) noexcept;

  bool empty() const noexcept { return faults_.empty(); }

  /// Starts and ends what is due at `t_ns`; `actuators` is the state at t
  /// (a fin or thruster stuck without a value holds what it has then).
  /// Returns the FaultStates the sink refused.
  int advance(std::int64_t t_ns, const model::ActuatorState& actuators, SampleSink& sink) noexcept;

  /// What the actuators can do in the step that starts at the last advance().
  const model::ActuatorHealth& health() const noexcept { return health_; }
  /// Buoyancy lost so far, N: a leak's water stays in when the leak ends.
  double buoyancy_loss() const noexcept { return buoyancy_loss_; }

  /// The active sensor faults on one of this vehicle's samples, in the order
  /// of the scenario's list. False: the sample is lost (a dropout).
  bool apply(OutgoingSample& s) noexcept;

  /// The faults that started or ended at the last advance(), in list order.
  std::span<const FaultChange> changes() const noexcept { return changes_; }

  int active_count() const noexcept { return active_; }
  std::int64_t samples_dropped() const noexcept { return dropped_; }

 private:
  struct Fault {
    FaultSpec spec;
    model::RandomStream random;
    bool active = false;
    bool ended = false;
    double onset = 0.0;  // the fin angle or rpm at the start
    std::int64_t last_sample_ns = -1;
  };
  void change(Fault& f, bool active, std::int64_t t_ns, const model::ActuatorState& a,
              SampleSink& sink, int& refused) noexcept;
  void apply_to_field(Fault& f, OutgoingSample& s) noexcept;

  std::vector<Fault> faults_;  // capacity reserved for the commanded ones: no allocation
  int vehicle_;
  const char* name_;
  std::uint64_t master_seed_;
  std::int64_t now_ns_ = 0;
  model::ActuatorHealth health_;
  double buoyancy_loss_ = 0.0;
  int active_ = 0;
  std::int64_t dropped_ = 0;
  // The last sample published of each stream with a stuck fault: what it repeats.
  std::vector<FaultChange> changes_;  // capacity: every fault, reserved
  std::vector<OutgoingSample> last_;
  std::vector<bool> have_last_;
};

}  // namespace lauv::drivers
