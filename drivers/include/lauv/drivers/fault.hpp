// One fault of fault injection (docs/faults.md), resolved against the
// configuration: which vehicle, what it acts on, when, and its parameter.
// Scenario files produce them (daemon/scenario.hpp); the kinds are the IDL's
// FaultKind, so that what is published names them the same way. Plain data.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <utility>

#include "lauv/drivers/outgoing_sample.hpp"
#include "lauv/model/vehicle_params.hpp"
#include "lauv/msg/simulation.h"

namespace lauv::drivers {

using FaultKind = lauv_msg_FaultKind;

struct FaultSpec {
  std::uint32_t id = 0;  // its index in the scenario's list of faults
  int vehicle = 0;       // index in the configuration's vehicle list
  FaultKind kind = lauv_msg_FAULT_STUCK;
  std::int64_t start_ns = 0;  // active at sim times t with start_ns <= t < end_ns
  std::int64_t end_ns = -1;   // −1: until the run ends
  // A sensor fault: its device's stream and field (fault_targets.hpp).
  StreamId stream = 0;
  int field = -1;    // index in the device's fault_fields; −1 for the whole sample
  int element = -1;  // an array field's element; −1 for all
  // An actuator fault: which fin (FAULT_FIN_*).
  int fin = -1;
  // The parameter, SI (see FaultKind in simulation.idl). For FIN_STUCK and
  // THRUSTER_STUCK without one, the angle or rpm at the start is held.
  bool has_value = false;
  double value = 0.0;
  double rate = 0.0;  // FAULT_SPIKES: outliers per second

  bool active_at(std::int64_t t_ns) const noexcept {
    return t_ns >= start_ns && (end_ns < 0 || t_ns < end_ns);
  }
};

/// The kinds as files and docs name them, for a configuration archive's
/// choice(): a brace list, as choice() takes an initializer_list.
// clang-format off
#define LAUV_FAULT_KIND_NAMES \
  { \
    {"stuck", lauv_msg_FAULT_STUCK}, \
    {"bias", lauv_msg_FAULT_BIAS}, \
    {"drift", lauv_msg_FAULT_DRIFT}, \
    {"noise", lauv_msg_FAULT_NOISE}, \
    {"spikes", lauv_msg_FAULT_SPIKES}, \
    {"dropout", lauv_msg_FAULT_DROPOUT}, \
    {"delay", lauv_msg_FAULT_DELAY}, \
    {"invalid", lauv_msg_FAULT_INVALID}, \
    {"no_fix", lauv_msg_FAULT_NO_FIX}, \
    {"fin_stuck", lauv_msg_FAULT_FIN_STUCK}, \
    {"fin_range", lauv_msg_FAULT_FIN_RANGE}, \
    {"fin_slow", lauv_msg_FAULT_FIN_SLOW}, \
    {"thruster_efficiency", lauv_msg_FAULT_THRUSTER_EFFICIENCY}, \
    {"thruster_stuck", lauv_msg_FAULT_THRUSTER_STUCK}, \
    {"thruster_lost", lauv_msg_FAULT_THRUSTER_LOST}, \
    {"leak", lauv_msg_FAULT_LEAK}, \
  }
// clang-format on
const char* fault_kind_name(FaultKind kind) noexcept;

/// A fault's parameter as scenario files and fault commands name it: the kind
/// that takes it, as its value or (spike_rate) its rate, and whether the kind
/// has a default for it.
struct FaultParameter {
  const char* key;  // "bias", "angle_deg", ...
  FaultKind kind;
  bool is_rate = false;
  bool optional = false;
  double scale = 1.0;    // SI = written × scale (degrees to radians)
  const char* doc = "";  // what it is, with its unit as written
};
std::span<const FaultParameter> fault_parameters() noexcept;

/// bias, drift, noise and spikes act on one field of a device's message.
bool acts_on_a_field(FaultKind kind) noexcept;

/// A fault on a device's samples (else on the actuators or the hull).
bool is_sensor_fault(FaultKind kind) noexcept;

/// What a fault acts on, as FaultState.target names it: the device, "thruster",
/// "fin<i>" or "hull" (static storage: the loop thread names faults without
/// allocating).
const char* fault_target_name(const FaultSpec& f) noexcept;

/// "" if `f` is a fault the vehicle with `params` can have, else why not
/// (a field its device lacks, no validity flag to clear, no fix to lose, a fin
/// or value out of range). What files and commands are checked with.
std::string fault_problem(const FaultSpec& f, const model::VehicleParams& params);

}  // namespace lauv::drivers
