// What a sensor fault may act on in a device's message. Each device of the
// catalogue (device_catalogue.hpp) declares it beside its message type:
//   fault_fields   its measured numbers, by name (the first is the default
//                  field of a bias, drift, noise or spike fault)
//   valid_flag     the name of its validity flag, if its message has one
//   lose_fix(m)    what its driver publishes without fix or lock, if it has
//                  such a state (GPS, DVL)
// The faults (vehicle_faults.hpp) and docs/faults.md read it through
// fault_targets(); nothing else names a sensor's fields.
#pragma once

#include <cstddef>
#include <span>
#include <string_view>

#include "lauv/drivers/outgoing_sample.hpp"

namespace lauv::drivers {

/// A measured number, or fixed array of them, of a device's message.
struct FaultField {
  const char* name;    // the message's member ("heading")
  std::size_t offset;  // offsetof in the message
  int count;           // 1, or the array's length
  const char* unit;    // SI, as a fault's parameters are given
};

struct FaultTargets {
  const char* device = nullptr;  // the catalogue name; nullptr: not a device
  StreamId stream = 0;
  std::span<const FaultField> fields;
  const char* valid_flag = nullptr;  // nullptr: no validity flag
  std::size_t valid_offset = 0;
  void (*lose_fix)(unsigned char* payload) = nullptr;  // nullptr: no fix or lock to lose

  /// The index of field `name` in `fields`, −1 if none.
  int field_index(std::string_view name) const noexcept;
};

/// The targets of stream `id` (device nullptr for a stream that is not a device).
const FaultTargets& fault_targets(StreamId id) noexcept;
/// The targets of the device called `name`, nullptr if there is none.
const FaultTargets* fault_targets(std::string_view device) noexcept;

}  // namespace lauv::drivers
