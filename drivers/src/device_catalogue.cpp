#include "lauv/drivers/device_catalogue.hpp"

#include <array>

namespace lauv::drivers {

const char* stream_name(StreamId id) noexcept {
  const char* name = "";
  std::size_t i = 0;
  for_each_type(Streams{}, [&]<class S>(std::type_identity<S>) {
    if (i++ == id)
      name = S::name;
  });
  return name;
}

namespace {

template <class D>
FaultTargets targets_of() {
  FaultTargets t;
  t.device = D::name;
  t.stream = stream_id<typename D::Message>;
  t.fields = D::fault_fields;
  if constexpr (requires { D::valid_flag; }) {
    t.valid_flag = D::valid_flag;
    t.valid_offset = D::valid_offset;
  }
  if constexpr (requires(typename D::Message & m) { D::lose_fix(m); }) {
    t.lose_fix = [](unsigned char* payload) {
      D::lose_fix(*std::launder(reinterpret_cast<typename D::Message*>(payload)));
    };
  }
  return t;
}

// Indexed by StreamId: the devices come first in Streams.
const std::array<FaultTargets, kStreamCount>& all_targets() {
  static const std::array<FaultTargets, kStreamCount> table = [] {
    std::array<FaultTargets, kStreamCount> t{};
    for_each_type(Devices{}, [&]<class D>(std::type_identity<D>) {
      t[stream_id<typename D::Message>] = targets_of<D>();
    });
    return t;
  }();
  return table;
}

}  // namespace

int FaultTargets::field_index(std::string_view name) const noexcept {
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (name == fields[i].name)
      return static_cast<int>(i);
  }
  return -1;
}

const FaultTargets& fault_targets(StreamId id) noexcept {
  static const FaultTargets none;
  return id < kStreamCount ? all_targets()[id] : none;
}

const FaultTargets* fault_targets(std::string_view device) noexcept {
  for (const FaultTargets& t : all_targets()) {
    if (t.device != nullptr && device == t.device)
      return &t;
  }
  return nullptr;
}

}  // namespace lauv::drivers
